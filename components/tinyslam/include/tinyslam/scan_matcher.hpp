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

  // `prediction` is the robot pose predicted from odometry; `mount` the laser pose on the robot.
  Result Match(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
               const grid::Pose2& prediction);

  // How well every `stride`-th end point fits the map from robot pose `pose` (higher is better).
  static double Score(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                      const grid::Pose2& pose, int stride = 1);

  // Every n-th beam, so that about `target_beams` of `beams` are scored (all if fewer).
  static int BeamStride(size_t beams, int target_beams);

 private:
  // The best pose of the optional coarse sweep (yaw, then x/y), or `guess` if nothing beats it.
  grid::Pose2 CoarseSearch(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                           const grid::Pose2& guess) const;

  // The odometry prior's penalty for moving `candidate` away from `prediction`.
  double OdometryPenalty(const grid::Pose2& prediction, const grid::Pose2& candidate) const;

  MatcherConfig config_;
  std::mt19937_64 rng_;
};

}  // namespace ddslam::tinyslam
