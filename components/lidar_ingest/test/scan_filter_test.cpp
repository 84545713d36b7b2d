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

}  // namespace
}  // namespace ddslam::lidar_ingest
