// Weighing the match against odometry (see odometry_fusion.hpp).
#include "tinyslam/odometry_fusion.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "tinyslam/scan_matcher.hpp"

namespace ddslam::tinyslam {

Eigen::Matrix3d CurvatureInformation(const std::function<double(const grid::Pose2&)>& score, const grid::Pose2& pose,
                                     double step_m, double step_rad, double temperature, double score_at_pose) {
  const double step[3] = {step_m, step_m, step_rad};
  // The score at pose + a * e_i * h_i + b * e_j * h_j.
  const auto score_at = [&](int i, double a, int j, double b) {
    double offset[3] = {0, 0, 0};
    offset[i] += a * step[i];
    offset[j] += b * step[j];
    return score({pose.x_m + offset[0], pose.y_m + offset[1], grid::WrapAngle(pose.yaw_rad + offset[2])});
  };
  const double centre = score_at_pose;
  Eigen::Matrix3d hessian;
  for (int i = 0; i < 3; ++i) {
    hessian(i, i) = (score_at(i, 1, i, 0) - 2 * centre + score_at(i, -1, i, 0)) / (step[i] * step[i]);
    for (int j = 0; j < i; ++j) {
      hessian(i, j) = hessian(j, i) =
          (score_at(i, 1, j, 1) - score_at(i, 1, j, -1) - score_at(i, -1, j, 1) + score_at(i, -1, j, -1)) /
          (4 * step[i] * step[j]);
    }
  }
  // The information is the negated curvature; a direction the score curves upward in (the matched
  // pose is not its maximum at this scale) carries none.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(-hessian);
  const Eigen::Vector3d clamped = eigen.eigenvalues().cwiseMax(0.0);
  return eigen.eigenvectors() * clamped.asDiagonal() * eigen.eigenvectors().transpose() / temperature;
}

Eigen::Matrix3d MatchInformation(const grid::OccupancyGrid& grid, const std::vector<BeamEnd>& ends,
                                 const grid::Pose2& mount, const grid::Pose2& pose, int stride,
                                 const OdometryFusionConfig& config, std::optional<double> score_at_pose) {
  const auto score = [&](const grid::Pose2& p) { return ScanMatcher::Score(grid, ends, mount, p, stride); };
  return CurvatureInformation(score, pose, config.curvature_step_cells * grid.resolution_m(), config.curvature_step_rad,
                              config.score_temperature, score_at_pose ? *score_at_pose : score(pose));
}

Eigen::Matrix3d OdometryStepCovariance(const OdometryFusionConfig& config, const grid::Pose2& delta) {
  const double distance_m = std::hypot(delta.x_m, delta.y_m);
  const double turn_rad = std::abs(delta.yaw_rad);
  const double sigma_xy =
      config.xy_sigma_min_m + config.xy_sigma_per_m * distance_m + config.xy_sigma_per_rad * turn_rad;
  const double sigma_yaw =
      config.yaw_sigma_min_rad + config.yaw_sigma_per_m * distance_m + config.yaw_sigma_per_rad * turn_rad;
  // Isotropic in x / y, so the same in the map frame as in the robot's.
  return Eigen::Vector3d(sigma_xy * sigma_xy, sigma_xy * sigma_xy, sigma_yaw * sigma_yaw).asDiagonal();
}

FusedPose FuseWithOdometry(const grid::Pose2& matched, const Eigen::Matrix3d& match_information,
                           const grid::Pose2& predicted, const Eigen::Matrix3d& odometry_covariance,
                           const OdometryFusionConfig& config) {
  const Eigen::Matrix3d odometry_information = odometry_covariance.inverse();
  const Eigen::Vector3d disagreement(predicted.x_m - matched.x_m, predicted.y_m - matched.y_m,
                                     grid::WrapAngle(predicted.yaw_rad - matched.yaw_rad));
  // In coordinates whitened by the odometry (Q^-1 = L L^T, z = L^T x) the odometry's information is
  // the identity and the match's M = L^-1 H L^-T. Along each eigenvector of M (eigenvalue lambda)
  // the difference of the two estimates has information lambda / (1 + lambda): d_i^2 of Eq. (3) is
  // taken per direction, so a disagreement across a corridor does not cost the odometry its weight
  // along it, where the match says nothing (lambda = 0, d_i = 0).
  const Eigen::Matrix3d lower = odometry_information.llt().matrixL();
  const Eigen::Matrix3d lower_inverse = lower.inverse();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(lower_inverse * match_information *
                                                             lower_inverse.transpose());
  const Eigen::Vector3d whitened = lower.transpose() * disagreement;
  const double k2 = config.disagreement_scale * config.disagreement_scale;
  Eigen::Vector3d weights;
  double innovation_sum = 0;
  int innovation_directions = 0;
  for (int i = 0; i < 3; ++i) {
    const double lambda = std::max(0.0, eigen.eigenvalues()(i));
    const double along = eigen.eigenvectors().col(i).dot(whitened);
    const double d2 = along * along * lambda / (1 + lambda);
    weights(i) = 1.0 / (1.0 + d2 / k2);
    if (lambda >= config.judging_information_ratio) {  // the match knows enough here to judge the odometry
      innovation_sum += d2;
      ++innovation_directions;
    }
  }
  const Eigen::Matrix3d weighted =
      lower * eigen.eigenvectors() * weights.asDiagonal() * eigen.eigenvectors().transpose() * lower.transpose();
  const Eigen::Matrix3d inverse = (match_information + weighted).inverse();
  const Eigen::Matrix3d covariance = 0.5 * (inverse + inverse.transpose());  // exactly symmetric, as /pose's
  const Eigen::Vector3d step = covariance * weighted * disagreement;
  const double mean_innovation = innovation_directions > 0 ? innovation_sum / innovation_directions : 0.0;
  return {{matched.x_m + step.x(), matched.y_m + step.y(), grid::WrapAngle(matched.yaw_rad + step.z())},
          covariance,
          mean_innovation,
          innovation_directions};
}

double AdaptOdometryNoiseScale(double scale, const FusedPose& fused, const OdometryFusionConfig& config) {
  if (fused.innovation_directions == 0) return scale;
  // d^2 has expectation 1 when Q is right; clipped, so that one slip does not inflate Q for long.
  const double normalised = std::min(fused.mean_innovation, 9.0);
  // Quick to learn that the odometry is worse than assumed, slow to believe it is better.
  const double rate = normalised > 1.0 ? config.noise_increase_rate : config.noise_decrease_rate;
  const double adapted = scale * (1.0 + rate * (normalised - 1.0));
  return std::clamp(adapted, config.noise_scale_min, config.noise_scale_max);
}

}  // namespace ddslam::tinyslam
