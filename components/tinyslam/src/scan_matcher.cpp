// Monte-Carlo scan matching (see scan_matcher.hpp).
#include "tinyslam/scan_matcher.hpp"

#include <algorithm>
#include <limits>

namespace ddslam::tinyslam {

double ScanMatcher::Score(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                          const grid::Pose2& pose, int stride_beams) {
  const grid::Pose2 laser = grid::Compose(pose, mount);
  const double c = std::cos(laser.yaw_rad), s = std::sin(laser.yaw_rad);
  double sum = 0;
  size_t used = 0;
  const size_t stride = static_cast<size_t>(stride_beams);
  for (size_t i = 0; i < ends.size(); i += stride) {
    const grid::Point2& p = ends[i].point;
    sum += grid.InterpolatedMatchValue({laser.x_m + c * p.x_m - s * p.y_m, laser.y_m + s * p.x_m + c * p.y_m});
    ++used;
  }
  return used == 0 ? 0.0 : sum / static_cast<double>(used);
}

grid::Pose2 ScanMatcher::CoarseSearch(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends,
                                      const grid::Pose2& mount, const grid::Pose2& guess,
                                      const SearchWindow& window) const {
  // A joint sweep: every yaw offset in its window with every x/y offset in its window, on about
  // coarse_sweep_beams of the beams. For one yaw the end points only translate with (x, y), so they
  // are rotated once per yaw.
  const size_t stride = static_cast<size_t>(BeamStride(ends.size(), config_.coarse_sweep_beams));
  const int yaw_steps =
      window.sweep_yaw_rad > 0 ? static_cast<int>(window.sweep_yaw_rad / config_.coarse_yaw_step_rad) : 0;
  const int xy_steps = window.sweep_xy_m > 0 ? static_cast<int>(window.sweep_xy_m / config_.coarse_xy_step_m) : 0;
  std::vector<grid::Point2> rotated;
  rotated.reserve(ends.size() / stride + 1);
  grid::Pose2 best = guess;
  double best_objective = -std::numeric_limits<double>::infinity();
  for (int iyaw = -yaw_steps; iyaw <= yaw_steps; ++iyaw) {
    const grid::Pose2 turned{guess.x_m, guess.y_m, grid::WrapAngle(guess.yaw_rad + iyaw * config_.coarse_yaw_step_rad)};
    rotated.clear();
    const grid::Pose2 laser = grid::Compose(turned, mount);
    for (size_t i = 0; i < ends.size(); i += stride) rotated.push_back(grid::Transform(laser, ends[i].point));
    for (int ix = -xy_steps; ix <= xy_steps; ++ix) {
      for (int iy = -xy_steps; iy <= xy_steps; ++iy) {
        const double dx = ix * config_.coarse_xy_step_m, dy = iy * config_.coarse_xy_step_m;
        double sum = 0;
        for (const grid::Point2& q : rotated) sum += grid.InterpolatedMatchValue({q.x_m + dx, q.y_m + dy});
        const grid::Pose2 candidate{turned.x_m + dx, turned.y_m + dy, turned.yaw_rad};
        const double objective = sum / static_cast<double>(rotated.size()) - OdometryPenalty(guess, candidate, window);
        if (objective > best_objective) {
          best_objective = objective;
          best = candidate;
        }
      }
    }
  }
  return best;
}

ScanMatcher::SearchWindow ScanMatcher::ConfiguredWindow() const {
  return {config_.coarse_xy_window_m, config_.coarse_yaw_window_rad, config_.odometry_prior_xy_per_m2,
          config_.odometry_prior_yaw_per_rad2};
}

double ScanMatcher::OdometryPenalty(const grid::Pose2& prediction, const grid::Pose2& candidate,
                                    const SearchWindow& window) {
  const double dx = candidate.x_m - prediction.x_m, dy = candidate.y_m - prediction.y_m;
  const double dyaw = grid::WrapAngle(candidate.yaw_rad - prediction.yaw_rad);
  return window.prior_xy_per_m2 * (dx * dx + dy * dy) + window.prior_yaw_per_rad2 * dyaw * dyaw;
}

ScanMatcher::Result ScanMatcher::Match(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends,
                                       const grid::Pose2& mount, const grid::Pose2& prediction) {
  return Match(grid, ends, mount, prediction, ConfiguredWindow());
}

ScanMatcher::Result ScanMatcher::Match(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends,
                                       const grid::Pose2& mount, const grid::Pose2& prediction,
                                       const SearchWindow& window) {
  const bool sweep = window.sweep_yaw_rad > 0 || window.sweep_xy_m > 0;
  const grid::Pose2 start = sweep ? CoarseSearch(grid, ends, mount, prediction, window) : prediction;
  const int wide_stride = BeamStride(ends.size(), config_.coarse_match_beams);
  const int final_stride = BeamStride(ends.size(), config_.match_beams);
  int narrowings = 0;
  int stride = config_.max_narrowings > 0 ? wide_stride : final_stride;
  // The walk maximises the objective: the score minus the odometry prior's penalty.
  const auto objective = [&](const grid::Pose2& pose) {
    return Score(grid, ends, mount, pose, stride) - OdometryPenalty(prediction, pose, window);
  };
  Result best{start, 0.0, 1, false};
  double best_objective = objective(start);
  double sigma_xy = config_.sigma_xy_m, sigma_yaw = config_.sigma_yaw_rad;
  int failures = 0;
  std::normal_distribution<double> unit(0.0, 1.0);
  while (best.iterations < config_.max_iterations) {
    const grid::Pose2 candidate{best.pose.x_m + sigma_xy * unit(rng_), best.pose.y_m + sigma_xy * unit(rng_),
                                grid::WrapAngle(best.pose.yaw_rad + sigma_yaw * unit(rng_))};
    const double candidate_objective = objective(candidate);
    ++best.iterations;
    if (candidate_objective > best_objective) {
      best.pose = candidate;
      best_objective = candidate_objective;
      best.improved = true;
      failures = 0;
    } else if (++failures >= config_.max_failed_attempts) {
      if (++narrowings > config_.max_narrowings) break;
      sigma_xy *= config_.narrowing_factor;
      sigma_yaw *= config_.narrowing_factor;
      failures = 0;
      if (narrowings == config_.max_narrowings && stride != final_stride) {
        stride = final_stride;  // the narrowest search scores more beams: rescore the best pose with them
        best_objective = objective(best.pose);
        ++best.iterations;
      }
    }
  }
  if (start.x_m != prediction.x_m || start.y_m != prediction.y_m || start.yaw_rad != prediction.yaw_rad) {
    best.improved = true;
  }
  // The reported score is the plain score with the final beams, so scores of different scans compare.
  best.score = Score(grid, ends, mount, best.pose, final_stride);
  return best;
}

int ScanMatcher::BeamStride(size_t beams, int target_beams) {
  return static_cast<int>(std::max<size_t>(1, beams / static_cast<size_t>(target_beams)));
}

}  // namespace ddslam::tinyslam
