#pragma once
// How uncertain a pose chained from steps becomes: first-order propagation through the composition
// x' = x (+) u of SE(2), as the EKF's prediction step (Probabilistic Robotics, Table 7.2, line 6):
//   Sigma' = J_x Sigma J_x^T + R Sigma_u R^T,
//   J_x = [[1, 0, -dy], [0, 1, dx], [0, 0, 1]]  (dx, dy: the step's displacement in Sigma's frame),
//   R = the rotation by x's yaw on (x, y), 1 on yaw.                                          (1)
// Loop closure chains the odometry's step covariances (with the noise scale the fusion learned)
// from the last closure: its search window and its acceptance gate (loop_closure.hpp).
#include <Eigen/Core>

#include "grid/geometry.hpp"

namespace ddslam::tinyslam {

// Eq. (1): the covariance of Compose(pose, step), given `covariance` of pose (in pose's parent frame)
// and `step_covariance` of step (in pose's own frame).
Eigen::Matrix3d ComposeCovariance(const Eigen::Matrix3d& covariance, const grid::Pose2& pose, const grid::Pose2& step,
                                  const Eigen::Matrix3d& step_covariance);

// The squared Mahalanobis distance of `error` (x, y, yaw) under `covariance`; +infinity when the
// covariance is singular along it.
double MahalanobisSquared(const Eigen::Vector3d& error, const Eigen::Matrix3d& covariance);

}  // namespace ddslam::tinyslam
