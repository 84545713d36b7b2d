#pragma once
// Everything the tinyslam process reads from configuration: the core's parameters plus topics,
// frames and publishing (declared in node_config.cpp).
#include <optional>
#include <string>

#include "common/checkpoint_file.hpp"
#include "common/config.hpp"
#include "common/topics.hpp"
#include "grid/geometry.hpp"
#include "keys/key_set.hpp"
#include "tinyslam/config.hpp"
#include "tinyslam/scan_pairing.hpp"

namespace ddslam::tinyslam {

struct NodeConfig {
  TinySlamConfig core;
  // mapping: SLAM. localization: track the pose on a fixed map (tinyslam/localization.hpp), the
  // map from localization.map_yaml or, when that is empty, from localization.map_topic (map_server's
  // latched /map); nothing is inserted, checkpoints are off.
  enum class Mode { kMapping, kLocalization } mode = Mode::kMapping;
  std::string localization_map_yaml;
  std::string localization_map_topic = std::string(topics::kMap);
  // The initial pose in map_frame (nullopt: searched over the whole map at the first scan), and the
  // topic that sets it at any time (geometry_msgs/PoseWithCovarianceStamped: rviz2's "2D Pose Estimate").
  std::optional<grid::Pose2> localization_initial_pose;
  std::string initial_pose_topic = std::string(topics::kInitialPose);
  std::string scan_topic = std::string(topics::kScan);
  std::string odom_topic = std::string(topics::kOdom);
  std::string imu_topic = std::string(topics::kImu);
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  // Pose of the laser on the robot (x m, y m, yaw rad), used unless /tf_static has base_frame -> the
  // scan's frame (lidar_ingest publishes it) and use_tf_static_mount is true.
  grid::Pose2 laser_mount;
  bool use_tf_static_mount = true;
  // With use_tf_static_mount: the first scans wait up to this (wall clock) for their frame's mount on
  // /tf_static (it may arrive just after them: another topic), then go with laser_mount.
  double mount_wait_s = 2.0;
  // /map is published every this many seconds of data time (scan stamps), and at shutdown.
  double map_publish_period_s = 5.0;
  // /trajectory with each /map carries at most this many poses (evenly thinned, always the newest),
  // so a viewer's path stays bounded on a long run; the one at shutdown carries every pose. 0: all.
  size_t trajectory_publish_max_poses = 5000;
  // process_every_scan (true: every scan in order, lossless replay; false: when scans queue up behind
  // the matcher, only the newest is processed, live 40 Hz), odom_wait_s (live, wall clock),
  // jump_back_s and jump_ahead_s (stamp jumps per stream).
  ScanPairingConfig pairing;
  // Checkpoints (checkpoint.dir, checkpoint.period_s) and resuming from one (resume.from, resume.mode).
  CheckpointConfig checkpoint;
};

// The process's keys under `tinyslam:`, declared once (docs/configuration.md lists them).
const keys::KeySet<NodeConfig>& NodeKeys();
// Reads the `tinyslam` section; throws ConfigError naming the key.
NodeConfig LoadNodeConfig(const ConfigTree& tree);
// The process: its executable name (the log tag), its --help line and LoadNodeConfig.
extern const ProcessInfo<NodeConfig> kProcess;

}  // namespace ddslam::tinyslam
