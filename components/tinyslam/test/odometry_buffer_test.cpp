// Pairing scans with odometry at their stamps.
#include "tinyslam/odometry_buffer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ddslam::tinyslam {
namespace {

TEST(OdometryBuffer, InterpolatesInsideAndWaitsOutside) {
  OdometryBuffer b;
  EXPECT_FALSE(b.At(1.0).has_value());
  ASSERT_TRUE(b.Add(1.0, {0, 0, 0}));
  ASSERT_TRUE(b.Add(2.0, {1.0, 2.0, 0.5}));
  EXPECT_FALSE(b.Add(1.5, {9, 9, 9}));  // out of order: ignored
  const auto mid = b.At(1.25);
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR(mid->x_m, 0.25, 1e-12);
  EXPECT_NEAR(mid->y_m, 0.5, 1e-12);
  EXPECT_NEAR(mid->yaw_rad, 0.125, 1e-12);
  EXPECT_NEAR(b.At(2.0)->x_m, 1.0, 1e-12);
  EXPECT_FALSE(b.At(2.5).has_value());
  EXPECT_FALSE(b.At(0.5).has_value());
}

TEST(OdometryBuffer, YawTakesTheShortArcAcrossPi) {
  OdometryBuffer b;
  b.Add(0.0, {0, 0, M_PI - 0.1});
  b.Add(1.0, {0, 0, -M_PI + 0.1});
  EXPECT_NEAR(std::abs(b.At(0.5)->yaw_rad), M_PI, 1e-9);
}

}  // namespace
}  // namespace ddslam::tinyslam
