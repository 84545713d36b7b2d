#pragma once
// Everything the aruco process reads from configuration (node_config.cpp declares every key).
#include <map>
#include <string>

#include "aruco/marker_detector.hpp"
#include "aruco/marker_measurement.hpp"
#include "common/config.hpp"
#include "common/topics.hpp"
#include "keys/key_set.hpp"

namespace ddslam::aruco {

struct NodeConfig {
  // raw: sensor_msgs/Image on image_topic; compressed: CompressedImage on compressed_topic.
  bool compressed_input = false;
  std::string image_topic = std::string(topics::kCameraImage);
  std::string compressed_topic = std::string(topics::kCameraImageCompressed);
  std::string camera_info_topic = std::string(topics::kCameraInfo);
  std::string calibration_file;  // instead of camera_info when set
  std::string output_topic = std::string(topics::kLandmarks);
  std::string markers_topic = std::string(topics::kArucoMarkers);
  std::string status_topic = std::string(topics::kArucoStatus);
  bool debug_image = false;
  std::string debug_image_topic = std::string(topics::kArucoDebugImage);
  std::string base_frame = "base_link";
  // The camera's optical frame on base_frame: from /tf_static (the image's frame_id) when known,
  // else camera_mount [x_m, y_m, z_m, yaw_rad] (a camera_link whose optical axis is level).
  bool mount_from_tf_static = true;
  double mount_x_m = 0, mount_y_m = 0, mount_z_m = 0.2, mount_yaw_rad = 0;
  std::string dictionary = "DICT_6X6_250";
  double marker_size_m = 0.25;
  std::map<int, double> marker_sizes_m;  // per-id sizes
  double max_range_m = 10;
  // Images that arrive before any camera_info are held (at most this long, wall clock) so the
  // first frames of a stream are not lost to discovery order.
  double calibration_wait_s = 2.0;
  // With mount_from_tf_static, frames wait (wall clock) at most this long for the /tf_static chain
  // of their frame_id; then camera_mount is used, logged.
  double mount_wait_s = 2.0;
  DetectorConfig detector;
  SightingNoiseModel noise;
};

// The process's keys under `aruco:`, declared once (docs/configuration.md lists them).
const keys::KeySet<NodeConfig>& NodeKeys();
// Reads the `aruco` section; throws ConfigError naming the key.
NodeConfig LoadNodeConfig(const ConfigTree& tree);
// The process: its executable name (the log tag), its --help line and LoadNodeConfig.
extern const ProcessInfo<NodeConfig> kProcess;

}  // namespace ddslam::aruco
