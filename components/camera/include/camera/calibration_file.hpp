#pragma once
// Calibration files in the two formats people have: the ROS camera_info YAML that
// camera_calibration writes (image_width, image_height, camera_name, camera_matrix {rows, cols,
// data}, distortion_model, distortion_coefficients, rectification_matrix, projection_matrix) and
// OpenCV FileStorage YAML ("%YAML:1.0", camera_matrix / distortion_coefficients as
// !!opencv-matrix, image_width / image_height optional), told apart by the first line.
#include <stdexcept>
#include <string>

#include "camera/calibration.hpp"

namespace ddslam::camera {

// An unreadable or invalid calibration file: what() is "FILE: KEY: problem".
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and checks (CheckCalibration) a calibration file of either format.
CameraCalibration LoadCalibrationFile(const std::string& path);

// Writes the ROS camera_info YAML (what camera_calibration and camera_info_manager read).
void SaveRosCalibration(const CameraCalibration& calibration, const std::string& path);

}  // namespace ddslam::camera
