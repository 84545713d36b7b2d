#pragma once
// Everything the fastslam process reads from configuration: the core's parameters plus topics,
// frames, publishing periods and the input merge (node_config.cpp declares every key).
#include <optional>
#include <string>

#include "common/checkpoint_file.hpp"
#include "common/config.hpp"
#include "common/topics.hpp"
#include "fastslam/config.hpp"
#include "keys/key_set.hpp"

namespace ddslam::fastslam {

// Localization on a saved landmark map (mode: localization; FastSlam::StartLocalization).
struct LocalizationConfig {
  std::string landmark_map;        // `id,x_m,y_m` CSV (ddslam run's landmarks.csv) or MRCLAM's Landmark_Groundtruth.dat
  double landmark_sigma_m = 0.05;  // each loaded landmark's position sigma per axis (the files give none)
  std::optional<grid::Pose2> initial_pose;  // none: global localization over the map
  double initial_sigma_xy_m = 0.1;
  double initial_sigma_yaw_rad = 0.1;
  double global_margin_m = 2.0;    // global: particles over the landmarks' bounding box grown by this
  double converged_sigma_m = 0.5;  // the status says tracking once the particles' position sigma is under this
  std::string initial_pose_topic = "/initialpose";  // geometry_msgs/PoseWithCovarianceStamped re-seeds the particles
  // Recovery (FastSlam::set_relocalisation): a sighting this many squared sigmas from every
  // particle's prediction, in this many observation sets in a row, redraws the particles on it. 0: off.
  double relocalise_mahalanobis2 = 25.0;
  int relocalise_after_sets = 3;
  // A respawned process (resume.mode: respawn) localizes globally: the configured initial pose is
  // where the robot started, not where it is.
  bool restarted = false;
};

struct NodeConfig {
  FastSlamConfig core;
  bool localization = false;  // mode: localization (else mapping)
  LocalizationConfig localize;
  std::string odom_topic = std::string(topics::kOdom);
  std::string landmarks_topic = std::string(topics::kLandmarks);
  std::string scan_topic = std::string(topics::kScan);  // subscribed only with the grid enabled
  // The laser's pose on base_frame when /tf_static does not give it (or use_tf_static_mount is false).
  grid::Pose2 laser_mount;
  bool use_tf_static_mount = true;
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  // true: odometry and observations are merged strictly by stamp (lossless replay: results do not
  // depend on arrival order or speed); false (live): an event waits at most merge_wait_s of
  // wall-clock time for the other streams.
  bool process_every_message = false;
  double merge_wait_s = 0.5;
  // A stream whose stamps step back more than this restarted (its queue is dropped; after an
  // odometry restart the filter re-anchors its odometry).
  double jump_back_s = 1.0;
  // An odometry pose farther from the previous one than this speed (plus 0.5 m) allows: the source
  // restarted its dead reckoning; 0: off.
  double odom_max_speed_mps = 5.0;
  double landmark_map_period_s = 1.0;  // data time between /landmark_map (+ markers) publications
  double particles_period_s = 0.5;     // ... and between /particles publications
  double trajectory_period_s = 30.0;   // ... and between /trajectory publications
  // /trajectory while running carries at most this many poses (evenly thinned, always the newest);
  // the one at shutdown carries every pose. 0: all.
  size_t trajectory_publish_max_poses = 5000;
  double ellipse_sigmas = 2.0;  // covariance ellipses drawn at this many standard deviations
  double map_period_s = 5.0;    // data time between /map publications (the best particle's grid)
  // Checkpoints (checkpoint.dir, checkpoint.period_s) and resuming from one (resume.from, resume.mode).
  CheckpointConfig checkpoint;
};

// The process's keys under `fastslam:`, declared once (docs/configuration.md lists them).
const keys::KeySet<NodeConfig>& NodeKeys();
// Reads the `fastslam` section; throws ConfigError naming the key.
NodeConfig LoadNodeConfig(const ConfigTree& tree);
// The process: its executable name (the log tag), its --help line and LoadNodeConfig.
extern const ProcessInfo<NodeConfig> kProcess;

}  // namespace ddslam::fastslam
