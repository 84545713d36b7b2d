// The one place the aruco parameters are read from configuration.
#include "node_config.hpp"

#include <cstdlib>

#include "aruco/dictionary.hpp"
#include "common/component.hpp"

namespace ddslam::aruco {

NodeConfig LoadNodeConfig(const ConfigTree& tree) {
  NodeConfig c;
  const ConfigSection s(tree, "aruco");
  s.GetEnum<bool>("input", c.compressed_input, {{"raw", false}, {"compressed", true}});
  GetTopic(s, "image_topic", c.image_topic);
  GetTopic(s, "compressed_topic", c.compressed_topic);
  GetTopic(s, "camera_info_topic", c.camera_info_topic);
  s.Get("calibration_file", c.calibration_file);
  GetTopic(s, "output_topic", c.output_topic);
  GetTopic(s, "markers_topic", c.markers_topic);
  GetTopic(s, "status_topic", c.status_topic);
  s.Get("debug_image", c.debug_image);
  GetTopic(s, "debug_image_topic", c.debug_image_topic);
  s.Get("base_frame", c.base_frame);
  if (c.base_frame.empty() || c.base_frame[0] == '/') s.Fail("base_frame", "a frame id, not empty, no leading '/'");
  s.Get("mount_from_tf_static", c.mount_from_tf_static);
  GetCameraMount(s, "camera_mount", c.mount_x_m, c.mount_y_m, c.mount_z_m, c.mount_yaw_rad);
  s.Get("dictionary", c.dictionary);
  try {
    c.detector.dictionary = LoadDictionary(c.dictionary);
  } catch (const std::exception& e) {  // an unknown name or a file that is not a dictionary
    s.Fail("dictionary", e.what());
  }
  s.Get("marker_size_m", c.marker_size_m, 0.005, 10.0);
  const int ids = c.detector.dictionary->bytesList.rows;
  // `marker_sizes_m: {}` (no per-id sizes) is a leaf of its own.
  if (const YAML::Node* sizes = tree.Find("aruco.marker_sizes_m"); sizes && !(sizes->IsMap() && sizes->size() == 0)) {
    s.Fail("marker_sizes_m", "expected a map of marker id: side in m, e.g. {\"23\": 0.1}");
  }
  for (const std::string& key : tree.KeysUnder("aruco.marker_sizes_m")) {
    const std::string name = key.substr(std::string("aruco.marker_sizes_m.").size());
    const ConfigSection sizes = s.Sub("marker_sizes_m");
    char* end = nullptr;
    const long id = std::strtol(name.c_str(), &end, 10);
    if (end == name.c_str() || *end != '\0' || id < 0 || id >= ids) {
      sizes.Fail(name, "marker ids of " + c.dictionary + " are integers 0.." + std::to_string(ids - 1));
    }
    double size = c.marker_size_m;
    sizes.Get(name, size, 0.005, 10.0);
    c.marker_sizes_m[static_cast<int>(id)] = size;
  }
  s.Get("max_range_m", c.max_range_m, 0.01, 1000.0);
  s.Get("calibration_wait_s", c.calibration_wait_s, 0.0, 3600.0);
  s.Get("mount_wait_s", c.mount_wait_s, 0.0, 3600.0);
  const ConfigSection d = s.Sub("detector");
  d.Get("fast", c.detector.fast);
  d.GetInt("fast_threshold_window_px", c.detector.fast_threshold_window_px, 3, 99);
  d.Get("subpixel_refinement", c.detector.subpixel_refinement);
  d.Get("low_contrast_recovery", c.detector.low_contrast_recovery);
  d.Get("low_contrast_stddev", c.detector.low_contrast_stddev, 0.0, 255.0);
  d.Get("small_marker_upscale", c.detector.small_marker_upscale);
  d.Get("small_marker_side_px", c.detector.small_marker_side_px, 8.0, 1000.0);
  d.GetInt("max_upscaled_candidates", c.detector.max_upscaled_candidates, 0, 1000);
  d.Get("roi_tracking", c.detector.roi_tracking);
  d.GetInt("track_frames", c.detector.track_frames, 0, 1000);
  const ConfigSection n = s.Sub("noise");
  n.Get("corner_sigma_px", c.noise.corner_sigma_px, 0.0, 100.0);
  n.Get("min_range_sigma_m", c.noise.min_range_sigma_m, 0.0, 100.0);
  n.Get("min_bearing_sigma_rad", c.noise.min_bearing_sigma_rad, 0.0, 10.0);
  if (!(c.noise.corner_sigma_px > 0 || c.noise.min_range_sigma_m > 0)) {
    n.Fail("min_range_sigma_m", "with corner_sigma_px 0 the range sigma needs a floor > 0");
  }
  if (!(c.noise.corner_sigma_px > 0 || c.noise.min_bearing_sigma_rad > 0)) {
    n.Fail("min_bearing_sigma_rad", "with corner_sigma_px 0 the bearing sigma needs a floor > 0");
  }
  return c;
}

}  // namespace ddslam::aruco
