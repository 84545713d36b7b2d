#pragma once
// Everything the camera process reads from configuration (config/camera.yaml lists every key).
#include <string>

#include "camera/image_source.hpp"
#include "common/config.hpp"
#include "common/topics.hpp"
#include "keys/key_set.hpp"

namespace ddslam::camera {

struct NodeConfig {
  // device:/dev/videoN (V4L2), video:FILE, folder:DIR, or a bare path (see OpenImageSource).
  std::string source;
  double playback_rate = 1.0;       // files: 1 = their own rate, 2 = twice as fast
  bool use_file_stamps = false;     // files: stamp by the files' clock; else the system clock at publish
  bool exit_at_end = true;          // files: stop the process after the last frame (unless loop)
  double reconnect_period_s = 1.0;  // devices: how often to retry opening after a failure
  std::string calibration_file;     // ROS camera_info YAML or OpenCV YAML; "" publishes an uncalibrated camera_info
  std::string frame_id = "camera_optical_frame";
  std::string camera_frame = "camera_link";
  std::string base_frame = "base_link";
  bool publish_mount = true;  // base_frame -> camera_frame -> frame_id on /tf_static
  double mount_x_m = 0, mount_y_m = 0, mount_z_m = 0.2, mount_yaw_rad = 0;
  bool mono = false;  // publish mono8 instead of bgr8
  bool publish_raw = true;
  bool publish_compressed = false;
  int jpeg_quality = 90;
  std::string image_topic = std::string(topics::kCameraImage);
  std::string compressed_topic = std::string(topics::kCameraImageCompressed);
  std::string camera_info_topic = std::string(topics::kCameraInfo);
  SourceSettings settings;  // what the source is asked for (size, rate, stamps, loop)
};

// The process's keys under `camera:`, declared once (docs/configuration.md lists them).
const keys::KeySet<NodeConfig>& NodeKeys();
// Reads the `camera` section; throws ConfigError naming the key.
NodeConfig LoadNodeConfig(const ConfigTree& tree);
// The process: its executable name (the log tag), its --help line and LoadNodeConfig.
extern const ProcessInfo<NodeConfig> kProcess;

}  // namespace ddslam::camera
