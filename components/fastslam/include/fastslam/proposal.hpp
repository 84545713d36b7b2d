#pragma once
// FastSLAM 2.0's pose proposal (Montemerlo et al. 2003; Probabilistic Robotics Table 13.2): the
// particle moves by the odometry without noise while the motion noise is gathered as a covariance;
// at the next observations the pose Gaussian is conditioned on them (one linearised measurement
// update each, in turn) and only then sampled, so that few particles land where the landmarks put
// the robot rather than where the odometry alone would.
#include <Eigen/Core>
#include <random>

#include "fastslam/landmark_map.hpp"
#include "fastslam/models.hpp"

namespace ddslam::fastslam {

// The pose a particle would reach and the covariance of the motion noise since it was last sampled.
struct PoseGaussian {
  grid::Pose2 mean;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // x, y, yaw
};

// The odometry motion of Eqs. 8-17 without noise, applied to `gaussian.mean`, and its noise
// propagated to first order: P' = F P F^T + V M V^T, with F = d(pose')/d(pose), V = d(pose')/d(rot1,
// trans, rot2) and M the alpha-weighted variances of Eqs. 11-13 (Probabilistic Robotics Table 5.6).
void PropagateMotion(PoseGaussian& gaussian, const grid::Pose2& odom_before, const grid::Pose2& odom_after,
                     const std::array<double, 4>& alphas);

// H_x = dh/dx, Eq. P1: the range/bearing model's Jacobian by the robot pose (x, y, yaw).
Eigen::Matrix<double, 2, 3> PoseJacobian(const grid::Pose2& x, const Eigen::Vector2d& m);

// One observation of a mapped landmark, folded into the pose Gaussian (Eqs. P2-P4):
// L = H_x P H_x^T + H_m Sigma H_m^T + Q, K = P H_x^T L^-1, mean + K nu, (I - K H_x) P.
// Returns log N(nu; 0, L), the observation's importance factor (Eq. P5).
double ConditionOnObservation(PoseGaussian& gaussian, const LandmarkEstimate& landmark, const Observation& z,
                              const Eigen::Matrix2d& Q);

// The observation's fit under the pose Gaussian without conditioning: nu^T L^-1 nu and log N(nu; 0, L).
struct ProposalFit {
  double mahalanobis2 = 0;
  double log_likelihood = 0;
  double log_normaliser = 0;
};
ProposalFit FitUnderGaussian(const PoseGaussian& gaussian, const LandmarkEstimate& landmark, const Observation& z,
                             const Eigen::Matrix2d& Q);

// A pose drawn from the Gaussian (yaw wrapped); a degenerate covariance draws its mean.
grid::Pose2 SamplePose(const PoseGaussian& gaussian, std::mt19937_64& rng);

}  // namespace ddslam::fastslam
