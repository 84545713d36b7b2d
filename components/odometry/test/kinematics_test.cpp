// Odometry kinematics against closed-form answers.
#include "odometry/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ddslam::odometry {
namespace {

TEST(IntegrateVelocity, StraightLineAlongTheHeading) {
  const auto p = IntegrateVelocity({1, 2, M_PI / 2}, 0.5, 0.0, 4.0);
  EXPECT_NEAR(p.x_m, 1.0, 1e-12);
  EXPECT_NEAR(p.y_m, 4.0, 1e-12);
  EXPECT_NEAR(p.yaw_rad, M_PI / 2, 1e-12);
}

TEST(IntegrateVelocity, PureRotationStaysInPlace) {
  const auto p = IntegrateVelocity({1, 2, 0}, 0.0, 0.5, 2.0);
  EXPECT_NEAR(p.x_m, 1.0, 1e-12);
  EXPECT_NEAR(p.y_m, 2.0, 1e-12);
  EXPECT_NEAR(p.yaw_rad, 1.0, 1e-12);
}

TEST(IntegrateVelocity, QuarterCircleEndsOnTheCircle) {
  // Radius 2 m left turn from the origin heading +x: after a quarter turn, at (2, 2) heading +y.
  const double w = M_PI / 2 / 3.0;  // a quarter turn in 3 s
  const auto p = IntegrateVelocity({0, 0, 0}, 2.0 * w, w, 3.0);
  EXPECT_NEAR(p.x_m, 2.0, 1e-12);
  EXPECT_NEAR(p.y_m, 2.0, 1e-12);
  EXPECT_NEAR(p.yaw_rad, M_PI / 2, 1e-12);
  // Many small steps of the same arc agree with one exact step.
  grid::Pose2 q;
  for (int i = 0; i < 300; ++i) q = IntegrateVelocity(q, 2.0 * w, w, 0.01);
  EXPECT_NEAR(q.x_m, 2.0, 1e-9);
  EXPECT_NEAR(q.y_m, 2.0, 1e-9);
}

TEST(WheelOdometry, StraightAndInPlaceTurn) {
  DiffDriveConfig c;
  c.ticks_per_turn = 1000;
  c.wheel_radius_m = 0.1;
  c.axle_length_m = 0.5;
  WheelOdometry odom(c);
  odom.Update(0, 0);
  auto p = odom.Update(1000, 1000);  // one wheel turn each: 2 pi 0.1 m straight
  EXPECT_NEAR(p.x_m, 2 * M_PI * 0.1, 1e-12);
  EXPECT_NEAR(p.y_m, 0.0, 1e-12);
  // Opposite wheel motion turns in place by (dr - dl) / axle.
  p = odom.Update(1000 - 250, 1000 + 250);
  EXPECT_NEAR(p.x_m, 2 * M_PI * 0.1, 1e-12);
  EXPECT_NEAR(p.yaw_rad, 2 * (2 * M_PI * 0.1 * 0.25) / 0.5, 1e-12);
}

TEST(WheelOdometry, CountersWrapAround) {
  EXPECT_EQ(WheelOdometry::TickDelta(65530, 4, 16), 10);
  EXPECT_EQ(WheelOdometry::TickDelta(4, 65530, 16), -10);
  EXPECT_EQ(WheelOdometry::TickDelta(4294967290LL, 5, 32), 11);
  DiffDriveConfig c;
  c.counter_bits = 16;
  c.ticks_per_turn = 1000;
  c.wheel_radius_m = 0.1;
  WheelOdometry odom(c);
  odom.Update(65000, 65000);
  const auto p = odom.Update(464, 464);  // 1000 ticks forward across the wrap
  EXPECT_NEAR(p.x_m, 2 * M_PI * 0.1, 1e-12);
}

TEST(WheelOdometry, WheelAnglesFollowTheArcOfTheirDifference) {
  DiffDriveConfig c;
  c.wheel_radius_m = 0.05;
  c.axle_length_m = 0.16;
  WheelOdometry odom(c);
  odom.UpdateAngles(10.0, -3.0);  // the reference: any starting angles
  // Left wheel 2 rad, right wheel 4 rad: travels 0.1 m and 0.2 m, an arc of radius
  // R = axle / 2 (dr + dl) / (dr - dl) = 0.24 m turning (dr - dl) / axle = 0.625 rad.
  const auto p = odom.UpdateAngles(12.0, 1.0);
  const double turn = 0.1 / 0.16, radius = 0.08 * 0.3 / 0.1;
  EXPECT_NEAR(p.yaw_rad, turn, 1e-12);
  EXPECT_NEAR(p.x_m, radius * std::sin(turn), 1e-12);
  EXPECT_NEAR(p.y_m, radius * (1 - std::cos(turn)), 1e-12);
  EXPECT_NEAR(odom.last_distance_m(), 0.15, 1e-12);
  EXPECT_NEAR(odom.last_turn_rad(), turn, 1e-12);
}

}  // namespace
}  // namespace ddslam::odometry
