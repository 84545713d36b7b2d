#pragma once
// A dataset's scans placed by a trajectory, for scan consistency (eval/scan_consistency.hpp): what
// `ddslam eval consistency` scores, and what `ddslam run` scores the estimate and the dead reckoning
// by when the dataset has no reference.
#include <cstddef>
#include <vector>

#include "datasets/dataset.hpp"
#include "eval/scan_consistency.hpp"
#include "eval/trajectory.hpp"

namespace ddslam::run {

// One scan's usable returns in the robot frame (through its laser mount), at its stamp.
struct ScanReturns {
  double stamp_s = 0;
  std::vector<grid::Point2> returns_m;
};

// Every scan of the dataset, in record order.
std::vector<ScanReturns> ReturnsOfScans(const datasets::Dataset& dataset);

// The scans at the trajectory's poses (interpolated at each stamp); those outside its span are left
// out and counted.
struct Placement {
  std::vector<eval::PlacedScan> scans;
  size_t outside = 0;
};
Placement PlaceScans(const std::vector<ScanReturns>& scans, const eval::Trajectory& trajectory);

}  // namespace ddslam::run
