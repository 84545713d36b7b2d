// The tinyslam process's keys: the core's (tinyslam/config_keys.hpp) plus topics, frames, publishing.
#include "node_config.hpp"

#include "common/key_loader.hpp"
#include "runtime/component.hpp"
#include "tinyslam/config_keys.hpp"

namespace ddslam::tinyslam {

const ProcessInfo<NodeConfig> kProcess{
    "tinyslam", "tinySLAM: grid SLAM from /scan and /odom; publishes /pose, /tf, /map, /trajectory.", &LoadNodeConfig,
    &NodeKeys};

const keys::KeySet<NodeConfig>& NodeKeys() {
  using N = NodeConfig;
  using keys::Range;
  static const auto keys =
      keys::KeySet<N>()
          .Choice("mode", &N::mode, {{"mapping", N::Mode::kMapping}, {"localization", N::Mode::kLocalization}},
                  "mapping: SLAM; localization: track the pose on a fixed map (docs/tinyslam.md).")
          .Text("scan_topic", &N::scan_topic, "The sensor_msgs/LaserScan input.", TopicKind())
          .Text("odom_topic", &N::odom_topic, "The nav_msgs/Odometry input.", TopicKind())
          .Text("imu_topic", &N::imu_topic, "The sensor_msgs/Imu input (motion.source imu).", TopicKind())
          .Text("map_frame", &N::map_frame, "The map's frame.", FrameKind())
          .Text("odom_frame", &N::odom_frame, "The odometry's frame (map -> odom is published).", FrameKind())
          .Text("base_frame", &N::base_frame, "The robot's frame.", FrameKind())
          .Pose("laser_mount", &N::laser_mount, "The laser on base_frame, unless /tf_static has it.")
          .Flag("use_tf_static_mount", &N::use_tf_static_mount,
                "base_frame -> the scan's frame from /tf_static (lidar_ingest publishes it) wins over laser_mount.")
          .Number("mount_wait_s", &N::mount_wait_s, Range::Closed(0.0, 600.0), "s",
                  "The first scans wait this long (wall clock) for their mount on /tf_static, then use laser_mount.")
          .Number("map_publish_period_s", &N::map_publish_period_s, Range::Closed(0.0, 3600.0), "s",
                  "Data time between /map and /trajectory publications (and one at shutdown).")
          .Number("trajectory_publish_max_poses", &N::trajectory_publish_max_poses, Range::Closed(0, 100000000), "",
                  "/trajectory is thinned to this many poses while running; every pose at shutdown; 0: all.")
          .Include(&N::pairing, ScanPairingKeys())
          .Include(&N::checkpoint, CheckpointKeys())
          .Include(&N::core, TinySlamKeys())
          .Text("localization.map_yaml", &N::localization_map_yaml,
                "A nav2 map.yaml to localize on (\"\": the map on localization.map_topic).")
          .Text("localization.map_topic", &N::localization_map_topic,
                "The latched map to localize on (map_server.load_map_yaml publishes it).", TopicKind())
          .OptionalPose("localization.initial_pose", &N::localization_initial_pose,
                        "The initial pose in map_frame; []: searched over the whole map at the first scan.")
          .Text("localization.initial_pose_topic", &N::initial_pose_topic,
                "geometry_msgs/PoseWithCovarianceStamped that sets the pose (rviz2's 2D Pose Estimate).", TopicKind())
          .Require(
              "motion.source", "scans and imu (no odometry) are for mapping: localization predicts from odometry",
              [](const N& c) { return c.mode == N::Mode::kMapping || c.core.motion.source == MotionSource::kOdometry; })
          // A lossless replay gives the same trajectory every run: corrections land at fixed nodes.
          // Scans alone, a scan is ready as soon as it is taken (with a gyro, once the gyro has passed it).
          .Then([](N& c) {
            c.core.loop_closure.deterministic = c.pairing.process_every_scan;
            c.pairing.scans_alone = c.core.motion.source != MotionSource::kOdometry;
            c.pairing.gyro_gated = c.core.motion.source == MotionSource::kImu;
          });
  return keys;
}

NodeConfig LoadNodeConfig(const ConfigTree& tree) { return LoadKeys(NodeKeys(), tree, "tinyslam"); }

}  // namespace ddslam::tinyslam
