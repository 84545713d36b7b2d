// The odometry front end's state: stamp order, velocity integration over intervals, wheel input.
#include "odometry/odometry_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ddslam::odometry {
namespace {

TEST(OdometryEstimator, PassthroughKeepsThePoseAndRejectsStampsThatGoBack) {
  OdometryEstimator e(OdometryInput::kPassthrough, {}, true);
  const auto a = e.AddOdometry(1.0, {1, 2, 0.5}, 0.3, 0.1);
  ASSERT_TRUE(a.problem.empty());
  EXPECT_DOUBLE_EQ(a.pose.x_m, 1);
  EXPECT_DOUBLE_EQ(a.pose.yaw_rad, 0.5);
  EXPECT_DOUBLE_EQ(a.linear_mps, 0.3);
  EXPECT_EQ(e.AddOdometry(1.0, {2, 2, 0}, 0, 0).problem, "stamp not after the previous one");
  EXPECT_EQ(e.AddOdometry(0.5, {2, 2, 0}, 0, 0).problem, "stamp not after the previous one");
  EXPECT_FALSE(e.AddOdometry(NAN, {2, 2, 0}, 0, 0).problem.empty());
  EXPECT_TRUE(e.AddOdometry(1.5, {2, 2, 0}, 0, 0).problem.empty());
  EXPECT_FALSE(e.AddWheelPositions(2.0, 0, 0).problem.empty());
}

TEST(OdometryEstimator, VelocityHoldsEachTwistUntilTheNextMessage) {
  OdometryEstimator e(OdometryInput::kVelocity, {}, true);
  EXPECT_DOUBLE_EQ(e.AddOdometry(0.0, {9, 9, 9}, 1.0, 0.0).pose.x_m, 0.0);  // the upstream pose is ignored
  // 1 m/s for 2 s, then a quarter turn on the spot at pi/4 rad/s for 2 s.
  const auto straight = e.AddOdometry(2.0, {}, 0.0, M_PI / 4);
  EXPECT_NEAR(straight.pose.x_m, 2.0, 1e-12);
  EXPECT_NEAR(straight.pose.y_m, 0.0, 1e-12);
  const auto turned = e.AddOdometry(4.0, {}, 0.0, 0.0);
  EXPECT_NEAR(turned.pose.x_m, 2.0, 1e-12);
  EXPECT_NEAR(turned.pose.yaw_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(e.AddOdometry(5.0, {}, INFINITY, 0).problem, "the twist is not finite");
  // A dropped message changes nothing: the next interval still uses the last good twist (0, 0).
  EXPECT_NEAR(e.AddOdometry(6.0, {}, 0, 0).pose.x_m, 2.0, 1e-12);
}

TEST(OdometryEstimator, WheelTicksGiveThePoseAndTheIntervalsMeanTwist) {
  DiffDriveConfig wheels;
  wheels.ticks_per_turn = 1000;
  wheels.wheel_radius_m = 0.5 / M_PI;  // one turn = 1 m of travel
  wheels.axle_length_m = 0.5;
  OdometryEstimator e(OdometryInput::kWheelTicks, wheels, true);
  const auto first = e.AddWheelPositions(10.0, 100, 100);
  ASSERT_TRUE(first.problem.empty());
  EXPECT_DOUBLE_EQ(first.linear_mps, 0.0);
  const auto second = e.AddWheelPositions(12.0, 600, 600);  // both wheels 0.5 m in 2 s
  ASSERT_TRUE(second.problem.empty());
  EXPECT_NEAR(second.pose.x_m, 0.5, 1e-12);
  EXPECT_NEAR(second.linear_mps, 0.25, 1e-12);
  EXPECT_NEAR(second.angular_radps, 0.0, 1e-12);
  EXPECT_EQ(e.AddWheelPositions(13.0, 1.5, 2).problem,
            "wheel positions are not whole tick counts (position_unit: ticks)");
  EXPECT_EQ(e.AddWheelPositions(12.0, 700, 700).problem, "stamp not after the previous one");
  EXPECT_FALSE(e.AddOdometry(14.0, {}, 0, 0).problem.empty());
}

TEST(OdometryEstimator, WheelAnglesInRadians) {
  DiffDriveConfig wheels;
  wheels.wheel_radius_m = 0.1;
  wheels.axle_length_m = 0.2;
  OdometryEstimator e(OdometryInput::kWheelTicks, wheels, false);
  ASSERT_TRUE(e.AddWheelPositions(0.0, 0.25, 0.25).problem.empty());
  // Right wheel forward 1 rad, left back 1 rad: a turn on the spot of 2 * 0.1 / 0.2 = 1 rad.
  const auto turn = e.AddWheelPositions(1.0, -0.75, 1.25);
  ASSERT_TRUE(turn.problem.empty());
  EXPECT_NEAR(turn.pose.yaw_rad, 1.0, 1e-12);
  EXPECT_NEAR(turn.angular_radps, 1.0, 1e-12);
  EXPECT_NEAR(std::hypot(turn.pose.x_m, turn.pose.y_m), 0.0, 1e-12);
}

}  // namespace
}  // namespace ddslam::odometry
