// `ddslam aruco detect` (see aruco_verb.hpp). Exit codes: 0 the image was searched, 2 bad usage,
// 3 an unreadable image or calibration file.
#include "aruco_verb.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "aruco/dictionary.hpp"
#include "aruco/marker_detector.hpp"
#include "aruco/marker_measurement.hpp"
#include "camera/calibration_file.hpp"
#include "cli_args.hpp"
#include "runtime/component.hpp"
#include "verb_table.hpp"

namespace ddslam::cli {

namespace {

// Markers found in `grey`, their corners in its pixels. A white margin goes around the image first:
// a picture cropped to the marker itself (as drawMarker writes it) has no quiet zone of its own.
std::vector<aruco::Detection> DetectWithMargin(const cv::Mat& grey, const aruco::DetectorConfig& config) {
  aruco::MarkerDetector detector(config);
  const int margin = std::max(8, std::max(grey.cols, grey.rows) / 10);
  cv::Mat padded;
  cv::copyMakeBorder(grey, padded, margin, margin, margin, margin, cv::BORDER_CONSTANT, cv::Scalar(255));
  std::vector<aruco::Detection> found = detector.Detect(padded);
  for (aruco::Detection& d : found) {
    for (auto& c : d.corners) c -= cv::Point2f(static_cast<float>(margin), static_cast<float>(margin));
  }
  return found;
}

// One line per marker: id, centre, side, and with a calibration its range and bearing.
void PrintDetections(const std::vector<aruco::Detection>& found, double side_m,
                     const std::optional<camera::CameraCalibration>& calibration) {
  for (const aruco::Detection& d : found) {
    cv::Point2f centre(0, 0);
    for (const auto& c : d.corners) centre += c / 4;
    std::printf("  id %4d  centre (%.1f, %.1f) px  side %.1f px", d.id, centre.x, centre.y,
                aruco::SidePixels(d.corners));
    if (calibration) {
      const auto m = aruco::MeasureMarker(d, side_m, *calibration, aruco::OpticalMount(0, 0, 0, 0), {});
      if (m) {
        std::printf("  range %.3f m  bearing %+.2f deg  height %+.3f m", m->range_m, m->bearing_rad * 180 / M_PI,
                    m->position_m.z());
      } else {
        std::printf("  (no pose)");
      }
    }
    std::printf("\n");
  }
}

// The calibration file, if one is given, checked against the image's size; throws CalibrationError.
std::optional<camera::CameraCalibration> LoadCalibrationFor(const std::string& path, const cv::Mat& grey) {
  if (path.empty()) return std::nullopt;
  camera::CameraCalibration calibration = camera::LoadCalibrationFile(path);
  const std::string warning = camera::CheckFrameSize(calibration, grey.cols, grey.rows);
  if (!warning.empty()) std::cerr << "ddslam aruco: warning: " << path << ": " << warning << "\n";
  return calibration;
}

}  // namespace

// Dispatch (verb_table.cpp) has answered --help and checked that argv[1] is `detect`.
int ArucoMain(int argc, char** argv) {
  CliArgs args(argc, argv);
  std::string image_path, calibration_path, dictionary_name = "DICT_6X6_250";
  double side_m = 0.25;
  bool plain = false;
  try {
    dictionary_name = args.Value("--dictionary").value_or(dictionary_name);
    calibration_path = args.Value("--calibration").value_or("");
    side_m = args.Number("--marker-size-m", side_m);
    plain = args.Flag("--plain");
    const auto positional = args.Positional();
    if (positional.size() != 2 || positional[0] != "detect") {
      throw std::invalid_argument(UsageLine("aruco", "detect"));
    }
    image_path = positional[1];
    if (!(side_m > 0) || !std::isfinite(side_m)) throw std::invalid_argument("--marker-size-m must be > 0");
  } catch (const std::invalid_argument& e) {
    std::cerr << "ddslam aruco: " << e.what() << "\n";
    return kExitConfig;
  }
  aruco::DetectorConfig config;
  try {
    config.dictionary = aruco::LoadDictionary(dictionary_name);
  } catch (const std::invalid_argument& e) {
    std::cerr << "ddslam aruco: --dictionary: " << e.what() << "\n";
    return kExitConfig;
  } catch (const std::runtime_error& e) {
    std::cerr << "ddslam aruco: --dictionary: " << e.what() << "\n";
    return kExitBadInput;
  }
  const cv::Mat grey = access(image_path.c_str(), R_OK) == 0 ? cv::imread(image_path, cv::IMREAD_GRAYSCALE) : cv::Mat();
  if (grey.empty()) {
    std::cerr << "ddslam aruco: " << image_path << ": not an image OpenCV can read\n";
    return kExitBadInput;
  }
  std::optional<camera::CameraCalibration> calibration;
  try {
    calibration = LoadCalibrationFor(calibration_path, grey);
  } catch (const camera::CalibrationError& e) {
    std::cerr << "ddslam aruco: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (plain) {
    config.fast = config.subpixel_refinement = config.low_contrast_recovery = false;
    config.small_marker_upscale = config.roi_tracking = false;
  }
  const std::vector<aruco::Detection> found = DetectWithMargin(grey, config);
  std::printf("%s: %dx%d, %s, %zu marker%s\n", image_path.c_str(), grey.cols, grey.rows, dictionary_name.c_str(),
              found.size(), found.size() == 1 ? "" : "s");
  PrintDetections(found, side_m, calibration);
  return kExitOk;
}

}  // namespace ddslam::cli
