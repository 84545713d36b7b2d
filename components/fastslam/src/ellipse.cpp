// Covariance ellipses (see ellipse.hpp): eigenvalues of the symmetric 2x2 matrix in closed form.
#include "fastslam/ellipse.hpp"

#include <algorithm>
#include <cmath>

namespace ddslam::fastslam {

Ellipse CovarianceEllipse(const Eigen::Matrix2d& c, double sigmas) {
  const double a = c(0, 0), b = 0.5 * (c(0, 1) + c(1, 0)), d = c(1, 1);
  const double mean = 0.5 * (a + d), radius = std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  Ellipse e;
  e.semi_major_m = sigmas * std::sqrt(std::max(0.0, mean + radius));
  e.semi_minor_m = sigmas * std::sqrt(std::max(0.0, mean - radius));
  e.angle_rad = 0.5 * std::atan2(2 * b, a - d);
  return e;
}

}  // namespace ddslam::fastslam
