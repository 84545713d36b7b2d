// Scan insertion (see scan_inserter.hpp).
#include "tinyslam/scan_inserter.hpp"

#include <algorithm>
#include <cmath>

#include "grid/occupied_fraction.hpp"
#include "grid/ray_trace.hpp"

namespace ddslam::tinyslam {

using grid::Cell;
using grid::CellModel;
using grid::Point2;

void ScanInserter::Insert(grid::OccupancyGrid& grid, const grid::Pose2& laser_pose, const Scan& scan,
                          const std::vector<BeamEnd>& ends, float quality) const {
  Insert(grid, laser_pose, ends, NoReturnAngles(scan), quality);
}

void ScanInserter::Insert(grid::OccupancyGrid& grid, const grid::Pose2& laser_pose, const std::vector<BeamEnd>& ends,
                          const std::vector<float>& no_return_angles_rad, float quality) const {
  for (const BeamEnd& end : ends) InsertBeam(grid, laser_pose, end, quality);
  if (config_.no_return_free_range_m > 0) {
    for (const float angle : no_return_angles_rad)
      InsertFreeRay(grid, laser_pose, angle, config_.no_return_free_range_m, quality);
  }
}

std::vector<float> ScanInserter::NoReturnAngles(const Scan& scan) const {
  std::vector<float> angles;
  if (config_.no_return_free_range_m <= 0) return angles;
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (std::isinf(scan.ranges_m[i]) && scan.ranges_m[i] > 0)
      angles.push_back(static_cast<float>(scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad));
  }
  return angles;
}

void ScanInserter::InsertBeam(grid::OccupancyGrid& grid, const grid::Pose2& laser_pose, const BeamEnd& end,
                              float quality) const {
  const double yaw = laser_pose.yaw_rad + end.angle_rad;
  const double dx = std::cos(yaw), dy = std::sin(yaw);
  const Point2 origin{laser_pose.x_m, laser_pose.y_m};
  const Point2 hit = grid::Transform(laser_pose, end.point);
  const bool blur = config_.cell_model == CellModel::kBase && config_.hole_width_m > 0;
  const double half_hole = blur ? config_.hole_width_m / 2 : 0.0;
  const Point2 last{hit.x_m + dx * half_hole, hit.y_m + dy * half_hole};
  grid.EnsureContains(origin, 0.0);
  grid.EnsureContains(last, grid.resolution_m());
  const Cell hit_cell = grid.CellOf(hit);
  const float occupied = config_.occupied_value, free_value = config_.free_value;

  float hit_value = occupied;
  if (config_.occupancy_estimator) {
    const Point2 centre = grid.CellCenter(hit_cell);
    const double r = grid.resolution_m();
    const double fraction = grid::OccupiedFractionBeyondNormal({centre.x_m - r / 2, centre.y_m - r / 2}, r, hit, yaw);
    hit_value = free_value + (occupied - free_value) * static_cast<float>(fraction);
  }
  if (blur) {
    // Original tinySLAM: free up to the hole, then an inverted V of occupancy centred on the hit
    // (whose peak is the estimator's value when the estimator is on).
    grid::TraceLine(grid.CellOf(origin), grid.CellOf(last), [&](Cell c) {
      const Point2 centre = grid.CellCenter(c);
      const double along = (centre.x_m - origin.x_m) * dx + (centre.y_m - origin.y_m) * dy;
      const double from_hit = std::abs(along - end.range_m);
      float value = free_value;
      if (along >= end.range_m - half_hole || (c.x == hit_cell.x && c.y == hit_cell.y)) {
        value = hit_value - (hit_value - free_value) * static_cast<float>(std::min(1.0, from_hit / half_hole));
      }
      grid.Observe(c, value, quality, config_.cell_model);
    });
    return;
  }

  grid::TraceLine(grid.CellOf(origin), hit_cell, [&](Cell c) {
    const bool is_hit = c.x == hit_cell.x && c.y == hit_cell.y;
    grid.Observe(c, is_hit ? hit_value : free_value, quality, config_.cell_model);
  });
}

void ScanInserter::InsertFreeRay(grid::OccupancyGrid& grid, const grid::Pose2& laser_pose, double angle_rad,
                                 double range_m, float quality) const {
  const double yaw = laser_pose.yaw_rad + angle_rad;
  const Point2 origin{laser_pose.x_m, laser_pose.y_m};
  const Point2 end{origin.x_m + range_m * std::cos(yaw), origin.y_m + range_m * std::sin(yaw)};
  grid.EnsureContains(end, grid.resolution_m());
  grid::TraceLine(grid.CellOf(origin), grid.CellOf(end),
                  [&](Cell c) { grid.Observe(c, config_.free_value, quality, config_.cell_model); });
}

}  // namespace ddslam::tinyslam
