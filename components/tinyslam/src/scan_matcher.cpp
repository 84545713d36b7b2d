// Monte-Carlo scan matching (see scan_matcher.hpp).
#include "tinyslam/scan_matcher.hpp"

namespace ddslam::tinyslam {

double ScanMatcher::Score(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                          const grid::Pose2& pose, int stride_beams) const {
  const grid::Pose2 laser = grid::Compose(pose, mount);
  const double c = std::cos(laser.yaw_rad), s = std::sin(laser.yaw_rad);
  double sum = 0;
  size_t used = 0;
  const size_t stride = static_cast<size_t>(stride_beams);
  for (size_t i = 0; i < ends.size(); i += stride) {
    const grid::Point2& p = ends[i].point;
    sum += grid.InterpolatedProbability({laser.x_m + c * p.x_m - s * p.y_m, laser.y_m + s * p.x_m + c * p.y_m});
    ++used;
  }
  return used == 0 ? 0.0 : sum / static_cast<double>(used);
}

grid::Pose2 ScanMatcher::CoarseSearch(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends,
                                      const grid::Pose2& mount, const grid::Pose2& guess) const {
  const int stride = config_.coarse_beam_stride;
  grid::Pose2 best = guess;
  double best_score = Score(grid, ends, mount, guess, stride);
  const auto consider = [&](const grid::Pose2& candidate) {
    const double score = Score(grid, ends, mount, candidate, stride);
    if (score > best_score) {
      best_score = score;
      best = candidate;
    }
  };
  if (config_.coarse_yaw_window_rad > 0) {
    const int steps = static_cast<int>(config_.coarse_yaw_window_rad / config_.coarse_yaw_step_rad);
    for (int i = -steps; i <= steps; ++i) {
      if (i != 0) consider({guess.x_m, guess.y_m, grid::WrapAngle(guess.yaw_rad + i * config_.coarse_yaw_step_rad)});
    }
  }
  if (config_.coarse_xy_window_m > 0) {
    const grid::Pose2 centre = best;
    const int steps = static_cast<int>(config_.coarse_xy_window_m / config_.coarse_xy_step_m);
    for (int ix = -steps; ix <= steps; ++ix) {
      for (int iy = -steps; iy <= steps; ++iy) {
        if (ix != 0 || iy != 0) {
          consider({centre.x_m + ix * config_.coarse_xy_step_m, centre.y_m + iy * config_.coarse_xy_step_m, centre.yaw_rad});
        }
      }
    }
  }
  return best;
}

ScanMatcher::Result ScanMatcher::Match(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends,
                                       const grid::Pose2& mount, const grid::Pose2& guess_in) {
  const bool coarse = config_.coarse_yaw_window_rad > 0 || config_.coarse_xy_window_m > 0;
  const grid::Pose2 guess = coarse ? CoarseSearch(grid, ends, mount, guess_in) : guess_in;
  int narrowings = 0;
  const auto stride = [&] {
    return narrowings < config_.max_narrowings ? config_.coarse_beam_stride : config_.beam_stride;
  };
  Result best{guess, Score(grid, ends, mount, guess, stride()), 1, false};
  double sigma_xy = config_.sigma_xy_m, sigma_yaw = config_.sigma_yaw_rad;
  int failures = 0;
  std::normal_distribution<double> unit(0.0, 1.0);
  while (best.iterations < config_.max_iterations) {
    const grid::Pose2 candidate{best.pose.x_m + sigma_xy * unit(rng_), best.pose.y_m + sigma_xy * unit(rng_),
                                grid::WrapAngle(best.pose.yaw_rad + sigma_yaw * unit(rng_))};
    const double score = Score(grid, ends, mount, candidate, stride());
    ++best.iterations;
    if (score > best.score) {
      best.pose = candidate;
      best.score = score;
      best.improved = true;
      failures = 0;
    } else if (++failures >= config_.max_failed_attempts) {
      if (++narrowings > config_.max_narrowings) break;
      sigma_xy *= config_.narrowing_factor;
      sigma_yaw *= config_.narrowing_factor;
      failures = 0;
      if (narrowings == config_.max_narrowings) {
        best.score = Score(grid, ends, mount, best.pose, stride());  // rescored with the final stride
        ++best.iterations;
      }
    }
  }
  if (coarse && (guess.x_m != guess_in.x_m || guess.y_m != guess_in.y_m || guess.yaw_rad != guess_in.yaw_rad)) {
    best.improved = true;
  }
  // The reported score always uses the final stride, so scores of different scans compare.
  if (narrowings < config_.max_narrowings) best.score = Score(grid, ends, mount, best.pose, config_.beam_stride);
  return best;
}

}  // namespace ddslam::tinyslam
