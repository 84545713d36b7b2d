// The fastslam process's keys: the filter's (fastslam/config_keys.hpp) plus topics, frames, publishing
// and localization.
#include "node_config.hpp"

#include "common/key_loader.hpp"
#include "fastslam/config_keys.hpp"
#include "runtime/component.hpp"

namespace ddslam::fastslam {

const ProcessInfo<NodeConfig> kProcess{
    "fastslam", "FastSLAM: landmark SLAM from /odom and /landmarks; publishes /pose, /tf, /landmark_map.",
    &LoadNodeConfig, &NodeKeys};

namespace {

using keys::Range;

const keys::KeySet<LocalizationConfig>& LocalizationKeys() {
  using Z = LocalizationConfig;
  static const auto keys =
      keys::KeySet<Z>()
          .Text("landmark_map", &Z::landmark_map,
                "id,x_m,y_m CSV (the landmarks.csv of ddslam run) or MRCLAM's Landmark_Groundtruth.dat.")
          .Number("landmark_sigma_m", &Z::landmark_sigma_m, Range::Closed(1e-6, 100.0), "m",
                  "Each loaded landmark's position sigma per axis (the files give none).")
          .OptionalPose("initial_pose", &Z::initial_pose, "The initial pose in map_frame; []: global localization.")
          .Number("initial_sigma_xy_m", &Z::initial_sigma_xy_m, Range::Closed(0.0, 1000.0), "m",
                  "Particles spread around the initial pose with this sigma in x and y ...")
          .Number("initial_sigma_yaw_rad", &Z::initial_sigma_yaw_rad, Range::Closed(0.0, 10.0), "rad",
                  "... and this in yaw.")
          .Number("global_margin_m", &Z::global_margin_m, Range::Closed(0.0, 1000.0), "m",
                  "Global: particles over the landmarks' bounding box grown by this, any heading.")
          .Number("converged_sigma_m", &Z::converged_sigma_m, Range::Closed(1e-6, 1000.0), "m",
                  "/slam/status says tracking once the particles' position sigma is under this (else lost).")
          .Text("initial_pose_topic", &Z::initial_pose_topic,
                "geometry_msgs/PoseWithCovarianceStamped (rviz2's 2D Pose Estimate): particles re-seeded around it.",
                TopicKind())
          .Number("relocalise_mahalanobis2", &Z::relocalise_mahalanobis2, Range::Closed(0.0, 1e6), "",
                  "A sighting this many squared sigmas from every particle's prediction ...")
          .Number("relocalise_after_sets", &Z::relocalise_after_sets, Range::Closed(1, 1000000), "",
                  "... in this many observation sets in a row: particles drawn anew on it (0 above: off).");
  return keys;
}

// Localization maps nothing and keeps no session: a respawned process localizes anew, globally.
void SettleLocalization(NodeConfig& c) {
  if (!c.localization) return;
  c.localize.restarted =
      !c.checkpoint.resume_from.empty() && c.checkpoint.resume_mode == CheckpointConfig::ResumeMode::kRespawn;
  if (c.localize.restarted) c.localize.initial_pose.reset();
  c.core.grid.enabled = false;
  c.checkpoint.dir.clear();
  c.checkpoint.resume_from.clear();
}

}  // namespace

const keys::KeySet<NodeConfig>& NodeKeys() {
  using N = NodeConfig;
  static const auto keys =
      keys::KeySet<N>()
          .Choice("mode", &N::localization, {{"mapping", false}, {"localization", true}},
                  "mapping: SLAM; localization: on localization.landmark_map, never changing it (docs/fastslam.md).")
          .Section("localization", &N::localize, LocalizationKeys())
          .Text("odom_topic", &N::odom_topic, "The nav_msgs/Odometry input.", TopicKind())
          .Text("landmarks_topic", &N::landmarks_topic, "The landmark sightings input.", TopicKind())
          .Text("scan_topic", &N::scan_topic, "The sensor_msgs/LaserScan input, read only with the grid enabled.",
                TopicKind())
          .Pose("laser_mount", &N::laser_mount, "The laser on base_frame when /tf_static does not give it.")
          .Flag("use_tf_static_mount", &N::use_tf_static_mount,
                "The laser's mount from /tf_static wins over laser_mount.")
          .Text("map_frame", &N::map_frame, "The map's frame.", FrameKind())
          .Text("odom_frame", &N::odom_frame, "The odometry's frame (map -> odom is published).", FrameKind())
          .Text("base_frame", &N::base_frame, "The robot's frame.", FrameKind())
          .Flag("process_every_message", &N::process_every_message,
                "true (lossless replay): a strict merge of /odom and /landmarks by stamp; false: live.")
          .Number("merge_wait_s", &N::merge_wait_s, Range::Closed(0.0, 3600.0), "s",
                  "Live: an event waits at most this (wall clock) for the other streams.")
          .Number("jump_back_s", &N::jump_back_s, Range::Closed(0.0, 1e9), "s",
                  "A stream stepping back more than this, three samples in a row: restarted.")
          .Number("odom_max_speed_mps", &N::odom_max_speed_mps, Range::Closed(0.0, 1000.0), "m/s",
                  "An odometry jump faster than this (plus 0.5 m): its source restarted (0: off).")
          .Number("landmark_map_period_s", &N::landmark_map_period_s, Range::Closed(0.0, 3600.0), "s",
                  "Data time between /landmark_map and marker publications.")
          .Number("particles_period_s", &N::particles_period_s, Range::Closed(0.0, 3600.0), "s",
                  "Data time between /particles publications.")
          .Number("trajectory_period_s", &N::trajectory_period_s, Range::Closed(0.0, 3600.0), "s",
                  "Data time between /trajectory publications (and one at shutdown).")
          .Number("trajectory_publish_max_poses", &N::trajectory_publish_max_poses, Range::Closed(0, 100000000), "",
                  "/trajectory is thinned to this many poses while running; every pose at shutdown; 0: all.")
          .Number("ellipse_sigmas", &N::ellipse_sigmas, Range::Closed(0.1, 10.0), "",
                  "Covariance ellipses in the markers at this many standard deviations.")
          .Number("map_period_s", &N::map_period_s, Range::Closed(0.0, 3600.0), "s",
                  "Data time between /map publications (grid enabled).")
          .Include(&N::checkpoint, CheckpointKeys())
          .Include(&N::core, FastSlamKeys())
          .Require("localization.landmark_map",
                   "mode: localization needs the landmark map to localize on (a landmarks.csv of ddslam run)",
                   [](const N& c) { return !c.localization || !c.localize.landmark_map.empty(); })
          .Then(SettleLocalization);
  return keys;
}

NodeConfig LoadNodeConfig(const ConfigTree& tree) { return LoadKeys(NodeKeys(), tree, "fastslam"); }

}  // namespace ddslam::fastslam
