// The gyro's integral and bias, and the wheels + gyro heading fusion (Eq. G1).
#include "odometry/gyro.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "odometry/heading_fusion.hpp"

namespace ddslam::odometry {
namespace {

// Rate samples at `hz` from `from_s` to `to_s` of `rate(t)`.
template <typename Rate>
void FeedRates(GyroIntegrator& gyro, double from_s, double to_s, double hz, const Rate& rate) {
  for (double t = from_s; t <= to_s + 1e-9; t += 1.0 / hz) ASSERT_EQ(gyro.AddRate(t, rate(t)), "");
}

TEST(GyroIntegrator, IntegratesAConstantRateBetweenAnyTwoInstants) {
  GyroIntegrator gyro;
  FeedRates(gyro, 0.0, 2.0, 100, [](double) { return 0.5; });
  ASSERT_TRUE(gyro.TurnBetween(0.305, 1.7).has_value());
  EXPECT_NEAR(*gyro.TurnBetween(0.305, 1.7), 0.5 * 1.395, 1e-9);
}

TEST(GyroIntegrator, IntegratesARampByTrapezoids) {
  GyroIntegrator gyro;
  FeedRates(gyro, 0.0, 1.0, 50, [](double t) { return 2.0 * t; });  // turn = t^2
  EXPECT_NEAR(*gyro.TurnBetween(0.0, 1.0), 1.0, 1e-9);
  EXPECT_NEAR(*gyro.TurnBetween(0.25, 0.75), 0.75 * 0.75 - 0.25 * 0.25, 1e-3);
}

TEST(GyroIntegrator, RefusesWhatItsSamplesDoNotCover) {
  GyroConfig config;
  config.max_gap_s = 0.1;
  GyroIntegrator gyro(config);
  FeedRates(gyro, 1.0, 2.0, 100, [](double) { return 0.1; });
  FeedRates(gyro, 2.5, 3.0, 100, [](double) { return 0.1; });  // a 0.5 s gap
  EXPECT_FALSE(gyro.TurnBetween(0.5, 1.5)) << "before the first sample";
  EXPECT_FALSE(gyro.TurnBetween(1.5, 2.7)) << "across the gap";
  EXPECT_FALSE(gyro.TurnBetween(2.9, 3.2)) << "past the newest sample by more than max_gap_s";
  EXPECT_FALSE(gyro.TurnBetween(2.0, 1.0)) << "backwards";
  ASSERT_TRUE(gyro.TurnBetween(2.6, 3.05)) << "a little past the newest: held at its rate";
  EXPECT_NEAR(*gyro.TurnBetween(2.6, 3.05), 0.1 * 0.45, 1e-9);
}

TEST(GyroIntegrator, RefusesBadSamplesAndKeepsItsState) {
  GyroIntegrator gyro;
  ASSERT_EQ(gyro.AddRate(1.0, 0.2), "");
  EXPECT_NE(gyro.AddRate(1.0, 0.2), "");
  EXPECT_NE(gyro.AddRate(0.5, 0.2), "");
  EXPECT_NE(gyro.AddRate(1.1, std::nan("")), "");
  EXPECT_NE(gyro.AddRate(std::numeric_limits<double>::infinity(), 0.2), "");
  EXPECT_NE(gyro.AddYaw(1.2, 0.3), "") << "one stream is rates or orientations";
  ASSERT_EQ(gyro.AddRate(1.1, 0.2), "");
  EXPECT_NEAR(*gyro.TurnBetween(1.0, 1.1), 0.02, 1e-12);
}

TEST(GyroIntegrator, LearnsItsBiasWhileStillAndRemovesIt) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.005);
  GyroIntegrator gyro;
  const double bias = 0.012;
  // Still for 3 s, then turning at 0.4 rad/s for 5 s.
  FeedRates(gyro, 0.0, 8.0, 200, [&](double t) { return bias + (t > 3.0 ? 0.4 : 0.0) + noise(rng); });
  EXPECT_FALSE(gyro.bias_known());
  EXPECT_NEAR(*gyro.TurnBetween(3.0, 8.0), 2.0 + 5 * bias, 0.01) << "the raw integral before any still span";
  gyro.Still(0.0, 1.5);
  gyro.Still(1.5, 3.0);
  gyro.Still(1.0, 2.0);  // already counted: no change
  ASSERT_TRUE(gyro.bias_known());
  EXPECT_NEAR(gyro.bias_radps(), bias, 0.001);
  EXPECT_NEAR(*gyro.TurnBetween(3.0, 8.0), 2.0, 0.01);
}

TEST(GyroIntegrator, ForgetsOldStillSpansAsTheBiasDrifts) {
  GyroConfig config;
  config.bias_time_constant_s = 10;
  config.history_s = 1000;
  GyroIntegrator gyro(config);
  FeedRates(gyro, 0.0, 100.0, 50, [](double t) { return t < 50 ? 0.01 : 0.03; });
  gyro.Still(0.0, 10.0);
  EXPECT_NEAR(gyro.bias_radps(), 0.01, 1e-6);
  gyro.Still(90.0, 100.0);  // 80 s later: the old span weighs e^-9
  EXPECT_NEAR(gyro.bias_radps(), 0.03, 1e-4);
}

TEST(GyroIntegrator, TakesTheImusOrientationAcrossTheWrap) {
  GyroIntegrator gyro;
  for (int k = 0; k <= 100; ++k) {
    const double t = k * 0.01, yaw = 3.0 + 0.5 * t;  // through +pi to -pi
    ASSERT_EQ(gyro.AddYaw(t, std::remainder(yaw, 2 * M_PI)), "");
  }
  EXPECT_NEAR(*gyro.TurnBetween(0.1, 0.9), 0.4, 1e-9);
  EXPECT_NE(gyro.AddRate(1.5, 0.1), "");
}

TEST(GyroIntegrator, DropsOnlyWhatItsConsumerNoLongerNeeds) {
  GyroIntegrator gyro;
  FeedRates(gyro, 0.0, 30.0, 100, [](double) { return 0.1; });
  EXPECT_TRUE(gyro.TurnBetween(1.0, 2.0)) << "30 s kept (history_s 60)";
  gyro.DropBefore(10.0);
  EXPECT_FALSE(gyro.TurnBetween(5.0, 6.0));
  ASSERT_TRUE(gyro.TurnBetween(10.0, 11.0)) << "a sample at or before the stamp stays";
  EXPECT_NEAR(*gyro.TurnBetween(10.0, 11.0), 0.1, 1e-9);
}

// One wheel estimate: `pose` at `stamp_s`.
OdometryEstimate Wheels(double stamp_s, const grid::Pose2& pose) {
  OdometryEstimate e;
  e.stamp_s = stamp_s;
  e.pose = pose;
  return e;
}

TEST(HeadingFusion, LaysTheWheelsDistanceAlongTheGyrosTurn) {
  HeadingFusion fusion({});
  for (int k = 0; k <= 200; ++k) ASSERT_EQ(fusion.AddImu(k * 0.01, 0.0, 0.0), "");  // not turning
  // The wheels claim 0.1 rad of turn per 0.1 m (a slipping wheel): the gyro says straight.
  grid::Pose2 wheel_pose;
  std::vector<OdometryEstimate> out;
  for (int k = 0; k <= 10; ++k) {
    fusion.AddWheels(Wheels(0.1 * k, wheel_pose), 0.0);
    for (const auto& e : fusion.Ready(0.0)) out.push_back(e);
    wheel_pose = grid::Compose(wheel_pose, {0.1 * std::sin(0.1) / 0.1, 0.1 * (1 - std::cos(0.1)) / 0.1, 0.1});
  }
  ASSERT_EQ(out.size(), 11u);
  EXPECT_NEAR(out.back().pose.yaw_rad, 0.0, 1e-9);
  EXPECT_NEAR(out.back().pose.x_m, 10 * 0.1 * std::sin(0.1) / 0.1 / std::cos(0.05) * std::cos(0.0), 1e-3);
  EXPECT_NEAR(out.back().pose.y_m, 0.0, 1e-9);
  EXPECT_EQ(fusion.uncovered(), 0u);
}

TEST(HeadingFusion, TheGyroFarAheadOfTheWheelsStillCoversThem) {
  HeadingFusion fusion({});
  for (int k = 0; k <= 3000; ++k) ASSERT_EQ(fusion.AddImu(k * 0.01, 0.05, 0.0), "");  // 30 s of gyro first
  std::vector<OdometryEstimate> out;
  for (int k = 0; k <= 250; ++k) {  // then the wheels' 25 s, straight
    fusion.AddWheels(Wheels(0.1 * k, {0.01 * k, 0, 0}), 0.0);
    for (const auto& e : fusion.Ready(0.0)) out.push_back(e);
  }
  ASSERT_EQ(out.size(), 251u);
  EXPECT_EQ(fusion.uncovered(), 0u);
  EXPECT_NEAR(out.back().pose.yaw_rad, 0.05 * 25, 1e-9);
}

TEST(HeadingFusion, BendsAStraightWheelStepByTheGyrosTurn) {
  HeadingFusion fusion({});
  for (int k = 0; k <= 100; ++k) ASSERT_EQ(fusion.AddImu(k * 0.01, 0.2, 0.0), "");
  fusion.AddWheels(Wheels(0.0, {}), 0.0);
  fusion.AddWheels(Wheels(1.0, {1.0, 0.0, 0.0}), 0.0);
  const auto out = fusion.Ready(0.0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[1].pose.yaw_rad, 0.2, 1e-9);
  EXPECT_NEAR(std::atan2(out[1].pose.y_m, out[1].pose.x_m), 0.1, 1e-9) << "the chord at half the turn";
  EXPECT_NEAR(std::hypot(out[1].pose.x_m, out[1].pose.y_m), 1.0, 1e-9);
  EXPECT_NEAR(out[1].angular_radps, 0.2, 1e-9);
}

TEST(HeadingFusion, WaitsForTheGyroAndNoLongerThanMaxWait) {
  HeadingFusionConfig config;
  config.max_wait_s = 0.25;  // of the clock Ready is given (here: "wall" seconds 100 .. 101)
  HeadingFusion fusion(config);
  ASSERT_EQ(fusion.AddImu(0.0, 0.0, 0.0), "");
  fusion.AddWheels(Wheels(0.0, {}), 100.0);
  EXPECT_EQ(fusion.Ready(100.0).size(), 1u);
  fusion.AddWheels(Wheels(0.1, {0.1, 0, 0}), 100.0);
  EXPECT_TRUE(fusion.Ready(100.2).empty()) << "the gyro has not reached 0.1 s, and 0.2 s is under max_wait_s";
  ASSERT_EQ(fusion.AddImu(0.1, 0.0, 0.0), "");
  EXPECT_EQ(fusion.Ready(100.2).size(), 1u);
  // The IMU goes silent: each estimate waits 0.25 s of the clock, then goes out on the wheels' turn.
  fusion.AddWheels(Wheels(0.2, {0.2, 0, 0.02}), 100.3);
  fusion.AddWheels(Wheels(0.3, {0.3, 0, 0.03}), 100.4);
  fusion.AddWheels(Wheels(0.4, {0.4, 0, 0.04}), 100.5);
  EXPECT_TRUE(fusion.Ready(100.5).empty());
  const auto out = fusion.Ready(100.6);
  ASSERT_EQ(out.size(), 1u) << "only 0.2 s has waited 0.25 s";
  EXPECT_EQ(fusion.uncovered(), 0u) << "0.1 -> 0.2 s ends max_gap_s past the gyro's last sample: held at its rate";
  EXPECT_NEAR(out[0].pose.yaw_rad, 0.0, 1e-12) << "the gyro's turn, not the wheels' 0.02 rad";
  EXPECT_EQ(fusion.waiting(), 2u);
  const auto rest = fusion.Flush();
  ASSERT_EQ(rest.size(), 2u);
  EXPECT_EQ(fusion.uncovered(), 2u) << "beyond the gyro's reach the wheels' own turn stands";
  EXPECT_NEAR(rest.back().pose.yaw_rad, 0.02, 1e-12) << "0.2 -> 0.4 s: the wheels' 0.02 rad on top";
}

TEST(HeadingFusion, LearnsTheBiasWhileTheWheelsStandStill) {
  const double bias = 0.015;
  HeadingFusion fusion({});
  for (int k = 0; k <= 1000; ++k) ASSERT_EQ(fusion.AddImu(k * 0.01, bias, 0.0), "");
  std::vector<OdometryEstimate> out;
  for (int k = 0; k <= 100; ++k) {  // 4 s still, then straight ahead at 0.2 m/s
    const double t = 0.1 * k;
    fusion.AddWheels(Wheels(t, {t > 4 ? 0.2 * (t - 4) : 0.0, 0, 0}), 0.0);
    for (const auto& e : fusion.Ready(0.0)) out.push_back(e);
  }
  ASSERT_EQ(out.size(), 101u);
  EXPECT_NEAR(fusion.gyro().bias_radps(), bias, 1e-9);
  EXPECT_NEAR(out[40].pose.yaw_rad, 0.0, 1e-12) << "no turn while still";
  EXPECT_NEAR(out.back().pose.yaw_rad, 0.0, 1e-9) << "the bias removed while moving";
}

}  // namespace
}  // namespace ddslam::odometry
