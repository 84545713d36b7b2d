// Marker pose, range, bearing and covariance (see marker_measurement.hpp).
#include "aruco/marker_measurement.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>

namespace ddslam::aruco {

Eigen::Isometry3d OpticalMount(double x_m, double y_m, double z_m, double yaw_rad) {
  // camera_link (x forward, y left, z up) -> optical (x right, y down, z forward).
  Eigen::Matrix3d link_from_optical;
  link_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  mount.translation() = Eigen::Vector3d(x_m, y_m, z_m);
  mount.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * link_from_optical;
  return mount;
}

void SightingCovariance(double range_m, double side_m, double focal_px, const SightingNoiseModel& noise,
                        double covariance[4]) {
  const double sigma_side_px = noise.corner_sigma_px / std::sqrt(2.0);
  const double sigma_range = std::max(noise.min_range_sigma_m, range_m * range_m / (focal_px * side_m) * sigma_side_px);
  const double sigma_bearing = std::max(noise.min_bearing_sigma_rad, noise.corner_sigma_px / 2 / focal_px);
  covariance[0] = sigma_range * sigma_range;
  covariance[1] = covariance[2] = 0;
  covariance[3] = sigma_bearing * sigma_bearing;
}

std::optional<MarkerMeasurement> MeasureMarker(const Detection& detection, double side_m,
                                               const camera::CameraCalibration& calibration,
                                               const Eigen::Isometry3d& base_from_optical,
                                               const SightingNoiseModel& noise) {
  const float h = static_cast<float>(side_m / 2);
  // The marker's frame: x right, y up on its face, z out of it (OpenCV's convention for IPPE_SQUARE).
  const std::vector<cv::Point3f> object = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  std::vector<cv::Point2f> image(detection.corners.begin(), detection.corners.end());
  cv::Mat k(3, 3, CV_64F, const_cast<double*>(calibration.k.data()));
  cv::Mat d;
  if (calibration.distortion_model == "equidistant") {
    // solvePnP knows no fisheye model: undistort to normalised, then reproject with K.
    std::vector<cv::Point2f> undistorted;
    cv::fisheye::undistortPoints(image, undistorted, k, cv::Mat(calibration.d), cv::noArray(), k);
    image = undistorted;
  } else if (!calibration.d.empty()) {
    d = cv::Mat(calibration.d).clone();
  }
  // IPPE gives both poses of the planar ambiguity, best reprojection first.
  std::vector<cv::Mat> rvecs, tvecs;
  const auto reprojection_error = [&](const cv::Mat& rvec, const cv::Mat& tvec) {
    std::vector<cv::Point2f> reprojected;
    cv::projectPoints(object, rvec, tvec, k, d, reprojected);
    double worst = 0;
    for (size_t i = 0; i < 4; ++i) worst = std::max(worst, static_cast<double>(cv::norm(reprojected[i] - image[i])));
    return std::isfinite(worst) ? worst : 1e9;
  };
  cv::Mat rvec, tvec;
  double error = 1e9;
  try {
    if (cv::solvePnPGeneric(object, image, k, d, rvecs, tvecs, false, cv::SOLVEPNP_IPPE_SQUARE) > 0) {
      rvec = rvecs[0], tvec = tvecs[0];
      error = reprojection_error(rvec, tvec);
    }
    // A marker seen exactly face-on in the image's centre is degenerate for IPPE's closed form
    // (measured: a pose one side length off); the iterative solver then refines from scratch.
    if (error > 1.0) {
      cv::Mat r2, t2;
      if (cv::solvePnP(object, image, k, d, r2, t2, false, cv::SOLVEPNP_ITERATIVE)) {
        const double e2 = reprojection_error(r2, t2);
        if (e2 < error) rvec = r2, tvec = t2, error = e2;
      }
    }
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  if (rvec.empty()) return std::nullopt;
  const Eigen::Vector3d t_optical(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  if (!(t_optical.z() > 0) || !t_optical.allFinite() || error > 3.0) return std::nullopt;
  cv::Mat rotation_cv;
  cv::Rodrigues(rvec, rotation_cv);
  Eigen::Matrix3d rotation;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rotation(r, c) = rotation_cv.at<double>(r, c);
  MarkerMeasurement m;
  m.id = detection.id;
  m.position_m = base_from_optical * t_optical;
  m.orientation = Eigen::Quaterniond(base_from_optical.linear() * rotation).normalized();
  m.range_m = std::hypot(m.position_m.x(), m.position_m.y());
  m.bearing_rad = std::atan2(m.position_m.y(), m.position_m.x());
  m.side_px = SidePixels(detection.corners);
  m.reprojection_error_px = error;
  SightingCovariance(t_optical.norm(), side_m, (calibration.fx() + calibration.fy()) / 2, noise, m.covariance);
  return m;
}

}  // namespace ddslam::aruco
