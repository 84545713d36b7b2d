// Area of a square beyond a line: clip the square by a half-plane (Sutherland-Hodgman), then the
// shoelace formula.
#include "grid/occupied_fraction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace ddslam::grid {

double OccupiedFractionBeyondNormal(Point2 square_min, double size_m, Point2 hit, double beam_yaw_rad) {
  const double dx = std::cos(beam_yaw_rad), dy = std::sin(beam_yaw_rad);
  // Signed distance along the beam from the normal line: >= 0 is beyond the hit point.
  const auto beyond = [&](const Point2& p) { return (p.x_m - hit.x_m) * dx + (p.y_m - hit.y_m) * dy; };
  const std::array<Point2, 4> square = {
      Point2{square_min.x_m, square_min.y_m}, Point2{square_min.x_m + size_m, square_min.y_m},
      Point2{square_min.x_m + size_m, square_min.y_m + size_m}, Point2{square_min.x_m, square_min.y_m + size_m}};
  std::vector<Point2> clipped;
  for (size_t i = 0; i < square.size(); ++i) {
    const Point2& a = square[i];
    const Point2& b = square[(i + 1) % square.size()];
    const double da = beyond(a), db = beyond(b);
    if (da >= 0) clipped.push_back(a);
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      clipped.push_back({a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m)});
    }
  }
  double twice_area = 0;
  for (size_t i = 0; i < clipped.size(); ++i) {
    const Point2& a = clipped[i];
    const Point2& b = clipped[(i + 1) % clipped.size()];
    twice_area += a.x_m * b.y_m - b.x_m * a.y_m;
  }
  return std::clamp(std::abs(twice_area) / 2.0 / (size_m * size_m), 0.0, 1.0);
}

}  // namespace ddslam::grid
