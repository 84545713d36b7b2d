// Calibration checks (see calibration.hpp).
#include "camera/calibration.hpp"

#include <cmath>

namespace ddslam::camera {

void CameraCalibration::FillProjectionFromIntrinsics() {
  p = {k[0], k[1], k[2], 0, k[3], k[4], k[5], 0, k[6], k[7], k[8], 0};
}

std::string CheckCalibration(const CameraCalibration& c) {
  for (double v : c.k)
    if (!std::isfinite(v)) return "camera_matrix has a non-finite number";
  for (double v : c.d)
    if (!std::isfinite(v)) return "distortion_coefficients has a non-finite number";
  for (double v : c.p)
    if (!std::isfinite(v)) return "projection_matrix has a non-finite number";
  if (!(c.fx() > 0) || !(c.fy() > 0)) {
    return "focal lengths must be positive (fx " + std::to_string(c.fx()) + ", fy " + std::to_string(c.fy()) + ")";
  }
  if (c.k[1] != 0 && std::abs(c.k[1]) > c.fx()) return "camera_matrix skew is larger than the focal length";
  if (c.k[6] != 0 || c.k[7] != 0 || c.k[8] != 1) return "camera_matrix's last row must be [0, 0, 1]";
  if (c.width_px < 0 || c.height_px < 0 || c.width_px > 65535 || c.height_px > 65535) return "image size out of range";
  if (c.width_px > 0 && c.height_px > 0 && (c.cx() < 0 || c.cx() > c.width_px || c.cy() < 0 || c.cy() > c.height_px)) {
    return "the principal point (" + std::to_string(c.cx()) + ", " + std::to_string(c.cy()) + ") is outside the " +
           std::to_string(c.width_px) + "x" + std::to_string(c.height_px) + " image";
  }
  const size_t n = c.d.size();
  if (c.distortion_model == "plumb_bob" && n != 0 && n != 4 && n != 5) {
    return "plumb_bob distortion has 5 coefficients (k1 k2 p1 p2 k3), got " + std::to_string(n);
  }
  if (c.distortion_model == "rational_polynomial" && n != 8) {
    return "rational_polynomial distortion has 8 coefficients, got " + std::to_string(n);
  }
  if (c.distortion_model != "plumb_bob" && c.distortion_model != "rational_polynomial" &&
      c.distortion_model != "equidistant" && c.distortion_model != "none") {
    return "unknown distortion_model '" + c.distortion_model + "' (plumb_bob, rational_polynomial, equidistant)";
  }
  if (c.distortion_model == "equidistant" && n != 4) return "equidistant distortion has 4 coefficients";
  return "";
}

std::string CheckFrameSize(const CameraCalibration& c, int width_px, int height_px) {
  if (c.width_px == 0 || c.height_px == 0 || (c.width_px == width_px && c.height_px == height_px)) return "";
  return "the calibration is for " + std::to_string(c.width_px) + "x" + std::to_string(c.height_px) +
         " images but the frames are " + std::to_string(width_px) + "x" + std::to_string(height_px) +
         " (ranges and bearings will be wrong: recalibrate or set the camera's size)";
}

CameraCalibration CalibrationForFrame(const CameraCalibration* calibration, int width_px, int height_px) {
  CameraCalibration c = calibration != nullptr ? *calibration : CameraCalibration{};
  if (c.width_px == 0 || c.height_px == 0) c.width_px = width_px, c.height_px = height_px;
  return c;
}

CameraCalibration IdealCalibration(int width_px, int height_px, double fx_px, double fy_px, double cx_px,
                                   double cy_px) {
  CameraCalibration c;
  c.width_px = width_px;
  c.height_px = height_px;
  c.k = {fx_px, 0, cx_px, 0, fy_px, cy_px, 0, 0, 1};
  c.d = {0, 0, 0, 0, 0};
  c.FillProjectionFromIntrinsics();
  return c;
}

}  // namespace ddslam::camera
