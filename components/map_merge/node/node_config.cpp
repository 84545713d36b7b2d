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

const keys::KeySet<GridAlignmentOptions>& GridKeys() {
  using G = GridAlignmentOptions;
  using keys::Range;
  static const auto keys =
      keys::KeySet<G>()
          .Number("match_resolution_m", &G::match_resolution_m, Range::Closed(0.01, 1.0), "m",
                  "Both grids are reduced to this for the search (a coarse cell is occupied when any of its cells "
                  "is; Eq. G1).")
          .Number("blur_sigma_m", &G::blur_sigma_m, Range::Closed(0.01, 1.0), "m",
                  "The merged grid's likelihood field around its walls (Eq. G1).")
          .Number("free_penalty", &G::free_penalty, Range::Closed(0.0, 10.0), "",
                  "What a robot's wall laid over known free space costs in the search, against 1 for one on a wall "
                  "(Eq. G1).")
          .Number("max_points", &G::max_points, Range::Closed(10, 100000), "",
                  "The robot's wall cells matched, evenly taken (Eq. G1).")
          .Number("min_wall_points", &G::min_wall_points, Range::Closed(1, 100000), "",
                  "A robot grid with fewer wall cells (reduced) is not matched yet.")
          .Number("peaks", &G::peaks, Range::Closed(1, 256), "",
                  "The best places of the whole-map search that are checked (Eq. G1, G2).")
          .Number("min_overlap_m2", &G::min_overlap_m2, Range::AtLeast(0.0), "m^2",
                  "The known area the two grids must share (Eq. G2).")
          .Number("min_agreement", &G::min_agreement, Range::Closed(0.0, 1.0), "",
                  "Of the robot's walls that agree and all conflicting cells, the walls at least this (Eq. G2).")
          .Number("ambiguity_ratio", &G::ambiguity_ratio, Range::Closed(0.0, 1.0), "",
                  "The second best place's support must be below this times the best's, else the robot stays "
                  "apart (Eq. G3).")
          .Number("refine_window_m", &G::refine_window_m, Range::Above(0.0), "m",
                  "Once aligned, a new grid is matched within +- this of the last alignment (Eq. G4).")
          .Number("refine_window_rad", &G::refine_window_rad, Range::Above(0.0), "rad",
                  "And within +- this in yaw (Eq. G4).");
  return keys;
}

const keys::KeySet<SightingOptions>& SightingKeys() {
  using S = SightingOptions;
  using keys::Range;
  static const auto keys =
      keys::KeySet<S>()
          .Number("min_sightings", &S::min_sightings, Range::Closed(2, 100000), "",
                  "Sightings between a robot and the placed robots needed to place it (Eq. C1).")
          .Number("sigma_m", &S::sigma_m, Range::Above(0.0), "m",
                  "How well a sighting's two points are known: range, bearing and both poses (Eq. C1).")
          .Number("inlier_distance_m", &S::inlier_distance_m, Range::Above(0.0), "m",
                  "A sighting's pair within this after the fit agrees with it (Eq. M1).")
          .Number("min_baseline_m", &S::min_baseline_m, Range::AtLeast(0.0), "m",
                  "The two pairs of an alignment hypothesis at least this far apart (Eq. M1).")
          .Number("max_pairs", &S::max_pairs, Range::Closed(2, 2000), "",
                  "Sightings taken, evenly in time (every two are a hypothesis).")
          .Number("max_gap_s", &S::max_gap_s, Range::Above(0.0), "s",
                  "A trajectory is interpolated only between poses this close in time.");
  return keys;
}

}  // namespace

const ProcessInfo<NodeConfig> kProcess{
    "map_merge",
    "Merges several robots' maps: /robotN/landmark_map -> /landmark_map, /robotN/map -> /map, map -> robotN/map on "
    "/tf.",
    &LoadNodeConfig, &NodeKeys};

const keys::KeySet<NodeConfig>& NodeKeys() {
  using N = NodeConfig;
  using keys::Range;
  static const auto keys =
      keys::KeySet<N>()
          .Words("robots", &N::robots,
                 "The robots' namespaces, e.g. [robot1, robot2]; the first with landmarks "
                 "is the merged map's frame.",
                 RobotNamespaceKind())
          .Text("robot_landmark_topic", &N::robot_landmark_topic,
                "Each robot's ddslam_msgs/LandmarkMap, in its namespace (/robot2/landmark_map).", RobotTopicKind())
          .Text("robot_grid_topic", &N::robot_grid_topic,
                "Each robot's nav_msgs/OccupancyGrid, in its namespace (/robot2/map).", RobotTopicKind())
          .Text("robot_trajectory_topic", &N::robot_trajectory_topic,
                "Each robot's nav_msgs/Path in its map frame, in its namespace (/robot2/trajectory).", RobotTopicKind())
          .Text("robot_sightings_topic", &N::robot_sightings_topic,
                "Each robot's sightings of the others (ddslam_msgs/LandmarkObservationArray, marker_id: the robot "
                "seen), in its namespace (/robot2/robot_sightings).",
                RobotTopicKind())
          .Text("robot_map_frame", &N::robot_map_frame, "Each robot's map frame, under its namespace (robot2/map).",
                RobotFrameKind())
          .Text("output_topic", &N::output_topic, "The merged landmark map (latched).", TopicKind())
          .Text("grid_output_topic", &N::grid_output_topic, "The merged occupancy grid (latched).", TopicKind())
          .Text("status_topic", &N::status_topic,
                "ddslam_msgs/MapMergeStatus: every robot's alignment and why a robot is apart.", TopicKind())
          .Text("tf_topic", &N::tf_topic, "Where map -> robotN/map goes for each aligned robot.", TopicKind())
          .Text("map_frame", &N::map_frame, "The merged map's frame.", FrameKind())
          .Include(&N::alignment, AlignmentKeys())
          .Flag("merge_grids", &N::merge_grids,
                "Subscribe to the robots' grids: a robot no landmark aligns is aligned by its grid, and the grids "
                "are merged onto /map.")
          .Flag("use_sightings", &N::use_sightings,
                "The robots' sightings of each other (a sighting's marker_id N is robot robotN) place a robot no "
                "landmark places, and give every robot's frame by sightings alone in alignments.csv.")
          .Number("update_period_s", &N::update_period_s, Range::Closed(0.01, 3600.0), "s",
                  "Wall time between two merges of the grids and the sightings while they arrive (a whole-map "
                  "search takes about a second).")
          .Section("grid", &N::grid, GridKeys())
          .Section("sightings", &N::sightings, SightingKeys())
          .Text("save_dir", &N::save_dir,
                "At exit: the merged landmarks (landmarks.csv), each robot's alignment (alignments.csv) and the "
                "merged grid (map.pgm, map.yaml) here (\"\": nothing saved).")
          .Require("robots", "needs at least one robot, e.g. [robot1, robot2]",
                   [](const N& c) { return !c.robots.empty(); });
  return keys;
}

NodeConfig LoadNodeConfig(const ConfigTree& tree) { return LoadKeys(NodeKeys(), tree, "map_merge"); }

}  // namespace ddslam::map_merge
