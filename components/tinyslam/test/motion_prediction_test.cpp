// The constant-velocity prediction (Eq. 5) and the odometry prior.
#include "tinyslam/motion_prediction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tinyslam/odometry_fusion.hpp"

namespace ddslam::tinyslam {
namespace {

TEST(ConstantVelocity, UnknownUntilTwoPosesThenTheirTwistTimesTheInterval) {
  MotionConfig config;
  ConstantVelocity cv(config);
  EXPECT_EQ(cv.Predict(0.0).covariance, Eigen::Matrix3d::Identity());
  cv.Add(0.0, {1.0, 2.0, 0.0});
  EXPECT_EQ(cv.Predict(0.1).covariance, Eigen::Matrix3d::Identity());
  EXPECT_FALSE(cv.MotionOver(0.1));
  cv.Add(0.1, {1.05, 2.0, 0.0});  // 0.5 m/s forward
  const MotionPrior prior = cv.Predict(0.3);
  EXPECT_NE(prior.source, MotionSource::kOdometry);
  EXPECT_EQ(prior.source, MotionSource::kScans);
  EXPECT_TRUE(prior.known);
  EXPECT_EQ(cv.Predict(5.0).source, MotionSource::kScans);  // unknown after a gap, but still the scans' own search
  EXPECT_FALSE(cv.Predict(5.0).known);
  // 0.2 s of that velocity.
  EXPECT_NEAR(prior.step.x_m, 0.1, 1e-9);
  EXPECT_NEAR(prior.step.y_m, 0.0, 1e-9);
  EXPECT_NEAR(prior.step.yaw_rad, 0.0, 1e-9);
  const double sigma_xy = config.xy_sigma_min_m + 0.5 * config.accel_sigma_mps2 * 0.04;
  EXPECT_NEAR(prior.covariance(0, 0), sigma_xy * sigma_xy, 1e-12);
  const double sigma_yaw = config.yaw_sigma_min_rad + 0.5 * config.angular_accel_sigma_radps2 * 0.04;
  EXPECT_NEAR(prior.covariance(2, 2), sigma_yaw * sigma_yaw, 1e-12);
  ASSERT_TRUE(cv.MotionOver(0.1));
  EXPECT_NEAR(cv.MotionOver(0.1)->x_m, 0.05, 1e-9);
}

TEST(WithGyroTurn, KeepsTheArcLengthAndTakesTheGyrosTurn) {
  MotionConfig config;
  ConstantVelocity cv(config);
  cv.Add(0.0, {0.0, 0.0, 0.0});
  cv.Add(0.2, {0.1, 0.0, 0.0});  // straight at 0.5 m/s
  odometry::GyroIntegrator gyro;
  for (int k = 0; k <= 50; ++k) ASSERT_EQ(gyro.AddRate(k * 0.01, 1.0), "");  // turning at 1 rad/s
  const MotionPrior prior = cv.Predict(0.4);
  const MotionPrior turned = WithGyroTurn(prior, gyro, 0.2, 0.4, config);
  EXPECT_NEAR(turned.step.yaw_rad, 0.2, 1e-9);
  EXPECT_NEAR(std::hypot(turned.step.x_m, turned.step.y_m), 0.1, 1e-9);
  EXPECT_NEAR(std::atan2(turned.step.y_m, turned.step.x_m), 0.1, 1e-9) << "the chord at half the turn";
  EXPECT_NEAR(turned.covariance(2, 2), config.gyro_yaw_sigma_rad * config.gyro_yaw_sigma_rad, 1e-15);
  EXPECT_EQ(turned.covariance(0, 0), prior.covariance(0, 0));
  EXPECT_TRUE(turned.known);
  // Where the gyro does not reach, or the velocity is unknown, the prior stands as it was.
  EXPECT_EQ(WithGyroTurn(cv.Predict(0.9), gyro, 0.2, 0.9, config).step.yaw_rad, cv.Predict(0.9).step.yaw_rad);
  EXPECT_FALSE(WithGyroTurn(MotionPrior::Unknown(MotionSource::kScans), gyro, 0.2, 0.4, config).known);
}

TEST(ConstantVelocity, TellsWhenItsTwoNewestPosesStoodStill) {
  ConstantVelocity cv(MotionConfig{});
  cv.Add(0.0, {1.0, 1.0, 0.5});
  EXPECT_FALSE(cv.StoodStill());
  cv.Add(0.2, {1.001, 1.0, 0.5005});
  EXPECT_TRUE(cv.StoodStill());
  cv.Add(0.4, {1.02, 1.0, 0.5005});
  EXPECT_FALSE(cv.StoodStill());
  EXPECT_DOUBLE_EQ(*cv.newest_stamp_s(), 0.4);
}

TEST(ConstantVelocity, ATurningRobotKeepsTurningInItsOwnFrame) {
  // On a circle the body-frame step per interval is the same: the prediction continues the arc.
  const double radius_m = 2.0, rate_radps = 0.5, dt_s = 0.1;
  const auto on_circle = [&](double t) {
    const double a = rate_radps * t;
    return grid::Pose2{radius_m * std::sin(a), radius_m * (1 - std::cos(a)), a};
  };
  ConstantVelocity cv(MotionConfig{});
  for (int k = 0; k < 4; ++k) cv.Add(k * dt_s, on_circle(k * dt_s));
  const grid::Pose2 predicted = grid::Compose(on_circle(3 * dt_s), cv.Predict(4 * dt_s).step);
  const grid::Pose2 truth = on_circle(4 * dt_s);
  EXPECT_NEAR(predicted.x_m, truth.x_m, 1e-9);
  EXPECT_NEAR(predicted.y_m, truth.y_m, 1e-9);
  EXPECT_NEAR(predicted.yaw_rad, truth.yaw_rad, 1e-9);
}

TEST(ConstantVelocity, AGapOrAStepBackLeavesTheMotionUnknown) {
  MotionConfig config;
  config.max_gap_s = 0.5;
  ConstantVelocity cv(config);
  cv.Add(0.0, {});
  cv.Add(0.1, {0.1, 0, 0});
  EXPECT_NE(cv.Predict(0.2).covariance, Eigen::Matrix3d::Identity());
  EXPECT_EQ(cv.Predict(0.7).covariance, Eigen::Matrix3d::Identity());  // 0.6 s since the last pose
  cv.Add(0.05, {0.2, 0, 0});                                           // stamps went back: a new stream
  EXPECT_EQ(cv.Predict(0.1).covariance, Eigen::Matrix3d::Identity());
  cv.Add(0.15, {0.3, 0, 0});
  EXPECT_NEAR(cv.Predict(0.25).step.x_m, 0.1, 1e-9);
  cv.Clear();
  EXPECT_EQ(cv.Predict(0.25).covariance, Eigen::Matrix3d::Identity());
}

TEST(ConstantVelocity, TheVelocityIsMeasuredOverTheWindowAndMovesWithACorrection) {
  MotionConfig config;
  config.velocity_window_s = 0.2;
  ConstantVelocity cv(config);
  // A noisy middle pose: over the 0.2 s window it cancels out.
  cv.Add(0.0, {0.0, 0, 0});
  cv.Add(0.1, {0.13, 0, 0});
  cv.Add(0.2, {0.2, 0, 0});
  EXPECT_NEAR(cv.Predict(0.3).step.x_m, 0.1, 1e-9);
  // A loop closure moved the map frame: the relative motion, and so the prediction, is unchanged.
  cv.Transform({5.0, -1.0, 1.0});
  EXPECT_NEAR(cv.Predict(0.3).step.x_m, 0.1, 1e-9);
  EXPECT_NEAR(cv.Predict(0.3).step.y_m, 0.0, 1e-9);
}

TEST(OdometryPrior, IsEq2TimesTheLearnedScale) {
  OdometryFusionConfig config;
  const grid::Pose2 step{0.3, 0.0, 0.1};
  const MotionPrior prior = OdometryPrior(config, step, 4.0);
  EXPECT_EQ(prior.source, MotionSource::kOdometry);
  EXPECT_TRUE(prior.known);
  EXPECT_TRUE(prior.covariance.isApprox(4.0 * OdometryStepCovariance(config, step)));
  EXPECT_DOUBLE_EQ(prior.step.x_m, 0.3);
}

}  // namespace
}  // namespace ddslam::tinyslam
