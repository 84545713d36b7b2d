// Exact ray casting over an ASCII grid (Amanatides-Woo traversal).
#include "synthetic_world.hpp"

#include <cmath>
#include <limits>

namespace ddslam::tinyslam::testing {

SyntheticWorld::SyntheticWorld(std::vector<std::string> rows, double cell_m)
    : rows_(std::move(rows)), cols_(static_cast<int>(rows_.front().size())), cell_m_(cell_m) {}

bool SyntheticWorld::Occupied(int col, int row_from_bottom) const {
  const int rows = static_cast<int>(rows_.size());
  if (col < 0 || row_from_bottom < 0 || col >= cols_ || row_from_bottom >= rows) return true;
  return rows_[static_cast<size_t>(rows - 1 - row_from_bottom)][static_cast<size_t>(col)] == '#';
}

double SyntheticWorld::CastRay(grid::Point2 origin, double yaw, double max_range_m) const {
  const double dx = std::cos(yaw), dy = std::sin(yaw);
  int cx = static_cast<int>(std::floor(origin.x_m / cell_m_)), cy = static_cast<int>(std::floor(origin.y_m / cell_m_));
  const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double next_x = (dx > 0 ? cx + 1 : cx) * cell_m_, next_y = (dy > 0 ? cy + 1 : cy) * cell_m_;
  double t_max_x = dx != 0 ? (next_x - origin.x_m) / dx : inf, t_max_y = dy != 0 ? (next_y - origin.y_m) / dy : inf;
  const double t_dx = dx != 0 ? cell_m_ / std::abs(dx) : inf, t_dy = dy != 0 ? cell_m_ / std::abs(dy) : inf;
  double t = 0;
  while (t <= max_range_m) {
    if (t_max_x < t_max_y) {
      t = t_max_x;
      t_max_x += t_dx;
      cx += step_x;
    } else {
      t = t_max_y;
      t_max_y += t_dy;
      cy += step_y;
    }
    if (Occupied(cx, cy)) return t <= max_range_m ? t : inf;
  }
  return inf;
}

Scan SyntheticWorld::ScanFrom(const grid::Pose2& laser_pose, int beams, double fov_rad, double max_range_m) const {
  Scan scan;
  scan.angle_min_rad = -fov_rad / 2;
  scan.angle_increment_rad = fov_rad / (beams - 1);
  scan.range_min_m = 0.05;
  scan.range_max_m = max_range_m;
  for (int i = 0; i < beams; ++i) {
    const double a = scan.angle_min_rad + i * scan.angle_increment_rad;
    scan.ranges_m.push_back(
        static_cast<float>(CastRay({laser_pose.x_m, laser_pose.y_m}, laser_pose.yaw_rad + a, max_range_m)));
  }
  return scan;
}

SyntheticWorld Room() {
  // 40 x 30 characters of 0.2 m: 8 m x 6 m.
  return SyntheticWorld(
      {
          "########################################", "#......................................#",
          "#......................................#", "#.............##.......................#",
          "#.............##.......................#", "#......................................#",
          "#..........................#######.....#", "#..........................#...........#",
          "#..........................#...........#", "#..........................#...........#",
          "#......................................#", "#......................................#",
          "#......................................#", "#......###.............................#",
          "#......###.............................#", "#......................................#",
          "#......................................#", "#......................................#",
          "#...................................####", "#......................................#",
          "#......................................#", "#..............#.......................#",
          "#..............#.......................#", "#..............#########...............#",
          "#......................................#", "#......................................#",
          "#......................................#", "#......................................#",
          "#......................................#", "########################################",
      },
      0.2);
}

}  // namespace ddslam::tinyslam::testing
