#pragma once
// Never worse than odometry: the matched pose is weighed against the odometry prediction by how well
// the scan constrains each direction. The match's information is the curvature of the score S (the
// mean map value at the beam ends) around the matched pose, as a log-likelihood S / T would have it:
//   H = -(1 / T) * d^2 S / d(x, y, yaw)^2,  negative eigenvalues clamped to 0                (1)
// by central differences over a step of a few cells (h_xy in cells, h_yaw), so that it measures the walls'
// shape and not the cell texture along them: along a corridor the score is flat at that scale even
// where the cells along the wall differ. The odometry step's covariance grows with the distance and
// the angle turned (the alpha model of Probabilistic Robotics, isotropic in x/y):
//   sigma_xy = xy_min + xy_per_m * d + xy_per_rad * |dyaw|,
//   sigma_yaw = yaw_min + yaw_per_m * d + yaw_per_rad * |dyaw|                             (2)
// and the fused pose minimises the sum of both quadratic costs, the odometry's with a Cauchy weight
// on how far the two disagree, per direction the match constrains (a slipping wheel or a bumped
// robot is not pulled back to its odometry). With e = x_odometry - x_match, Q^-1 = L L^T and the
// eigen-decomposition L^-1 H L^-T = V diag(lambda_i) V^T:
//   d_i^2 = (V_i^T L^T e)^2 lambda_i / (1 + lambda_i),   w_i = 1 / (1 + d_i^2 / k^2)
//   W = L V diag(w_i) V^T L^T,   P = (H + W)^-1,   x = x_match + P W e                       (3)
// How noisy a robot's odometry is differs by orders of magnitude (a TurtleBot3's wheels on a smooth
// floor, Intel's raw odometry with heading errors of 25 degrees), so Q is learned: Q = s * Q_0 (Q_0
// from Eq. 2), and after each scan whose match judges the odometry the scale s follows the mean
// normalised disagreement d_i^2 over the directions where lambda_i is not small, whose expectation is 1 when Q is right
// (innovation-based adaptation), quickly upward (a robot whose odometry is worse than assumed must not be pulled by it
// for long) and slowly downward:
//   s <- clamp(s * (1 + rate * (min(mean d_i^2, 9) - 1)), s_min, s_max),
//   rate = increase_rate if mean d_i^2 > 1, else decrease_rate                               (4)
// Along a featureless corridor H has no x/y component in the corridor's direction: there the pose
// follows the odometry; where walls constrain the scan it follows the match. P is the covariance
// reported on /pose.
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "grid/occupancy_grid.hpp"
#include "tinyslam/config.hpp"
#include "tinyslam/scan.hpp"

namespace ddslam::tinyslam {

// Eq. (1) for any score: -(its Hessian at `pose` by central differences over step_m / step_rad) /
// temperature, negative eigenvalues clamped to 0; `score_at_pose` is score(pose).
Eigen::Matrix3d CurvatureInformation(const std::function<double(const grid::Pose2&)>& score, const grid::Pose2& pose,
                                     double step_m, double step_rad, double temperature, double score_at_pose);

// Eq. (1): the information of the match at robot pose `pose`, scoring every `stride`-th beam end.
// `score_at_pose`: that score at `pose` when the caller has it (the matcher reports it), else computed.
Eigen::Matrix3d MatchInformation(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends,
                                 const grid::Pose2& mount, const grid::Pose2& pose, int stride,
                                 const OdometryFusionConfig& config,
                                 std::optional<double> score_at_pose = std::nullopt);

// Eq. (2): the covariance (map frame, x / y / yaw) of the odometry step `delta` (robot frame).
Eigen::Matrix3d OdometryStepCovariance(const OdometryFusionConfig& config, const grid::Pose2& delta);

// A pose and its covariance (x, y, yaw), and what the disagreement says of the odometry's noise.
struct FusedPose {
  grid::Pose2 pose;
  Eigen::Matrix3d covariance;
  // The mean d_i^2 of Eq. (3) over the directions the match constrains well enough to judge the
  // odometry (lambda_i >= judging_information_ratio), and how many there were (0: none).
  double mean_innovation = 0;
  int innovation_directions = 0;
};

// Eq. (3): the match `matched` with information `match_information`, and the odometry prediction
// `predicted` with covariance `odometry_covariance` (k is config.disagreement_scale).
FusedPose FuseWithOdometry(const grid::Pose2& matched, const Eigen::Matrix3d& match_information,
                           const grid::Pose2& predicted, const Eigen::Matrix3d& odometry_covariance,
                           const OdometryFusionConfig& config);

// Eq. (4): the odometry noise scale after one fused scan (see above), within the configured bounds.
double AdaptOdometryNoiseScale(double scale, const FusedPose& fused, const OdometryFusionConfig& config);

}  // namespace ddslam::tinyslam
