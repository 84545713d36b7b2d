#pragma once
// The simulated camera's frames: walls (column ray casting), floor and ceiling, and an ArUco marker
// (drawn by OpenCV's own cv::aruco::drawMarker, with a two-cell white margin) at each landmark
// the camera sees, projected through the world's pinhole camera; then exposure (brightness gain),
// horizontal motion blur from the turn rate, and Gaussian pixel noise seeded per frame.
#include <map>
#include <opencv2/core.hpp>

#include "camera/calibration.hpp"
#include "datasets/simulator.hpp"

namespace ddslam::camera {

// Renders the frames of one simulated world (deterministic: a frame depends on its record only).
class CameraRenderer {
 public:
  // Throws DatasetError when the dictionary is unknown or a landmark id is not in it.
  explicit CameraRenderer(const datasets::SimulationConfig& config);
  // A CV_8UC1 frame (CV_8UC3 BGR when the camera is `colour`).
  cv::Mat Render(const datasets::CameraFrameRecord& frame) const;
  // The world camera's calibration (what the camera_info of its frames says).
  CameraCalibration Calibration() const;

 private:
  void DrawBackground(const grid::Pose2& camera_pose, cv::Mat& frame) const;

  datasets::SimulationConfig config_;
  std::map<int, cv::Mat> textures_;  // id -> marker with its quiet zone, CV_8UC1
  int cell_px_ = 16;
  int marker_cells_ = 8;
};

}  // namespace ddslam::camera
