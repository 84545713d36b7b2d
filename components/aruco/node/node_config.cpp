// The aruco process's keys: inputs, the camera's mount, the dictionary and marker sizes, the detector
// and the sighting noise model (docs/aruco.md).
#include "node_config.hpp"

#include <cstdlib>

#include "aruco/dictionary.hpp"
#include "common/key_loader.hpp"
#include "runtime/component.hpp"

namespace ddslam::aruco {

const ProcessInfo<NodeConfig> kProcess{
    "aruco",
    "ArUco marker detection: /camera/image_raw (or /compressed) + /camera/camera_info -> /landmarks "
    "(range, bearing, covariance in base_link), /aruco/markers.",
    &LoadNodeConfig, &NodeKeys};

namespace {

using keys::Range;

const Range kMarkerSide = Range::Closed(0.005, 10.0);

const keys::KeySet<DetectorConfig>& DetectorKeys() {
  using D = DetectorConfig;
  static const auto keys =
      keys::KeySet<D>()
          .Flag("fast", &D::fast, "One adaptive-threshold window instead of OpenCV's three (docs/aruco.md).")
          .Number("fast_threshold_window_px", &D::fast_threshold_window_px, Range::Closed(3, 99), "px",
                  "The one window's side.")
          .Flag("subpixel_refinement", &D::subpixel_refinement, "Corners refined to subpixel precision.")
          .Flag("low_contrast_recovery", &D::low_contrast_recovery, "Dim frames: a second pass after CLAHE.")
          .Number("low_contrast_stddev", &D::low_contrast_stddev, Range::Closed(0.0, 255.0), "",
                  "A frame whose grey level's standard deviation is below this is dim.")
          .Flag("small_marker_upscale", &D::small_marker_upscale,
                "Undecoded candidates are searched again in a crop of their own, upscaled when small.")
          .Number("small_marker_side_px", &D::small_marker_side_px, Range::Closed(8.0, 1000.0), "px",
                  "A candidate smaller than this is upscaled to it.")
          .Number("max_upscaled_candidates", &D::max_upscaled_candidates, Range::Closed(0, 1000), "",
                  "At most this many candidates a frame are searched again, largest first.")
          .Flag("roi_tracking", &D::roi_tracking,
                "Markers of the last frames, missing now, are searched for around their last place.")
          .Number("track_frames", &D::track_frames, Range::Closed(0, 1000), "",
                  "... seen in the last this many frames.");
  return keys;
}

const keys::KeySet<SightingNoiseModel>& NoiseKeys() {
  using S = SightingNoiseModel;
  static const auto keys =
      keys::KeySet<S>()
          .Number("corner_sigma_px", &S::corner_sigma_px, Range::Closed(0.0, 100.0), "px",
                  "sigma_range = r^2 / (f s) * this / sqrt 2; sigma_bearing = this / (2 f).")
          .Number("min_range_sigma_m", &S::min_range_sigma_m, Range::Closed(0.0, 100.0), "m", "Floor of sigma_range.")
          .Number("min_bearing_sigma_rad", &S::min_bearing_sigma_rad, Range::Closed(0.0, 10.0), "rad",
                  "Floor of sigma_bearing.")
          .Require("min_range_sigma_m", "with corner_sigma_px 0 the range sigma needs a floor > 0",
                   [](const S& s) { return s.corner_sigma_px > 0 || s.min_range_sigma_m > 0; })
          .Require("min_bearing_sigma_rad", "with corner_sigma_px 0 the bearing sigma needs a floor > 0",
                   [](const S& s) { return s.corner_sigma_px > 0 || s.min_bearing_sigma_rad > 0; });
  return keys;
}

// `dictionary`: an OpenCV name or a dictionary file, loaded at once so a bad one is a config error.
void ReadDictionary(NodeConfig& c, const keys::Reader& reader, const std::string& key) {
  if (!reader.Has(key)) return;
  reader.Read(key, c.dictionary);
  try {
    c.detector.dictionary = LoadDictionary(c.dictionary);
  } catch (const std::exception& e) {  // an unknown name or a file that is not a dictionary
    reader.Fail(key, e.what());
  }
}

// `marker_sizes_m`: marker id -> side, each id one of the dictionary's (read after `dictionary`).
void ReadMarkerSizes(NodeConfig& c, const keys::Reader& reader, const std::string& key) {
  std::map<std::string, double> sizes;
  reader.Read(key, sizes);
  const int ids = c.detector.dictionary->bytesList.rows;
  for (const auto& [name, size_m] : sizes) {
    char* end = nullptr;
    const long id = std::strtol(name.c_str(), &end, 10);
    if (end == name.c_str() || *end != '\0' || id < 0 || id >= ids) {
      reader.Fail(key + "." + name, "marker ids of " + c.dictionary + " are integers 0.." + std::to_string(ids - 1));
    }
    if (!kMarkerSide.Contains(size_m)) {
      reader.Fail(key + "." + name, "must be in " + kMarkerSide.Text() + ", got " + keys::FormatNumber(size_m));
    }
    c.marker_sizes_m[static_cast<int>(id)] = size_m;
  }
}

std::string ShowMarkerSizes(const NodeConfig& c) {
  std::string text;
  for (const auto& [id, size_m] : c.marker_sizes_m) {
    text += (text.empty() ? "" : ", ") + std::string("\"") + std::to_string(id) + "\": " + keys::FormatNumber(size_m);
  }
  return "{" + text + "}";
}

}  // namespace

const keys::KeySet<NodeConfig>& NodeKeys() {
  using N = NodeConfig;
  static const auto keys =
      keys::KeySet<N>()
          .Choice("input", &N::compressed_input, {{"raw", false}, {"compressed", true}},
                  "raw: sensor_msgs/Image on image_topic; compressed: CompressedImage on compressed_topic.")
          .Text("image_topic", &N::image_topic, "The raw image input.", TopicKind())
          .Text("compressed_topic", &N::compressed_topic, "The compressed image input.", TopicKind())
          .Text("camera_info_topic", &N::camera_info_topic, "The sensor_msgs/CameraInfo input.", TopicKind())
          .Text("calibration_file", &N::calibration_file,
                "A ROS camera_info YAML or OpenCV YAML, used instead of camera_info (\"\": camera_info).")
          .Text("output_topic", &N::output_topic, "The landmark sightings published.", TopicKind())
          .Text("markers_topic", &N::markers_topic, "visualization_msgs/MarkerArray of the sightings.", TopicKind())
          .Text("status_topic", &N::status_topic, "The detector's status.", TopicKind())
          .Flag("debug_image", &N::debug_image, "An annotated frame on debug_image_topic.")
          .Text("debug_image_topic", &N::debug_image_topic, "Where the annotated frames go.", TopicKind())
          .Text("base_frame", &N::base_frame, "The robot's frame.", FrameKind())
          .Flag("mount_from_tf_static", &N::mount_from_tf_static,
                "The image frame's mount from /tf_static, when it is there.")
          .Numbers("camera_mount", {&N::mount_x_m, &N::mount_y_m, &N::mount_z_m, &N::mount_yaw_rad}, Range::Any(),
                   "m, m, m, rad", "Else: x, y, z, yaw of a level camera on base_frame.")
          .Custom({"dictionary", "text", "", "", "",
                   "An OpenCV name (DICT_4X4_50 ... DICT_APRILTAG_36h11) or a dictionary file FILE.yml."},
                  ReadDictionary, [](const N& c) { return "\"" + c.dictionary + "\""; })
          .Number("marker_size_m", &N::marker_size_m, kMarkerSide, "m", "Side of a marker's black square.")
          .Custom({"marker_sizes_m", "map", "", "m", "id: " + kMarkerSide.Text(), "Per-id sides, e.g. {\"23\": 0.1}."},
                  ReadMarkerSizes, ShowMarkerSizes)
          .Number("max_range_m", &N::max_range_m, Range::Closed(0.01, 1000.0), "m",
                  "Farther sightings are not published.")
          .Number("calibration_wait_s", &N::calibration_wait_s, Range::Closed(0.0, 3600.0), "s",
                  "Frames before the first camera_info wait this long (wall clock).")
          .Number("mount_wait_s", &N::mount_wait_s, Range::Closed(0.0, 3600.0), "s",
                  "Frames wait this long for their frame's /tf_static chain, then use camera_mount.")
          .Section("detector", &N::detector, DetectorKeys())
          .Section("noise", &N::noise, NoiseKeys());
  return keys;
}

NodeConfig LoadNodeConfig(const ConfigTree& tree) { return LoadKeys(NodeKeys(), tree, "aruco"); }

}  // namespace ddslam::aruco
