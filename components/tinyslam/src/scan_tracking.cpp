// The shared tracking step (see scan_tracking.hpp).
#include "tinyslam/scan_tracking.hpp"

#include <algorithm>
#include <cmath>

#include "tinyslam/odometry_fusion.hpp"

namespace ddslam::tinyslam {

namespace {

MotionPrior PriorOf(const TinySlamConfig& config, const std::optional<grid::Pose2>& odometry_step, double noise_scale) {
  // Right after an odometry restart the motion since the last scan is unknown: a wide prior.
  return odometry_step ? OdometryPrior(config.odometry_fusion, *odometry_step, noise_scale)
                       : MotionPrior::Unknown(MotionSource::kOdometry);
}

// A prediction less certain than odometry's is swept over 3 sigma of it (at least the configured
// windows, at most motion.max_search_m / max_search_rad), and kept to by its own Gaussian in score
// units: T * d^2 / (2 sigma^2), T the score difference worth one unit of log-likelihood (Eq. 1).
ScanMatcher::SearchWindow SearchFor(const TinySlamConfig& config, const MotionPrior& prior) {
  const double var_xy = std::max(prior.covariance(0, 0), prior.covariance(1, 1));
  const double var_yaw = prior.covariance(2, 2);
  const double temperature = config.odometry_fusion.score_temperature;
  return {std::clamp(3 * std::sqrt(var_xy), config.matcher.coarse_xy_window_m, config.motion.max_search_m),
          std::clamp(3 * std::sqrt(var_yaw), config.matcher.coarse_yaw_window_rad, config.motion.max_search_rad),
          temperature / (2 * var_xy), temperature / (2 * var_yaw)};
}

}  // namespace

TrackedPose TrackScan(const grid::OccupancyGrid& map, ScanMatcher& matcher, const TinySlamConfig& config,
                      const std::vector<BeamEnd>& ends, const grid::Pose2& mount, const grid::Pose2& previous,
                      const std::optional<grid::Pose2>& odometry_step, double& odometry_noise_scale) {
  return TrackScan(map, matcher, config, ends, mount, previous, PriorOf(config, odometry_step, odometry_noise_scale),
                   odometry_noise_scale);
}

TrackedPose TrackScan(const grid::OccupancyGrid& map, ScanMatcher& matcher, const TinySlamConfig& config,
                      const std::vector<BeamEnd>& ends, const grid::Pose2& mount, const grid::Pose2& previous,
                      const MotionPrior& prior, double& odometry_noise_scale) {
  const grid::Pose2 predicted = grid::Compose(previous, prior.step);
  const ScanMatcher::Result match = prior.source == MotionSource::kScans
                                        ? matcher.Match(map, ends, mount, predicted, SearchFor(config, prior))
                                        : matcher.Match(map, ends, mount, predicted);
  return FuseMatch(map, config, ends, mount, match, previous, prior, odometry_noise_scale);
}

TrackedPose FuseMatch(const grid::OccupancyGrid& map, const TinySlamConfig& config, const std::vector<BeamEnd>& ends,
                      const grid::Pose2& mount, const ScanMatcher::Result& match, const grid::Pose2& previous,
                      const std::optional<grid::Pose2>& odometry_step, double& odometry_noise_scale) {
  return FuseMatch(map, config, ends, mount, match, previous, PriorOf(config, odometry_step, odometry_noise_scale),
                   odometry_noise_scale);
}

TrackedPose FuseMatch(const grid::OccupancyGrid& map, const TinySlamConfig& config, const std::vector<BeamEnd>& ends,
                      const grid::Pose2& mount, const ScanMatcher::Result& match, const grid::Pose2& previous,
                      const MotionPrior& prior, double& odometry_noise_scale) {
  TrackedPose tracked;
  const grid::Pose2 predicted = grid::Compose(previous, prior.step);
  tracked.match = match;
  const Eigen::Matrix3d& odometry_covariance = prior.covariance;
  tracked.odometry_covariance = odometry_covariance;
  if (!config.odometry_fusion.enabled) {
    tracked.pose = tracked.match.pose;
    tracked.covariance = odometry_covariance;
    return tracked;
  }
  // The matcher's reported score is the plain score with the final beams: the curvature's centre.
  const int stride = ScanMatcher::BeamStride(ends.size(), config.matcher.match_beams);
  const Eigen::Matrix3d information =
      MatchInformation(map, ends, mount, tracked.match.pose, stride, config.odometry_fusion, tracked.match.score);
  const FusedPose fused =
      FuseWithOdometry(tracked.match.pose, information, predicted, odometry_covariance, config.odometry_fusion);
  tracked.pose = fused.pose;
  tracked.covariance = fused.covariance;
  if (prior.source == MotionSource::kOdometry && prior.known)
    odometry_noise_scale = AdaptOdometryNoiseScale(odometry_noise_scale, fused, config.odometry_fusion);
  return tracked;
}

}  // namespace ddslam::tinyslam
