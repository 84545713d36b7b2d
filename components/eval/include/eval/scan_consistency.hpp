#pragma once
// Map consistency without a reference: how well the scans agree with each other where a trajectory
// places them. Each return p of scan k, placed in the map frame by k's pose, is scored by its
// distance to the nearest return q of the other scans whose poses lie within near_m of k's,
// truncated at cap_m (a return nothing else saw, e.g. a far wall seen once, costs cap_m):
//   c = mean over the returns p of  min(cap_m, min_q |p - q|)                              (1)
// A trajectory that places the scans where their walls coincide scores lower. Unlike ATE it needs
// no ground truth, so it can judge a reference trajectory too (a SLAM-corrected log's poses): of two
// trajectories of the same scans, the one with the lower c explains the scans better. The absolute
// value depends on the beam spacing and on how much of the world was seen only once; only
// trajectories of the same scans with the same options compare.
#include <vector>

#include "grid/geometry.hpp"

namespace ddslam::eval {

// A scan's returns in its robot frame (the laser mount applied) and the robot's pose.
struct PlacedScan {
  grid::Pose2 pose;
  std::vector<grid::Point2> returns_m;
};

// Options of Eq. (1).
struct ConsistencyOptions {
  double near_m = 3.0;  // scans whose poses are within this of each other are compared
  double cap_m = 0.3;   // the truncation of Eq. (1)
};

// Eq. (1) over every return, and per scan (in scan order; 0 for a scan without returns).
struct ConsistencyResult {
  size_t scans = 0;    // with at least one return and one other scan within near_m
  size_t returns = 0;  // scored
  double mean_m = 0;
  std::vector<double> per_scan_m;
};

// Throws std::invalid_argument for near_m or cap_m not finite and > 0.
ConsistencyResult EvaluateScanConsistency(const std::vector<PlacedScan>& scans, const ConsistencyOptions& options);

}  // namespace ddslam::eval
