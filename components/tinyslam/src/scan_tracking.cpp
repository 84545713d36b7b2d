// The shared tracking step (see scan_tracking.hpp).
#include "tinyslam/scan_tracking.hpp"

#include "tinyslam/odometry_fusion.hpp"

namespace ddslam::tinyslam {

TrackedPose TrackScan(const grid::OccupancyGrid& map, ScanMatcher& matcher, const TinySlamConfig& config,
                      const std::vector<BeamEnd>& ends, const grid::Pose2& mount, const grid::Pose2& previous,
                      const std::optional<grid::Pose2>& odometry_step, double& odometry_noise_scale) {
  const grid::Pose2 predicted = grid::Compose(previous, odometry_step.value_or(grid::Pose2{}));
  return FuseMatch(map, config, ends, mount, matcher.Match(map, ends, mount, predicted), previous, odometry_step,
                   odometry_noise_scale);
}

TrackedPose FuseMatch(const grid::OccupancyGrid& map, const TinySlamConfig& config, const std::vector<BeamEnd>& ends,
                      const grid::Pose2& mount, const ScanMatcher::Result& match, const grid::Pose2& previous,
                      const std::optional<grid::Pose2>& odometry_step, double& odometry_noise_scale) {
  TrackedPose tracked;
  const grid::Pose2 predicted = grid::Compose(previous, odometry_step.value_or(grid::Pose2{}));
  tracked.match = match;
  // Right after an odometry restart the motion since the last scan is unknown: a wide prior.
  const Eigen::Matrix3d odometry_covariance =
      odometry_step ? (odometry_noise_scale * OdometryStepCovariance(config.odometry_fusion, *odometry_step)).eval()
                    : Eigen::Matrix3d::Identity().eval();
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
  if (odometry_step)
    odometry_noise_scale = AdaptOdometryNoiseScale(odometry_noise_scale, fused, config.odometry_fusion);
  return tracked;
}

}  // namespace ddslam::tinyslam
