// The one place the camera parameters are read from configuration.
#include "node_config.hpp"

#include <cmath>

#include "common/component.hpp"

namespace ddslam::camera {

NodeConfig LoadNodeConfig(const ConfigTree& tree) {
  NodeConfig c;
  const ConfigSection s(tree, "camera");
  s.Get("source", c.source);
  if (c.source.empty()) s.Fail("source", "required: device:/dev/video0, video:FILE or folder:DIR");
  s.GetInt("width_px", c.settings.width_px, 0, 16384);
  s.GetInt("height_px", c.settings.height_px, 0, 16384);
  s.Get("fps", c.settings.fps, 0.0, 1000.0);
  s.Get("pixel_format", c.settings.pixel_format);
  if (!c.settings.pixel_format.empty() && c.settings.pixel_format.size() != 4) {
    s.Fail("pixel_format", "a V4L2 fourcc of 4 characters (MJPG, YUYV), or empty for the device's default");
  }
  s.Get("stamps_file", c.settings.stamps_file);
  s.Get("loop", c.settings.loop);
  s.Get("playback_rate", c.playback_rate, 1e-3, 1000.0);
  s.Get("use_file_stamps", c.use_file_stamps);
  s.Get("exit_at_end", c.exit_at_end);
  s.Get("reconnect_period_s", c.reconnect_period_s, 0.01, 3600.0);
  s.Get("calibration_file", c.calibration_file);
  s.Get("frame_id", c.frame_id);
  s.Get("camera_frame", c.camera_frame);
  s.Get("base_frame", c.base_frame);
  for (const auto& [key, frame] : {std::pair{"frame_id", &c.frame_id}, std::pair{"camera_frame", &c.camera_frame},
                                   std::pair{"base_frame", &c.base_frame}}) {
    if (frame->empty() || (*frame)[0] == '/') s.Fail(key, "a frame id, not empty, no leading '/'");
  }
  if (c.frame_id == c.camera_frame || c.camera_frame == c.base_frame) {
    s.Fail("camera_frame", "base_frame, camera_frame and frame_id must be three different frames");
  }
  s.Get("publish_mount", c.publish_mount);
  GetCameraMount(s, "mount", c.mount_x_m, c.mount_y_m, c.mount_z_m, c.mount_yaw_rad);
  s.GetEnum<bool>("encoding", c.mono, {{"bgr8", false}, {"mono8", true}});
  s.Get("publish_raw", c.publish_raw);
  s.Get("publish_compressed", c.publish_compressed);
  if (!c.publish_raw && !c.publish_compressed) s.Fail("publish_raw", "publish_raw and publish_compressed are both off");
  s.GetInt("jpeg_quality", c.jpeg_quality, 1, 100);
  GetTopic(s, "image_topic", c.image_topic);
  GetTopic(s, "compressed_topic", c.compressed_topic);
  GetTopic(s, "camera_info_topic", c.camera_info_topic);
  return c;
}

}  // namespace ddslam::camera
