// The camera process's keys: the source, its settings, frames, the mount and what is published
// (docs/camera.md).
#include "node_config.hpp"

#include "common/key_loader.hpp"
#include "runtime/component.hpp"

namespace ddslam::camera {

const ProcessInfo<NodeConfig> kProcess{
    "camera",
    "Camera driver: V4L2 device, video file or image folder -> /camera/image_raw (+ /compressed), "
    "/camera/camera_info, mount on /tf_static.",
    &LoadNodeConfig, &NodeKeys};

namespace {

using keys::Range;

std::optional<std::string> NotAFourcc(const std::string& format) {
  if (!format.empty() && format.size() != 4) {
    return std::string("a V4L2 fourcc of 4 characters (MJPG, YUYV), or empty for the device's default");
  }
  return std::nullopt;
}

const keys::KeySet<SourceSettings>& SettingsKeys() {
  using S = SourceSettings;
  static const auto keys =
      keys::KeySet<S>()
          .Number("width_px", &S::width_px, Range::Closed(0, 16384), "px",
                  "Devices: requested width (0: the device's default).")
          .Number("height_px", &S::height_px, Range::Closed(0, 16384), "px",
                  "Devices: requested height (0: the device's default).")
          .Number("fps", &S::fps, Range::Closed(0.0, 1000.0), "Hz",
                  "Devices: requested rate; folders: their rate (0: 10 Hz).")
          .Text("pixel_format", &S::pixel_format, "Devices: V4L2 fourcc (MJPG, YUYV); \"\": the device's default.",
                {"fourcc", NotAFourcc})
          .Text("stamps_file", &S::stamps_file, "Folders: one stamp (s) per image, or \"NAME STAMP\" lines.")
          .Flag("loop", &S::loop, "Files: start again at the end.");
  return keys;
}

}  // namespace

const keys::KeySet<NodeConfig>& NodeKeys() {
  using N = NodeConfig;
  static const auto keys =
      keys::KeySet<N>()
          .Text("source", &N::source, "device:/dev/video0 | video:FILE | folder:DIR (required).")
          .Include(&N::settings, SettingsKeys())
          .Number("playback_rate", &N::playback_rate, Range::Closed(1e-3, 1000.0), "", "Files: 1 = their own rate.")
          .Flag("use_file_stamps", &N::use_file_stamps, "Files: stamp by their own clock (else the system clock).")
          .Flag("exit_at_end", &N::exit_at_end, "Files: the process ends after the last frame.")
          .Number("reconnect_period_s", &N::reconnect_period_s, Range::Closed(0.01, 3600.0), "s",
                  "Devices: retry period after a failure.")
          .Text("calibration_file", &N::calibration_file,
                "ROS camera_info YAML or OpenCV YAML; \"\": an uncalibrated camera_info.")
          .Text("frame_id", &N::frame_id, "The images' (optical) frame.", FrameKind())
          .Text("camera_frame", &N::camera_frame, "The camera body's frame.", FrameKind())
          .Text("base_frame", &N::base_frame, "The robot's frame.", FrameKind())
          .Flag("publish_mount", &N::publish_mount, "base_frame -> camera_frame -> frame_id on /tf_static.")
          .Numbers("mount", {&N::mount_x_m, &N::mount_y_m, &N::mount_z_m, &N::mount_yaw_rad}, Range::Any(),
                   "m, m, m, rad", "x, y, z, yaw of camera_frame on base_frame.")
          .Choice("encoding", &N::mono, {{"bgr8", false}, {"mono8", true}}, "The raw images' encoding.")
          .Flag("publish_raw", &N::publish_raw, "Publish sensor_msgs/Image on image_topic.")
          .Flag("publish_compressed", &N::publish_compressed, "Publish JPEG CompressedImage on compressed_topic.")
          .Number("jpeg_quality", &N::jpeg_quality, Range::Closed(1, 100), "", "The compressed images' JPEG quality.")
          .Text("image_topic", &N::image_topic, "Where raw images go.", TopicKind())
          .Text("compressed_topic", &N::compressed_topic, "Where compressed images go.", TopicKind())
          .Text("camera_info_topic", &N::camera_info_topic, "Where sensor_msgs/CameraInfo goes.", TopicKind())
          .Require("source", "required: device:/dev/video0, video:FILE or folder:DIR",
                   [](const N& c) { return !c.source.empty(); })
          .Require("camera_frame", "base_frame, camera_frame and frame_id must be three different frames",
                   [](const N& c) { return c.frame_id != c.camera_frame && c.camera_frame != c.base_frame; })
          .Require("publish_raw", "publish_raw and publish_compressed are both off",
                   [](const N& c) { return c.publish_raw || c.publish_compressed; });
  return keys;
}

NodeConfig LoadNodeConfig(const ConfigTree& tree) { return LoadKeys(NodeKeys(), tree, "camera"); }

}  // namespace ddslam::camera
