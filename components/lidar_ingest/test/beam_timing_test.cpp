// A driver's beam timing rewritten into the ROS convention: every range keeps its direction, the
// stamp becomes the first measured beam's, time runs with the index.
#include "lidar_ingest/beam_timing.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ddslam::lidar_ingest {
namespace {

// Four beams at 0, 90, 180, 270 degrees as the LDS-01's ROS 2 driver would publish them: stamped
// when the turn was read, filled backwards, with a time increment unrelated to the turn.
grid::LaserScan AsTheDriverPublishesIt() {
  grid::LaserScan scan;
  scan.stamp_s = 100.0;
  scan.angle_min_rad = 0.0;
  scan.angle_increment_rad = M_PI / 2;
  scan.range_min_m = 0.1;
  scan.range_max_m = 3.5;
  scan.time_increment_s = 2.99e-5;
  scan.ranges_m = {1.0f, 2.0f, 3.0f, 0.5f};
  scan.intensities = {10, 20, 30, 40};
  return scan;
}

// The direction of each range, by range.
double DirectionOf(const grid::LaserScan& scan, float range) {
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (scan.ranges_m[i] == range) return std::remainder(scan.angle_min_rad + i * scan.angle_increment_rad, 2 * M_PI);
  }
  return NAN;
}

TEST(RetimeScan, TheLds01DriversScanIsRewrittenIntoTheRosConvention) {
  const grid::LaserScan in = AsTheDriverPublishesIt();
  BeamTimingConfig lds01;
  lds01.sweep_s = 0.3;
  lds01.reverse_chronological = true;
  lds01.stamped_at_last_beam = true;
  const grid::LaserScan out = RetimeScan(in, lds01);
  // Measured first is the array's last beam (0.5 m at 270 deg), 0.3 s before the stamp.
  ASSERT_EQ(out.ranges_m.size(), 4u);
  EXPECT_EQ(out.ranges_m.front(), 0.5f);
  EXPECT_EQ(out.intensities.front(), 40.0f);
  EXPECT_NEAR(out.stamp_s, 99.7, 1e-12);
  EXPECT_NEAR(out.time_increment_s, 0.1, 1e-12);
  EXPECT_NEAR(out.angle_increment_rad, -M_PI / 2, 1e-12);
  for (float range : in.ranges_m) EXPECT_NEAR(DirectionOf(out, range), DirectionOf(in, range), 1e-9) << range;
  EXPECT_EQ(grid::CheckScanGeometry(out), "");
}

TEST(RetimeScan, EachPartAppliesAloneAndNothingChangesByDefault) {
  const grid::LaserScan in = AsTheDriverPublishesIt();
  const grid::LaserScan same = RetimeScan(in, {});
  EXPECT_EQ(same.ranges_m, in.ranges_m);
  EXPECT_EQ(same.stamp_s, in.stamp_s);
  EXPECT_EQ(same.time_increment_s, in.time_increment_s);

  BeamTimingConfig sweep_only;
  sweep_only.sweep_s = 0.3;
  const grid::LaserScan timed = RetimeScan(in, sweep_only);
  EXPECT_EQ(timed.ranges_m, in.ranges_m);
  EXPECT_EQ(timed.stamp_s, in.stamp_s);
  EXPECT_NEAR(timed.time_increment_s, 0.1, 1e-12);

  BeamTimingConfig end_stamp;
  end_stamp.stamped_at_last_beam = true;  // the declared increment is taken as true
  EXPECT_NEAR(RetimeScan(in, end_stamp).stamp_s, 100.0 - 3 * 2.99e-5, 1e-12);
}

}  // namespace
}  // namespace ddslam::lidar_ingest
