// Weighing the match against odometry: the information sees only the directions walls constrain, the
// fusion follows odometry where the scan says nothing, and tinySLAM along a featureless corridor
// stays with the odometry there instead of sliding.
#include "tinyslam/odometry_fusion.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <vector>

#include "synthetic_world.hpp"
#include "tinyslam/scan_inserter.hpp"
#include "tinyslam/tiny_slam.hpp"

namespace ddslam::tinyslam {
namespace {

// A corridor 30 m long and 2 m wide (0.1 m cells), closed at both ends.
testing::SyntheticWorld Corridor() {
  const size_t cols = 300;
  std::vector<std::string> rows(22, "#" + std::string(cols - 2, '.') + "#");
  rows.front() = std::string(cols, '#');
  rows.back() = std::string(cols, '#');
  return testing::SyntheticWorld(rows, 0.1);
}

constexpr int kBeams = 360;
constexpr double kFov = 2 * M_PI * 359 / 360;

TEST(MatchInformation, SeesOnlyTheDirectionsTheWallsConstrain) {
  const auto world = Corridor();
  const grid::Pose2 pose{15.0, 1.1, 0.0};
  const Scan scan = world.ScanFrom(pose, kBeams, kFov, 4.0);  // the far ends are out of range
  MapConfig map;
  grid::OccupancyGrid grid(0.1, 320, 40, {-1.0, -0.9}, false, 0.0f);
  ScanInserter(map).Insert(grid, pose, scan, UsableReturns(scan), 0.9f);
  const OdometryFusionConfig config;
  const Eigen::Matrix3d h = MatchInformation(grid, UsableReturns(scan), grid::Pose2{}, pose, 1, config);
  // Across the corridor and in yaw the walls constrain the scan; along it only the ends of the
  // mapped wall do (the map holds this one scan), more than an order of magnitude less.
  EXPECT_GT(h(1, 1), 1e3);
  EXPECT_GT(h(2, 2), 1e3);
  EXPECT_LT(h(0, 0), 0.05 * h(1, 1));
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(h).eigenvalues().minCoeff(), -1e-9);

  // At the far end the end wall is in range: now x is constrained too.
  const grid::Pose2 near_end{28.0, 1.1, 0.0};
  const Scan end_scan = world.ScanFrom(near_end, kBeams, kFov, 4.0);
  ScanInserter(map).Insert(grid, near_end, end_scan, UsableReturns(end_scan), 0.9f);
  const Eigen::Matrix3d h_end = MatchInformation(grid, UsableReturns(end_scan), grid::Pose2{}, near_end, 1, config);
  EXPECT_GT(h_end(0, 0), 0.05 * h_end(1, 1));
  // And the temperature scales it: half the temperature, twice the information.
  OdometryFusionConfig colder = config;
  colder.score_temperature /= 2;
  const Eigen::Matrix3d h_cold = MatchInformation(grid, UsableReturns(end_scan), grid::Pose2{}, near_end, 1, colder);
  EXPECT_NEAR(h_cold(0, 0), 2 * h_end(0, 0), 1e-9 * h_cold(0, 0));
}

TEST(OdometryStepCovariance, GrowsWithDistanceAndTurn) {
  OdometryFusionConfig c;
  c.xy_sigma_min_m = 0.01;
  c.xy_sigma_per_m = 0.1;
  c.xy_sigma_per_rad = 0.2;
  c.yaw_sigma_min_rad = 0.001;
  c.yaw_sigma_per_m = 0.03;
  c.yaw_sigma_per_rad = 0.1;
  const Eigen::Matrix3d still = OdometryStepCovariance(c, {});
  EXPECT_NEAR(still(0, 0), 0.01 * 0.01, 1e-15);
  EXPECT_NEAR(still(2, 2), 0.001 * 0.001, 1e-15);
  const Eigen::Matrix3d step = OdometryStepCovariance(c, {0.3, 0.4, -0.5});  // 0.5 m and 0.5 rad
  EXPECT_NEAR(step(0, 0), std::pow(0.01 + 0.05 + 0.1, 2), 1e-12);
  EXPECT_NEAR(step(1, 1), step(0, 0), 1e-15);
  EXPECT_NEAR(step(2, 2), std::pow(0.001 + 0.015 + 0.05, 2), 1e-12);
  EXPECT_EQ(step(0, 1), 0.0);
}

TEST(FuseWithOdometry, FollowsTheOdometryWhereTheMatchSaysNothing) {
  const grid::Pose2 matched{1.0, 2.0, 0.1}, predicted{1.4, 1.8, 0.3};
  const Eigen::Matrix3d odometry = Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal();
  // No information: the odometry prediction, with its covariance.
  const FusedPose none = FuseWithOdometry(matched, Eigen::Matrix3d::Zero(), predicted, odometry, {});
  EXPECT_NEAR(none.pose.x_m, 1.4, 1e-12);
  EXPECT_NEAR(none.pose.y_m, 1.8, 1e-12);
  EXPECT_NEAR(none.pose.yaw_rad, 0.3, 1e-12);
  EXPECT_TRUE(none.covariance.isApprox(odometry, 1e-12));
  // A corridor along x: y and yaw from the match, x from odometry (the disagreement across the
  // corridor, 2 sigma, weakens the odometry across it only).
  const Eigen::Matrix3d corridor = Eigen::Vector3d(0.0, 1e8, 1e8).asDiagonal();
  const FusedPose along = FuseWithOdometry(matched, corridor, predicted, odometry, {});
  EXPECT_NEAR(along.pose.x_m, 1.4, 1e-9);
  EXPECT_NEAR(along.pose.y_m, 2.0, 1e-5);
  EXPECT_NEAR(along.pose.yaw_rad, 0.1, 1e-5);
  EXPECT_NEAR(along.covariance(0, 0), 0.01, 1e-12);
  EXPECT_LT(along.covariance(1, 1), 1e-7);
  // Equal information: half-way, and half the variance.
  OdometryFusionConfig no_kernel;
  no_kernel.disagreement_scale = 1e6;
  const FusedPose equal = FuseWithOdometry(matched, odometry.inverse(), predicted, odometry, no_kernel);
  EXPECT_NEAR(equal.pose.x_m, 1.2, 1e-9);
  EXPECT_NEAR(equal.pose.yaw_rad, 0.2, 1e-9);
  EXPECT_NEAR(equal.covariance(2, 2), 0.0005, 1e-12);
  // Headings either side of +-pi meet on the short arc.
  const FusedPose wrapped =
      FuseWithOdometry({0, 0, M_PI - 0.1}, odometry.inverse(), {0, 0, -M_PI + 0.1}, odometry, no_kernel);
  EXPECT_NEAR(std::abs(wrapped.pose.yaw_rad), M_PI, 1e-9);
  // Odometry far from a confident match in a direction the match constrains (a slipping wheel)
  // loses its weight: d = 2k gives a fifth, d = 10k under 1 %.
  OdometryFusionConfig kernel;
  kernel.disagreement_scale = 2.0;
  const Eigen::Matrix3d confident = Eigen::Vector3d(1e12, 1e12, 1e12).asDiagonal();
  const grid::Pose2 slipped_4_sigma{1.4, 2.0, 0.1}, slipped_20_sigma{3.0, 2.0, 0.1};
  EXPECT_NEAR(FuseWithOdometry(matched, confident, slipped_4_sigma, odometry, kernel).covariance(0, 0), 0, 1e-11);
  const Eigen::Matrix3d loose = Eigen::Vector3d(1.0 / 0.01, 1.0, 1.0).asDiagonal();  // x: as sure as odometry
  const double x4 = FuseWithOdometry(matched, loose, slipped_4_sigma, odometry, kernel).pose.x_m;
  const double x20 = FuseWithOdometry(matched, loose, slipped_20_sigma, odometry, kernel).pose.x_m;
  // Combined sigma of the difference: sqrt(0.01 + 0.01) = 0.141 m; 0.4 m is d = 2.83, 2 m d = 14.1.
  const double w4 = 1 / (1 + 8.0 / 4), w20 = 1 / (1 + 200.0 / 4);
  EXPECT_NEAR(x4, 1.0 + 0.4 * w4 / (1 + w4), 1e-9);
  EXPECT_NEAR(x20, 1.0 + 2.0 * w20 / (1 + w20), 1e-9);
  EXPECT_LT(x20 - 1.0, 0.05);
}

// Drives along the corridor with odometry that over-reports distance by 5 % and drifts sideways and
// in heading; returns the largest errors of the SLAM pose (along, across, yaw) and of odometry.
struct CorridorErrors {
  double slam_along_m = 0, slam_across_m = 0, slam_yaw_rad = 0, odometry_along_m = 0, odometry_across_m = 0;
};
CorridorErrors DriveCorridor(const TinySlamConfig& config) {
  const auto world = Corridor();
  TinySlam slam(config);
  CorridorErrors e;
  grid::Pose2 odometry{3.0, 1.1, 0.0};
  grid::Pose2 truth = odometry;
  for (int i = 0; i < 100; ++i) {
    // 5 % too far, a sideways creep and a heading drift of 0.05 rad over the whole drive.
    const grid::Pose2 odometry_step{0.21, 0.004, 0.0005};
    if (i > 0) {
      truth = grid::Compose(truth, grid::Pose2{0.2, 0.0, 0.0});
      odometry = grid::Compose(odometry, odometry_step);
    }
    const double noise_scale = slam.odometry_noise_scale();  // what this scan's fusion uses
    const auto u = slam.AddScan(world.ScanFrom(truth, kBeams, kFov, 4.0), odometry);
    EXPECT_TRUE(u.accepted);
    e.slam_along_m = std::max(e.slam_along_m, std::abs(u.pose.x_m - truth.x_m));
    e.slam_across_m = std::max(e.slam_across_m, std::abs(u.pose.y_m - truth.y_m));
    e.slam_yaw_rad = std::max(e.slam_yaw_rad, std::abs(grid::WrapAngle(u.pose.yaw_rad - truth.yaw_rad)));
    e.odometry_along_m = std::max(e.odometry_along_m, std::abs(odometry.x_m - truth.x_m));
    e.odometry_across_m = std::max(e.odometry_across_m, std::abs(odometry.y_m - truth.y_m));
    // The covariance is symmetric and positive definite; along the corridor it is the odometry
    // step's (nothing else knows x there).
    EXPECT_TRUE(u.covariance.isApprox(u.covariance.transpose(), 1e-12));
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(u.covariance).eigenvalues().minCoeff(), 0.0);
    if (i >= 5) {  // once the map holds a few scans
      const double odometry_variance =
          noise_scale * OdometryStepCovariance(config.odometry_fusion, odometry_step)(0, 0);
      EXPECT_GT(u.covariance(0, 0), 0.8 * odometry_variance) << "scan " << i;
    }
  }
  return e;
}

// Eq. (4): the scale grows on disagreements (clipped at d^2 = 9), shrinks slowly on agreement, stays
// put where no direction judges, and keeps within its bounds.
TEST(AdaptOdometryNoiseScale, GrowsOnDisagreementShrinksOnAgreementWithinItsBounds) {
  OdometryFusionConfig config;
  FusedPose disagreeing;
  disagreeing.mean_innovation = 100.0;  // clipped to 9
  disagreeing.innovation_directions = 1;
  EXPECT_NEAR(AdaptOdometryNoiseScale(1.0, disagreeing, config), 1.0 + config.noise_increase_rate * 8.0, 1e-12);
  FusedPose agreeing = disagreeing;
  agreeing.mean_innovation = 0.0;
  EXPECT_NEAR(AdaptOdometryNoiseScale(1.0, agreeing, config), 1.0 - config.noise_decrease_rate, 1e-12);
  FusedPose unjudged = disagreeing;
  unjudged.innovation_directions = 0;
  EXPECT_EQ(AdaptOdometryNoiseScale(1.0, unjudged, config), 1.0);
  EXPECT_EQ(AdaptOdometryNoiseScale(config.noise_scale_max, disagreeing, config), config.noise_scale_max);
}

TEST(TinySlamOdometryFusion, AlongAFeaturelessCorridorThePoseIsNeverWorseThanOdometry) {
  TinySlamConfig c;
  c.map.initial_size_m = 12;
  const CorridorErrors fused = DriveCorridor(c);
  // Along the corridor nothing in range constrains the scan: no worse than the odometry itself
  // (a 5 % over-report: 1 m after 20 m). Across it and in yaw the walls correct the odometry's drift.
  EXPECT_LE(fused.slam_along_m, fused.odometry_along_m + 0.05);
  EXPECT_GT(fused.odometry_across_m, 0.5);
  EXPECT_LT(fused.slam_across_m, 0.1);
  EXPECT_LT(fused.slam_yaw_rad, 0.02);
}

}  // namespace
}  // namespace ddslam::tinyslam
