// The simulated camera (see camera_renderer.hpp).
#include "camera/camera_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "aruco/dictionary.hpp"

namespace ddslam::camera {
namespace {
constexpr int kMarginCells = 2;
}  // namespace

CameraRenderer::CameraRenderer(const datasets::SimulationConfig& config) : config_(config) {
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  try {
    dictionary = aruco::LoadDictionary(config.markers.dictionary);
  } catch (const std::exception& e) {
    throw datasets::DatasetError(std::string("simulation.markers.dictionary: ") + e.what());
  }
  marker_cells_ = dictionary->markerSize + 2;  // the bits and the black border
  for (const auto& [id, position] : config.landmarks) {
    if (id >= dictionary->bytesList.rows) {
      throw datasets::DatasetError("simulation.landmarks." + std::to_string(id) + ": id is not in " +
                                   config.markers.dictionary + " (ids 0.." +
                                   std::to_string(dictionary->bytesList.rows - 1) + ")");
    }
    cv::Mat marker, texture;
    cv::aruco::drawMarker(dictionary, id, marker_cells_ * cell_px_, marker, 1);
    // A two-cell white margin, as printed markers have: with one cell the margin's own outline lies
    // within OpenCV's duplicate-candidate distance (minMarkerDistanceRate) of the marker's.
    const int margin = kMarginCells * cell_px_;
    cv::copyMakeBorder(marker, texture, margin, margin, margin, margin, cv::BORDER_CONSTANT, cv::Scalar(255));
    textures_[id] = texture;
  }
}

camera::CameraCalibration CameraRenderer::Calibration() const {
  const datasets::SimulatedCamera& k = config_.camera;
  camera::CameraCalibration c = camera::IdealCalibration(k.width_px, k.height_px, k.fx_px, k.fy_px, k.cx_px, k.cy_px);
  c.camera_name = "simulated_camera";
  return c;
}

// Each column sees the nearest wall along its ray: wall between its top and bottom edges (shaded
// by distance), ceiling above, floor below.
void CameraRenderer::DrawBackground(const grid::Pose2& cam, cv::Mat& frame) const {
  const datasets::SimulatedCamera& k = config_.camera;
  const double wall_top_m = config_.markers.wall_height_m - k.height_m;
  for (int u = 0; u < frame.cols; ++u) {
    const double angle = std::atan((k.cx_px - u) / k.fx_px);
    const double distance = CastRay(config_, {cam.x_m, cam.y_m}, cam.yaw_rad + angle);
    const double depth = std::isfinite(distance) ? distance * std::cos(angle) : 1e9;
    const double top = k.cy_px - k.fy_px * wall_top_m / depth, bottom = k.cy_px + k.fy_px * k.height_m / depth;
    const auto shade = static_cast<uint8_t>(std::clamp(210.0 - 12.0 * distance, 120.0, 210.0));
    for (int v = 0; v < frame.rows; ++v) {
      frame.at<uint8_t>(v, u) = v < top ? uint8_t{70} : (v > bottom ? uint8_t{95} : shade);
    }
  }
}

cv::Mat CameraRenderer::Render(const datasets::CameraFrameRecord& record) const {
  const datasets::SimulatedCamera& k = config_.camera;
  cv::Mat frame(k.height_px, k.width_px, CV_8UC1);
  DrawBackground(CameraPose(config_, record.true_pose), frame);
  // The black square's outer edges in texture coordinates (pixel centres are integers, so the
  // square of pixels margin .. margin + side - 1 has its edges half a pixel outside them).
  const float q = static_cast<float>(kMarginCells * cell_px_) - 0.5f;
  const float b = static_cast<float>(cell_px_ * (marker_cells_ + kMarginCells)) - 0.5f;
  const std::vector<cv::Point2f> texture_corners = {{q, q}, {b, q}, {b, b}, {q, b}};
  for (const datasets::MarkerView& view : VisibleMarkers(config_, record.true_pose)) {  // farthest first
    const cv::Mat& texture = textures_.at(view.id);
    std::vector<cv::Point2f> image_corners;
    for (const auto& c : view.corners_px)
      image_corners.emplace_back(static_cast<float>(c[0]), static_cast<float>(c[1]));
    const cv::Mat h = cv::getPerspectiveTransform(texture_corners, image_corners);
    // Only the marker's bounding box (quiet zone included) is warped.
    const float s = static_cast<float>(texture.cols - 1);
    std::vector<cv::Point2f> outline, outline_image = {{0, 0}, {s, 0}, {s, s}, {0, s}};
    cv::perspectiveTransform(outline_image, outline, h);
    const cv::Rect box = cv::boundingRect(outline) & cv::Rect(0, 0, frame.cols, frame.rows);
    if (box.width < 1 || box.height < 1) continue;
    cv::Mat shift = (cv::Mat_<double>(3, 3) << 1, 0, -box.x, 0, 1, -box.y, 0, 0, 1);
    cv::Mat roi = frame(box);
    cv::warpPerspective(texture, roi, shift * h, box.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  }
  cv::Mat light;
  frame.convertTo(light, CV_32F, k.brightness);
  const double blur_px = k.motion_blur ? std::abs(record.true_angular_radps) * k.exposure_s * k.fx_px : 0.0;
  if (blur_px >= 1.5) {
    const int length = static_cast<int>(std::lround(blur_px)) | 1;
    cv::blur(light, light, cv::Size(length, 1));
  }
  if (k.noise_sigma > 0) {
    cv::Mat noise(light.size(), CV_32F);
    cv::RNG rng(config_.seed * 1000003ULL + record.index);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, k.noise_sigma);
    light += noise;
  }
  cv::Mat out;
  light.convertTo(out, CV_8U);
  if (k.colour) cv::cvtColor(out, out, cv::COLOR_GRAY2BGR);
  return out;
}

}  // namespace ddslam::camera
