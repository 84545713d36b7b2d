#pragma once
// The Monte-Carlo scan matcher of tinySLAM (paper section III-A): from the odometry-predicted pose,
// try normally distributed perturbations of (x, y, yaw), keep any that fits the map better, narrow
// the search after repeated failures, and stop at an explicit iteration limit. An optional joint
// (x, y, yaw) sweep picks the walk's start; the walk maximises the score minus a weak odometry prior.
// Each stage scores an evenly spread subset of the beams (coarse_sweep_beams, coarse_match_beams,
// then match_beams in the narrowest search).
#include <random>
#include <vector>

#include "grid/occupancy_grid.hpp"
#include "tinyslam/config.hpp"
#include "tinyslam/scan.hpp"

namespace ddslam::tinyslam {

class ScanMatcher {
 public:
  explicit ScanMatcher(const MatcherConfig& config) : config_(config), rng_(config.seed) {}

  // Outcome of one search.
  struct Result {
    grid::Pose2 pose;
    double score = 0;       // mean occupancy probability at the beam end points, in [0, 1]
    int iterations = 0;     // candidates evaluated
    bool improved = false;  // a candidate beat the prediction
  };

  // How widely one search looks and how strongly it keeps to the prediction: the coarse sweep's
  // half-widths (0 in both: no sweep) and the prior's weights (score - xy * d_xy^2 - yaw * d_yaw^2).
  struct SearchWindow {
    double sweep_xy_m = 0;
    double sweep_yaw_rad = 0;
    double prior_xy_per_m2 = 0;
    double prior_yaw_per_rad2 = 0;
  };

  // `prediction` is the robot pose predicted from odometry; `mount` the laser pose on the robot.
  Result Match(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
               const grid::Pose2& prediction);
  // The same with `window` in place of the configured coarse windows and prior weights (a
  // prediction less certain than odometry's: scans alone).
  Result Match(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
               const grid::Pose2& prediction, const SearchWindow& window);

  // How well every `stride`-th end point fits the map from robot pose `pose` (higher is better).
  static double Score(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                      const grid::Pose2& pose, int stride = 1);

  // Every n-th beam, so that about `target_beams` of `beams` are scored (all if fewer).
  static int BeamStride(size_t beams, int target_beams);

 private:
  // The best pose of the optional coarse sweep (yaw, then x/y), or `guess` if nothing beats it.
  grid::Pose2 CoarseSearch(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                           const grid::Pose2& guess, const SearchWindow& window) const;

  // The odometry prior's penalty for moving `candidate` away from `prediction`.
  static double OdometryPenalty(const grid::Pose2& prediction, const grid::Pose2& candidate,
                                const SearchWindow& window);
  // The configured search: coarse_*_window and odometry_prior_*.
  SearchWindow ConfiguredWindow() const;

  MatcherConfig config_;
  std::mt19937_64 rng_;
};

}  // namespace ddslam::tinyslam
