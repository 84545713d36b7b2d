// FastSLAM models (see models.hpp); equation numbers are the FastSLAM / TurtleBot3 paper's.
#include "fastslam/models.hpp"

#include <cmath>

namespace ddslam::fastslam {

grid::Pose2 SampleMotionOdometry(const grid::Pose2& pose, const grid::Pose2& odom_before, const grid::Pose2& odom_after,
                                 const std::array<double, 4>& a, std::mt19937_64& rng) {
  const double dx = odom_after.x_m - odom_before.x_m, dy = odom_after.y_m - odom_before.y_m;
  const double trans = std::hypot(dx, dy);  // Eq. 9
  // Eq. 8; for a turn on the spot the direction of travel is undefined: all rotation goes to rot2.
  const double rot1 = trans < 1e-9 ? 0.0 : grid::WrapAngle(std::atan2(dy, dx) - odom_before.yaw_rad);
  const double rot2 = grid::WrapAngle(odom_after.yaw_rad - odom_before.yaw_rad - rot1);  // Eq. 10
  std::normal_distribution<double> unit(0.0, 1.0);
  const auto noise = [&](double variance) { return std::sqrt(std::max(variance, 0.0)) * unit(rng); };
  const double rot1_hat = rot1 - noise(a[0] * rot1 * rot1 + a[1] * trans * trans);                    // Eq. 11
  const double trans_hat = trans - noise(a[2] * trans * trans + a[3] * (rot1 * rot1 + rot2 * rot2));  // Eq. 12
  const double rot2_hat = rot2 - noise(a[0] * rot2 * rot2 + a[1] * trans * trans);                    // Eq. 13
  return {pose.x_m + trans_hat * std::cos(pose.yaw_rad + rot1_hat),                                   // Eqs. 14-16
          pose.y_m + trans_hat * std::sin(pose.yaw_rad + rot1_hat),
          grid::WrapAngle(pose.yaw_rad + rot1_hat + rot2_hat)};
}

Eigen::Vector2d PredictMeasurement(const grid::Pose2& x, const Eigen::Vector2d& m) {
  const double dx = m.x() - x.x_m, dy = m.y() - x.y_m;
  return {std::hypot(dx, dy), grid::WrapAngle(std::atan2(dy, dx) - x.yaw_rad)};  // Eq. 18
}

Eigen::Matrix2d MeasurementJacobian(const grid::Pose2& x, const Eigen::Vector2d& m) {
  const double dx = m.x() - x.x_m, dy = m.y() - x.y_m;
  const double q = dx * dx + dy * dy, r = std::sqrt(q);
  Eigen::Matrix2d H;  // Eq. 19
  H << dx / r, dy / r, -dy / q, dx / q;
  return H;
}

Eigen::Vector2d InverseMeasurement(const grid::Pose2& x, double range_m, double bearing_rad) {
  return {x.x_m + range_m * std::cos(x.yaw_rad + bearing_rad), x.y_m + range_m * std::sin(x.yaw_rad + bearing_rad)};
}

EkfUpdate UpdateLandmark(const grid::Pose2& x, const LandmarkEstimate& prior, const Observation& z,
                         const Eigen::Matrix2d& Q) {
  const Eigen::Vector2d predicted = PredictMeasurement(x, prior.mean);
  const Eigen::Matrix2d H = MeasurementJacobian(x, prior.mean);
  Eigen::Vector2d nu(z.range_m - predicted(0), grid::WrapAngle(z.bearing_rad - predicted(1)));
  const Eigen::Matrix2d S = H * prior.covariance * H.transpose() + Q;  // Eq. 20
  const Eigen::Matrix2d S_inverse = S.inverse();
  const Eigen::Matrix2d K = prior.covariance * H.transpose() * S_inverse;  // Eq. 2
  EkfUpdate out;
  out.estimate = prior;                     // what the filter keeps beside the EKF (label, existence) carries over
  out.estimate.mean = prior.mean + K * nu;  // Eq. 3
  out.estimate.covariance = (Eigen::Matrix2d::Identity() - K * H) * prior.covariance;  // Eq. 4
  out.estimate.covariance = 0.5 * (out.estimate.covariance + out.estimate.covariance.transpose());
  out.estimate.observations = prior.observations + 1;
  // Eq. 21: w = |2 pi S|^-1/2 exp(-1/2 nu^T S^-1 nu), kept as a logarithm.
  out.mahalanobis2 = nu.dot(S_inverse * nu);
  out.log_normaliser = -0.5 * std::log((2.0 * M_PI * S).determinant());
  out.log_likelihood = -0.5 * out.mahalanobis2 + out.log_normaliser;
  return out;
}

LandmarkEstimate InitialiseLandmark(const grid::Pose2& x, const Observation& z, const Eigen::Matrix2d& Q,
                                    double minimum_variance_m2) {
  LandmarkEstimate e;
  e.mean = InverseMeasurement(x, z.range_m, z.bearing_rad);
  const Eigen::Matrix2d H_inverse = MeasurementJacobian(x, e.mean).inverse();
  e.covariance = H_inverse * Q * H_inverse.transpose();
  e.covariance = 0.5 * (e.covariance + e.covariance.transpose());
  for (int i = 0; i < 2; ++i) e.covariance(i, i) = std::max(e.covariance(i, i), minimum_variance_m2);
  e.observations = 1;
  return e;
}

}  // namespace ddslam::fastslam
