#pragma once
// From a detected marker to what FastSLAM measures: the marker's pose in the camera's optical frame
// by solvePnP (SOLVEPNP_IPPE_SQUARE, the planar-square solver), then the range and bearing of its
// centre in base_link (REP 103: x forward, y left, bearing positive to the left) with a covariance
// from the pixel noise model below.
#include <Eigen/Geometry>
#include <optional>

#include "aruco/marker_detector.hpp"
#include "camera/calibration.hpp"

namespace ddslam::aruco {

// The sighting noise model (docs/aruco.md). A corner is located with standard deviation
// corner_sigma_px; the marker's side in pixels L = f s / r, averaged over 4 sides
// (sigma_L = corner_sigma_px / sqrt 2), so
//   sigma_range   = r^2 / (f s) * sigma_L                  (dr/dL = -r / L = -r^2 / (f s))
//   sigma_bearing = (corner_sigma_px / 2) / f               (the centre is the mean of 4 corners)
// each at least its floor (calibration error that no pixel average removes).
struct SightingNoiseModel {
  double corner_sigma_px = 0.5;
  double min_range_sigma_m = 0.01;
  double min_bearing_sigma_rad = 0.003;
};

// A marker seen from the robot.
struct MarkerMeasurement {
  int id = 0;
  double range_m = 0;
  double bearing_rad = 0;
  double covariance[4] = {};                                        // row-major 2x2 of (range m, bearing rad)
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();             // marker centre in base_link
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // marker frame in base_link
  double side_px = 0;
  double reprojection_error_px = 0;
};

// The camera's optical frame (x right, y down, z forward) in base_link, from a planar mount: the
// camera at (x, y, z) looking along yaw, optical axis level.
Eigen::Isometry3d OpticalMount(double x_m, double y_m, double z_m, double yaw_rad);

// Measures one detection of a marker with black-square side `side_m`; nullopt when the pose is
// degenerate (solvePnP fails, the marker is behind the camera, a reprojection error over 3 px).
std::optional<MarkerMeasurement> MeasureMarker(const Detection& detection, double side_m,
                                               const camera::CameraCalibration& calibration,
                                               const Eigen::Isometry3d& base_from_optical,
                                               const SightingNoiseModel& noise);

// Eq. (range, bearing covariance) of the model above for a marker at `range_m`.
void SightingCovariance(double range_m, double side_m, double focal_px, const SightingNoiseModel& noise,
                        double covariance[4]);

}  // namespace ddslam::aruco
