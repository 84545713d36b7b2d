// Chained pose covariances (see drift_covariance.hpp).
#include "tinyslam/drift_covariance.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

namespace ddslam::tinyslam {

Eigen::Matrix3d ComposeCovariance(const Eigen::Matrix3d& covariance, const grid::Pose2& pose, const grid::Pose2& step,
                                  const Eigen::Matrix3d& step_covariance) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  rotation.topLeftCorner<2, 2>() << c, -s, s, c;
  const double dx_m = c * step.x_m - s * step.y_m, dy_m = s * step.x_m + c * step.y_m;
  Eigen::Matrix3d jacobian = Eigen::Matrix3d::Identity();
  jacobian(0, 2) = -dy_m;
  jacobian(1, 2) = dx_m;
  const Eigen::Matrix3d composed =
      jacobian * covariance * jacobian.transpose() + rotation * step_covariance * rotation.transpose();
  return 0.5 * (composed + composed.transpose());
}

double MahalanobisSquared(const Eigen::Vector3d& error, const Eigen::Matrix3d& covariance) {
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(covariance);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0)) return std::numeric_limits<double>::infinity();
  return error.dot(ldlt.solve(error));
}

}  // namespace ddslam::tinyslam
