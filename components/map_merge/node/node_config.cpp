// The map_merge process's keys: the robots, their topics and frames, the alignment (docs/multi_robot.md).
#include "node_config.hpp"

#include "common/key_loader.hpp"
#include "runtime/component.hpp"
#include "transport/topic_names.hpp"

namespace ddslam::map_merge {
namespace {

// A robot's namespace: a valid ROS namespace, not the root.
keys::TextKind RobotNamespaceKind() {
  return {"namespace", [](const std::string& text) -> std::optional<std::string> {
            try {
              if (transport::NormalizeNamespace(text).empty()) return std::string("a robot's namespace, not the root");
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
            return std::nullopt;
          }};
}

// A topic name relative to each robot's namespace (not resolved in this process's own).
keys::TextKind RobotTopicKind() {
  return {"robot topic", [](const std::string& text) -> std::optional<std::string> {
            if (!text.empty() && text.front() == '/')
              return std::string("relative to each robot's namespace, no leading '/'");
            try {
              transport::ResolveTopicName("/robot", text);
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
            return std::nullopt;
          }};
}

// A frame id checked as FrameKind's, of a kind of its own so that RunNode leaves it unprefixed: it
// is each robot's frame, prefixed by that robot's namespace, not this process's.
keys::TextKind RobotFrameKind() {
  return {"robot frame", [](const std::string& text) -> std::optional<std::string> { return FrameKind().check(text); }};
}

const keys::KeySet<AlignmentOptions>& AlignmentKeys() {
  using A = AlignmentOptions;
  using keys::Range;
  static const auto keys =
      keys::KeySet<A>()
          .Number("min_shared_landmarks", &A::min_shared_landmarks, Range::Closed(2, 1000), "",
                  "Landmarks a robot's map must share (and agree on) with the merged map to be aligned onto it.")
          .Number("inlier_distance_m", &A::inlier_distance_m, Range::Above(0.0), "m",
                  "A shared landmark within this of its merged partner after the fit agrees with it (Eq. M1).")
          .Number("min_baseline_m", &A::min_baseline_m, Range::AtLeast(0.0), "m",
                  "The two landmarks of an alignment hypothesis at least this far apart (Eq. M1).");
  return keys;
}

}  // namespace

const ProcessInfo<NodeConfig> kProcess{
    "map_merge", "Merges several robots' maps: /robotN/landmark_map -> /landmark_map, map -> robotN/map on /tf.",
    &LoadNodeConfig, &NodeKeys};

const keys::KeySet<NodeConfig>& NodeKeys() {
  using N = NodeConfig;
  static const auto keys =
      keys::KeySet<N>()
          .Words("robots", &N::robots,
                 "The robots' namespaces, e.g. [robot1, robot2]; the first with landmarks "
                 "is the merged map's frame.",
                 RobotNamespaceKind())
          .Text("robot_landmark_topic", &N::robot_landmark_topic,
                "Each robot's ddslam_msgs/LandmarkMap, in its namespace (/robot2/landmark_map).", RobotTopicKind())
          .Text("robot_map_frame", &N::robot_map_frame, "Each robot's map frame, under its namespace (robot2/map).",
                RobotFrameKind())
          .Text("output_topic", &N::output_topic, "The merged landmark map (latched).", TopicKind())
          .Text("tf_topic", &N::tf_topic, "Where map -> robotN/map goes for each aligned robot.", TopicKind())
          .Text("map_frame", &N::map_frame, "The merged map's frame.", FrameKind())
          .Include(&N::alignment, AlignmentKeys())
          .Text("save_dir", &N::save_dir,
                "At exit: the merged map (landmarks.csv) and each robot's alignment (alignments.csv) here "
                "(\"\": nothing saved).")
          .Require("robots", "needs at least one robot, e.g. [robot1, robot2]",
                   [](const N& c) { return !c.robots.empty(); });
  return keys;
}

NodeConfig LoadNodeConfig(const ConfigTree& tree) { return LoadKeys(NodeKeys(), tree, "map_merge"); }

}  // namespace ddslam::map_merge
