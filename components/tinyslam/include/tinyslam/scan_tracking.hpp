#pragma once
// One scan's pose against a map, the step mapping and localization share: the odometry step predicts
// the pose, the Monte-Carlo matcher corrects it (paper section III-A) and the fusion weighs the match
// against the odometry by how well the scan constrains each direction (odometry_fusion.hpp, Eqs. 1-4).
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "grid/occupancy_grid.hpp"
#include "tinyslam/config.hpp"
#include "tinyslam/motion_prediction.hpp"
#include "tinyslam/scan.hpp"
#include "tinyslam/scan_matcher.hpp"

namespace ddslam::tinyslam {

// The tracked pose, its covariance (x, y, yaw) against the map and the match behind it.
struct TrackedPose {
  grid::Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  // The odometry step's covariance the fusion weighed (its learned noise scale applied; wide after a
  // restart), robot frame.
  Eigen::Matrix3d odometry_covariance = Eigen::Matrix3d::Zero();
  ScanMatcher::Result match;
};

// `previous` is the pose at the last scan; `odometry_step` the odometry's motion since, in the robot
// frame (nullopt right after an odometry restart: no motion, a wide prior). `odometry_noise_scale`
// (Eq. 4) is learned in place when the fusion is on and the step is known.
TrackedPose TrackScan(const grid::OccupancyGrid& map, ScanMatcher& matcher, const TinySlamConfig& config,
                      const std::vector<BeamEnd>& ends, const grid::Pose2& mount, const grid::Pose2& previous,
                      const std::optional<grid::Pose2>& odometry_step, double& odometry_noise_scale);

// The same from any motion prior (tinyslam/motion_prediction.hpp): the odometry's or the scans'
// constant velocity; only an odometry prior teaches `odometry_noise_scale`.
TrackedPose TrackScan(const grid::OccupancyGrid& map, ScanMatcher& matcher, const TinySlamConfig& config,
                      const std::vector<BeamEnd>& ends, const grid::Pose2& mount, const grid::Pose2& previous,
                      const MotionPrior& prior, double& odometry_noise_scale);

// The fusion half of TrackScan for a match found some other way (a search): `match` weighed against
// the odometry's prediction from `previous` as TrackScan weighs its own.
TrackedPose FuseMatch(const grid::OccupancyGrid& map, const TinySlamConfig& config, const std::vector<BeamEnd>& ends,
                      const grid::Pose2& mount, const ScanMatcher::Result& match, const grid::Pose2& previous,
                      const std::optional<grid::Pose2>& odometry_step, double& odometry_noise_scale);
TrackedPose FuseMatch(const grid::OccupancyGrid& map, const TinySlamConfig& config, const std::vector<BeamEnd>& ends,
                      const grid::Pose2& mount, const ScanMatcher::Result& match, const grid::Pose2& previous,
                      const MotionPrior& prior, double& odometry_noise_scale);

}  // namespace ddslam::tinyslam
