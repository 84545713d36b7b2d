// REP 117 mapping, crop, downsampling and clipping of lidar_ingest.
#include "lidar_ingest/scan_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ddslam::lidar_ingest {
namespace {

PlanarScan Five() {
  PlanarScan s;
  s.angle_min_rad = -1.0;
  s.angle_increment_rad = 0.5;
  s.range_min_m = 0.1;
  s.range_max_m = 10.0;
  s.ranges_m = {0.05f, 1.0f, std::nanf(""), 12.0f, 5.0f};
  s.intensities = {1, 2, 3, 4, 5};
  return s;
}

TEST(ScanFilter, Rep117SpecialValues) {
  const PlanarScan out = FilterScan(Five(), {});
  ASSERT_EQ(out.ranges_m.size(), 5u);
  EXPECT_TRUE(std::isinf(out.ranges_m[0]) && out.ranges_m[0] < 0);  // too close
  EXPECT_FLOAT_EQ(out.ranges_m[1], 1.0f);
  EXPECT_TRUE(std::isnan(out.ranges_m[2]));
  EXPECT_TRUE(std::isinf(out.ranges_m[3]) && out.ranges_m[3] > 0);  // beyond range_max
  EXPECT_DOUBLE_EQ(out.angle_max_rad(), 1.0);
}

TEST(ScanFilter, CropDownsampleAndClip) {
  ScanFilterConfig c;
  c.crop_angle_min_rad = -0.6;
  c.crop_angle_max_rad = 1.0;
  c.clip_max_range_m = 4.0;
  PlanarScan out = FilterScan(Five(), c);
  ASSERT_EQ(out.ranges_m.size(), 4u);
  EXPECT_DOUBLE_EQ(out.angle_min_rad, -0.5);
  EXPECT_TRUE(std::isinf(out.ranges_m.back()));  // 5 m beyond the 4 m clip
  EXPECT_DOUBLE_EQ(out.range_max_m, 4.0);
  EXPECT_EQ(out.intensities.size(), 4u);
  c = {};
  c.downsample = 2;
  out = FilterScan(Five(), c);
  ASSERT_EQ(out.ranges_m.size(), 3u);
  EXPECT_DOUBLE_EQ(out.angle_increment_rad, 1.0);
  EXPECT_FLOAT_EQ(out.intensities[2], 5.0f);
  c = {};
  c.crop_angle_min_rad = 2.0;
  EXPECT_TRUE(FilterScan(Five(), c).ranges_m.empty());
}

// `n` beams from `angle_min` by `increment`, range 1 + i / 200 m at beam i (all inside range_max).
PlanarScan Turn(size_t n, double angle_min, double increment) {
  PlanarScan s;
  s.angle_min_rad = angle_min;
  s.angle_increment_rad = increment;
  s.range_min_m = 0.12;
  s.range_max_m = 3.5;
  for (size_t i = 0; i < n; ++i) s.ranges_m.push_back(1.0f + static_cast<float>(i) / 200.0f);
  return s;
}

// The declared crop: just beyond +-pi, i.e. every direction.
ScanFilterConfig Defaults() {
  ScanFilterConfig c;
  c.crop_angle_min_rad = -3.15;
  c.crop_angle_max_rad = 3.15;
  return c;
}

TEST(ScanFilter, TheDefaultsKeepAFullTurnWhateverItsStartAndDirection) {
  const double one_deg = M_PI / 180;
  for (const auto& [start, increment] : {std::pair{0.0, one_deg},       // TurtleBot3 LDS-01: 0 .. 2 pi
                                         std::pair{-M_PI, one_deg},     // -pi .. pi
                                         std::pair{M_PI, -one_deg}}) {  // +pi down to -pi (simulators)
    const PlanarScan out = FilterScan(Turn(360, start, increment), Defaults());
    ASSERT_EQ(out.ranges_m.size(), 360u) << start;
    EXPECT_DOUBLE_EQ(out.angle_min_rad, start);
    EXPECT_DOUBLE_EQ(out.angle_increment_rad, increment);
    EXPECT_FLOAT_EQ(out.ranges_m[17], 1.085f);
  }
}

TEST(ScanFilter, ACropIsAboutWhereTheBeamsPointAcrossTheStartOfAFullTurn) {
  // The front half of a TurtleBot3 scan (0 .. 2 pi) is beams 270..359 then 0..90: one scan from -90 deg.
  ScanFilterConfig c;
  c.crop_angle_min_rad = -M_PI / 2 - 1e-9;
  c.crop_angle_max_rad = M_PI / 2 + 1e-9;
  const PlanarScan in = Turn(360, 0.0, M_PI / 180);
  const PlanarScan out = FilterScan(in, c);
  ASSERT_EQ(out.ranges_m.size(), 181u);
  EXPECT_NEAR(out.angle_min_rad, -M_PI / 2, 1e-9);
  for (size_t k = 0; k < out.ranges_m.size(); ++k) {
    // Output beam k points where input beam (270 + k) mod 360 did, with that beam's range.
    const size_t i = (270 + k) % 360;
    EXPECT_NEAR(grid::WrapAngle(out.angle_min_rad + out.angle_increment_rad * static_cast<double>(k)),
                grid::WrapAngle(in.angle_min_rad + in.angle_increment_rad * static_cast<double>(i)), 1e-9)
        << k;
    EXPECT_FLOAT_EQ(out.ranges_m[k], in.ranges_m[i]) << k;
  }
  // The same window on a scan that stops short of a turn does not wrap: only the beams up to +90 deg.
  const PlanarScan half = FilterScan(Turn(300, 0.0, M_PI / 180), c);
  ASSERT_EQ(half.ranges_m.size(), 91u);
  EXPECT_DOUBLE_EQ(half.angle_min_rad, 0.0);
}

TEST(ScanFilter, ZerosBelowRangeMinAreNeverObstacles) {
  PlanarScan s = Turn(360, 0.0, M_PI / 180);
  s.ranges_m[5] = 0.0f;  // the LDS-01's "no reading"
  const PlanarScan out = FilterScan(s, Defaults());
  EXPECT_TRUE(std::isinf(out.ranges_m[5]) && out.ranges_m[5] < 0);
  for (const auto& end : grid::UsableReturns(out)) EXPECT_GE(end.range_m, 0.12);
  EXPECT_EQ(grid::UsableReturns(out).size(), 359u);
}

}  // namespace
}  // namespace ddslam::lidar_ingest
