#pragma once
// The probabilistic models of FastSLAM with known correspondences (the FastSLAM / TurtleBot3 paper,
// after Thrun, Burgard and Fox): odometry motion sampling, the range/bearing measurement model with
// its Jacobian, the per-landmark EKF update and the Gaussian importance weight.
#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <random>

#include "fastslam/config.hpp"
#include "fastslam/landmark_map.hpp"
#include "grid/geometry.hpp"

namespace ddslam::fastslam {

// One observation of a known landmark from the robot: range (m) and bearing (rad, CCW from x),
// and the detector's own covariance of (range, bearing) when it gives one (all zero: none).
struct Observation {
  uint32_t id = 0;
  double range_m = 0;
  double bearing_rad = 0;
  std::array<double, 4> covariance{};  // row-major 2x2
};

// sample_motion_model_odometry (Eqs. 8-17): the relative motion between two odometry poses as
// rot1, trans, rot2, each perturbed with variance alpha-weighted squares, applied to `pose`.
grid::Pose2 SampleMotionOdometry(const grid::Pose2& pose, const grid::Pose2& odom_before, const grid::Pose2& odom_after,
                                 const std::array<double, 4>& alphas, std::mt19937_64& rng);

// h(x, m), Eq. 18: range and bearing of landmark `m` from robot pose `x`.
Eigen::Vector2d PredictMeasurement(const grid::Pose2& x, const Eigen::Vector2d& m);
// H = dh/dm, Eq. 19.
Eigen::Matrix2d MeasurementJacobian(const grid::Pose2& x, const Eigen::Vector2d& m);
// The landmark position a measurement implies (inverse measurement model).
Eigen::Vector2d InverseMeasurement(const grid::Pose2& x, double range_m, double bearing_rad);

// Result of one landmark's EKF update.
struct EkfUpdate {
  LandmarkEstimate estimate;
  double log_likelihood = 0;  // log N(z; h(x, m), S), Eq. 21
  double mahalanobis2 = 0;    // nu^T S^-1 nu
  double log_normaliser = 0;  // -log|2 pi S| / 2, the log-likelihood of a zero innovation
};

// Eqs. 2-4 and 20-21: innovation (bearing wrapped to (-pi, pi]), S = H Sigma H^T + Q, gain
// K = Sigma H^T S^-1, mean + K nu, (I - K H) Sigma, and the Gaussian log-likelihood of nu under S.
EkfUpdate UpdateLandmark(const grid::Pose2& x, const LandmarkEstimate& prior, const Observation& z,
                         const Eigen::Matrix2d& Q);

// A landmark first seen in `z` from `x`: the mean from the inverse model, the covariance
// G^-1 Q G^-T with G = H at that mean, floored at `minimum_variance_m2` per axis.
LandmarkEstimate InitialiseLandmark(const grid::Pose2& x, const Observation& z, const Eigen::Matrix2d& Q,
                                    double minimum_variance_m2);

}  // namespace ddslam::fastslam
