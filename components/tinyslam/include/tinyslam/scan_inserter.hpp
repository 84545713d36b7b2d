#pragma once
// Puts one scan into the map (paper section III-B/C): free cells along each beam, the occupied
// value at the hit, blurred over the hole width in the base model, or weighted by the occupied
// fraction of the hit cell with the dynamic occupancy estimator.
#include <vector>

#include "grid/occupancy_grid.hpp"
#include "tinyslam/config.hpp"
#include "tinyslam/scan.hpp"

namespace ddslam::tinyslam {

class ScanInserter {
 public:
  explicit ScanInserter(const MapConfig& config) : config_(config) {}

  // `laser_pose` is the laser's pose in the map frame; `ends` are the scan's usable returns.
  void Insert(grid::OccupancyGrid& grid, const grid::Pose2& laser_pose, const Scan& scan,
              const std::vector<BeamEnd>& ends, float quality) const;
  // The same from kept returns (a map rebuilt after loop closure): `no_return_angles_rad` are the
  // beams with no return (+Inf), as NoReturnAngles gives them.
  void Insert(grid::OccupancyGrid& grid, const grid::Pose2& laser_pose, const std::vector<BeamEnd>& ends,
              const std::vector<float>& no_return_angles_rad, float quality) const;
  // The laser-frame angles of a scan's no-return beams when no_return_free_range_m is on; none otherwise.
  std::vector<float> NoReturnAngles(const Scan& scan) const;

 private:
  void InsertBeam(grid::OccupancyGrid& grid, const grid::Pose2& laser_pose, const BeamEnd& end, float quality) const;
  void InsertFreeRay(grid::OccupancyGrid& grid, const grid::Pose2& laser_pose, double angle_rad, double range_m,
                     float quality) const;

  MapConfig config_;
};

}  // namespace ddslam::tinyslam
