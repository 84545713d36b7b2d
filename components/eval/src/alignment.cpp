// 2D Kabsch alignment (see alignment.hpp). With centred point sets a_i (from) and b_i (to), the
// rotation maximising sum b_i . R a_i is atan2(sum a x b, sum a . b); the translation then maps the
// centroid of `from` onto the centroid of `to`.
#include "eval/alignment.hpp"

#include <cmath>
#include <stdexcept>

namespace ddslam::eval {

grid::Pose2 AlignPoints(const std::vector<grid::Point2>& from, const std::vector<grid::Point2>& to) {
  if (from.size() != to.size()) throw std::invalid_argument("alignment needs point sets of equal size");
  if (from.size() < 2) throw std::invalid_argument("alignment needs at least two point pairs");
  const double n = static_cast<double>(from.size());
  double fx = 0, fy = 0, tx = 0, ty = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    fx += from[i].x_m;
    fy += from[i].y_m;
    tx += to[i].x_m;
    ty += to[i].y_m;
  }
  fx /= n, fy /= n, tx /= n, ty /= n;
  double dot = 0, cross = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    const double ax = from[i].x_m - fx, ay = from[i].y_m - fy;
    const double bx = to[i].x_m - tx, by = to[i].y_m - ty;
    dot += ax * bx + ay * by;
    cross += ax * by - ay * bx;
  }
  if (std::abs(dot) + std::abs(cross) < 1e-12) throw std::invalid_argument("alignment needs distinct points");
  const double yaw = std::atan2(cross, dot);
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {tx - (c * fx - s * fy), ty - (s * fx + c * fy), yaw};
}

}  // namespace ddslam::eval
