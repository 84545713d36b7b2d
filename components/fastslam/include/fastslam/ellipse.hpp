#pragma once
// The ellipse of a 2x2 covariance at `sigmas` standard deviations: semi-axes and the major axis's
// angle, for drawing landmark uncertainty (rviz2 markers, map pictures).
#include <Eigen/Core>

namespace ddslam::fastslam {

struct Ellipse {
  double semi_major_m = 0;
  double semi_minor_m = 0;
  double angle_rad = 0;  // of the major axis, from x
};

Ellipse CovarianceEllipse(const Eigen::Matrix2d& covariance, double sigmas);

}  // namespace ddslam::fastslam
