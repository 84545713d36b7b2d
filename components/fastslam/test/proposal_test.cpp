// FastSLAM 2.0's proposal: the propagated motion covariance is the spread of poses the sampled
// motion model gives (Monte Carlo, first order), a sighting pulls the pose Gaussian to where it puts
// the robot and shrinks it, and a degenerate Gaussian draws its mean.
#include "fastslam/proposal.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ddslam::fastslam {
namespace {

const std::array<double, 4> kAlphas{0.01, 0.005, 0.01, 0.002};

// Odometry poses of a gentle arc: 20 steps of 0.1 m turning 0.05 rad each.
std::vector<grid::Pose2> Arc() {
  std::vector<grid::Pose2> poses{{0, 0, 0}};
  for (int i = 0; i < 20; ++i) poses.push_back(grid::Compose(poses.back(), {0.1, 0, 0.05}));
  return poses;
}

TEST(Proposal, PropagatedCovarianceMatchesTheSampledMotionModel) {
  const auto odom = Arc();
  PoseGaussian g;
  for (size_t i = 1; i < odom.size(); ++i) PropagateMotion(g, odom[i - 1], odom[i], kAlphas);
  EXPECT_NEAR(g.mean.x_m, odom.back().x_m, 1e-9);  // the noise-free motion: the odometry's
  EXPECT_NEAR(g.mean.y_m, odom.back().y_m, 1e-9);
  std::mt19937_64 rng(7);
  const int draws = 20000;
  std::vector<Eigen::Vector3d> ends;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int d = 0; d < draws; ++d) {
    grid::Pose2 x;
    for (size_t i = 1; i < odom.size(); ++i) x = SampleMotionOdometry(x, odom[i - 1], odom[i], kAlphas, rng);
    ends.emplace_back(x.x_m, x.y_m, x.yaw_rad);
    mean += ends.back() / draws;
  }
  Eigen::Matrix3d sampled = Eigen::Matrix3d::Zero();
  for (const auto& e : ends) sampled += (e - mean) * (e - mean).transpose() / (draws - 1);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const double scale = std::sqrt(sampled(r, r) * sampled(c, c));
      EXPECT_NEAR(g.covariance(r, c), sampled(r, c), 0.1 * scale) << r << "," << c;
    }
  }
}

TEST(Proposal, ASightingPullsThePoseToWhereItPutsTheRobotAndShrinksIt) {
  PoseGaussian g;
  g.mean = {0.3, -0.2, 0.05};  // where the odometry says; the robot is at the origin facing +x
  g.covariance = Eigen::Vector3d(0.1, 0.1, 0.01).asDiagonal();
  const grid::Pose2 truth{0, 0, 0};
  LandmarkEstimate landmark;
  landmark.mean = {3, 1};
  landmark.covariance = Eigen::Matrix2d::Identity() * 1e-4;
  const Eigen::Matrix2d Q = Eigen::Vector2d(0.01, 0.001).asDiagonal();
  const Eigen::Vector2d z = PredictMeasurement(truth, landmark.mean);
  const Observation sighting{1, z(0), z(1), {}};
  LandmarkEstimate second = landmark;
  second.mean = {1, -3};
  const Eigen::Vector2d z2 = PredictMeasurement(truth, second.mean);
  const double before_m = std::hypot(g.mean.x_m, g.mean.y_m);
  const double log_factor = ConditionOnObservation(g, landmark, sighting, Q);
  ConditionOnObservation(g, second, {2, z2(0), z2(1), {}}, Q);
  EXPECT_TRUE(std::isfinite(log_factor));
  EXPECT_LT(std::hypot(g.mean.x_m, g.mean.y_m), 0.3 * before_m);
  EXPECT_LT(std::abs(g.mean.yaw_rad), 0.02);
  EXPECT_LT(g.covariance.trace(), 0.2 * 0.21);
  EXPECT_GT(g.covariance.determinant(), 0);  // still a Gaussian
}

TEST(Proposal, ADegenerateGaussianDrawsItsMeanAndAWideOneSpreads) {
  std::mt19937_64 rng(1);
  PoseGaussian g;
  g.mean = {1, 2, 3};
  const grid::Pose2 x = SamplePose(g, rng);
  EXPECT_DOUBLE_EQ(x.x_m, 1);
  EXPECT_DOUBLE_EQ(x.y_m, 2);
  EXPECT_DOUBLE_EQ(x.yaw_rad, 3);
  g.covariance = Eigen::Vector3d(0.04, 0.01, 0.0).asDiagonal();
  double sum_x2 = 0, sum_y2 = 0;
  for (int i = 0; i < 4000; ++i) {
    const grid::Pose2 s = SamplePose(g, rng);
    sum_x2 += (s.x_m - 1) * (s.x_m - 1) / 4000;
    sum_y2 += (s.y_m - 2) * (s.y_m - 2) / 4000;
    EXPECT_DOUBLE_EQ(s.yaw_rad, 3);
  }
  EXPECT_NEAR(sum_x2, 0.04, 0.004);
  EXPECT_NEAR(sum_y2, 0.01, 0.001);
}

}  // namespace
}  // namespace ddslam::fastslam
