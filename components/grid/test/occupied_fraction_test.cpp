// The dynamic occupancy estimator: the part of the hit cell beyond the normal to the beam.
#include "grid/occupied_fraction.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ddslam::grid {
namespace {

constexpr double kSize = 1.0;
const Point2 kMin{0, 0};

TEST(OccupiedFraction, AxisAlignedBeams) {
  EXPECT_NEAR(OccupiedFractionBeyondNormal(kMin, kSize, {0.5, 0.5}, 0.0), 0.5, 1e-12);  // centre
  EXPECT_NEAR(OccupiedFractionBeyondNormal(kMin, kSize, {0.0, 0.5}, 0.0), 1.0, 1e-12);  // near edge
  EXPECT_NEAR(OccupiedFractionBeyondNormal(kMin, kSize, {1.0, 0.5}, 0.0), 0.0, 1e-12);  // far edge
  EXPECT_NEAR(OccupiedFractionBeyondNormal(kMin, kSize, {0.25, 0.9}, 0.0), 0.75, 1e-12);
  EXPECT_NEAR(OccupiedFractionBeyondNormal(kMin, kSize, {0.25, 0.9}, M_PI), 0.25, 1e-12);  // from the other side
  EXPECT_NEAR(OccupiedFractionBeyondNormal(kMin, kSize, {0.3, 0.2}, M_PI / 2), 0.8, 1e-12);
}

TEST(OccupiedFraction, DiagonalBeams) {
  // 45 degrees through the centre halves the cell; through the near corner leaves it all occupied.
  EXPECT_NEAR(OccupiedFractionBeyondNormal(kMin, kSize, {0.5, 0.5}, M_PI / 4), 0.5, 1e-12);
  EXPECT_NEAR(OccupiedFractionBeyondNormal(kMin, kSize, {0.0, 0.0}, M_PI / 4), 1.0, 1e-12);
  // Normal line x + y = 0.5: the triangle below it (area 1/8) is in front, 7/8 beyond.
  EXPECT_NEAR(OccupiedFractionBeyondNormal(kMin, kSize, {0.25, 0.25}, M_PI / 4), 0.875, 1e-12);
  // Scale invariance.
  EXPECT_NEAR(OccupiedFractionBeyondNormal({2.0, 2.0}, 0.1, {2.025, 2.025}, M_PI / 4), 0.875, 1e-9);
}

}  // namespace
}  // namespace ddslam::grid
