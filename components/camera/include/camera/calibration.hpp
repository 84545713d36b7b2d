#pragma once
// A pinhole camera's calibration, as sensor_msgs/CameraInfo carries it: intrinsics K, distortion D
// (plumb_bob: k1 k2 p1 p2 k3; rational_polynomial: 8 numbers), rectification R, projection P.
#include <array>
#include <string>
#include <vector>

namespace ddslam::camera {

// The calibration of one camera (row-major matrices, pixels).
struct CameraCalibration {
  std::string camera_name;
  int width_px = 0;  // 0: unknown (an OpenCV file without image_width); taken from the frames
  int height_px = 0;
  std::array<double, 9> k{};  // [fx 0 cx; 0 fy cy; 0 0 1]
  std::string distortion_model = "plumb_bob";
  std::vector<double> d;
  std::array<double, 9> r{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 12> p{};  // [fx' 0 cx' Tx; 0 fy' cy' Ty; 0 0 1 0]

  double fx() const { return k[0]; }
  double fy() const { return k[4]; }
  double cx() const { return k[2]; }
  double cy() const { return k[5]; }
  // P from K when a file gives none (a monocular camera: P = [K | 0]).
  void FillProjectionFromIntrinsics();
};

// What is wrong with a calibration ("" when nothing): finite numbers, positive focal lengths, a
// principal point inside the image (when the size is known), a distortion vector the model allows.
std::string CheckCalibration(const CameraCalibration& calibration);

// "" when the frames are the calibrated size (or the size is unknown), else a warning naming both.
std::string CheckFrameSize(const CameraCalibration& calibration, int width_px, int height_px);

// What a frame's camera_info carries: `calibration` with its size taken from the frame when the
// file gave none, or, without a calibration, an uncalibrated one of the frame's size (K all zero,
// as ROS drivers publish it).
CameraCalibration CalibrationForFrame(const CameraCalibration* calibration, int width_px, int height_px);

// A calibration for frames of this size with a horizontal field of view (no distortion): what
// the simulator's camera and a camera without a calibration file use.
CameraCalibration IdealCalibration(int width_px, int height_px, double fx_px, double fy_px, double cx_px, double cy_px);

}  // namespace ddslam::camera
