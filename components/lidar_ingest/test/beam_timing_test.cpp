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

// A whole turn as that driver declares it: 360 beams of one degree from 0, range_max 3.5 m.
grid::LaserScan ATurnAsTheDriverDeclaresIt() {
  grid::LaserScan scan = AsTheDriverPublishesIt();
  scan.angle_increment_rad = 2 * M_PI / 360;
  scan.ranges_m.assign(360, 1.0f);
  scan.intensities.clear();
  return scan;
}

TEST(DeclaredAsTheLds01Ros2Driver, TheDriversDeclarationIsRecognisedAndNoOtherIs) {
  const grid::LaserScan turn = ATurnAsTheDriverDeclaresIt();
  EXPECT_TRUE(DeclaredAsTheLds01Ros2Driver(turn, 0.0));
  EXPECT_FALSE(DeclaredAsTheLds01Ros2Driver(turn, 0.2)) << "a driver that tells its turn";
  grid::LaserScan honest = turn;
  honest.time_increment_s = 0.2 / 360;  // a true 0.2 s turn
  EXPECT_FALSE(DeclaredAsTheLds01Ros2Driver(honest, 0.0));
  grid::LaserScan untimed = turn;
  untimed.time_increment_s = 0.0;  // no timing claimed at all
  EXPECT_FALSE(DeclaredAsTheLds01Ros2Driver(untimed, 0.0));
  grid::LaserScan other_range = turn;
  other_range.range_max_m = 12.0;  // the LDS-02 / LD08 driver
  EXPECT_FALSE(DeclaredAsTheLds01Ros2Driver(other_range, 0.0));
  grid::LaserScan from_minus_pi = turn;
  from_minus_pi.angle_min_rad = -M_PI;
  EXPECT_FALSE(DeclaredAsTheLds01Ros2Driver(from_minus_pi, 0.0));
  grid::LaserScan fewer = turn;
  fewer.ranges_m.resize(359);
  EXPECT_FALSE(DeclaredAsTheLds01Ros2Driver(fewer, 0.0));
}

TEST(EffectiveTiming, AutoTakesTheDriversTimingOnlyForItsScansAndTheKeysOtherwise) {
  const grid::LaserScan turn = ATurnAsTheDriverDeclaresIt();
  grid::LaserScan other = turn;
  other.time_increment_s = 0.1 / 360;
  const BeamTimingConfig driver = Lds01Ros2DriverTiming();
  EXPECT_NEAR(driver.sweep_s, 0.2 * 359 / 360, 1e-12);
  EXPECT_TRUE(driver.reverse_chronological);
  EXPECT_TRUE(driver.stamped_at_last_beam);

  BeamTimingConfig automatic;
  automatic.driver = BeamTimingDriver::kAuto;
  EXPECT_NEAR(EffectiveTiming(automatic, turn, 0.0).sweep_s, driver.sweep_s, 1e-12);
  EXPECT_FALSE(EffectiveTiming(automatic, other, 0.0).Rewrites());

  BeamTimingConfig told;
  told.driver = BeamTimingDriver::kLds01Ros2;
  EXPECT_TRUE(EffectiveTiming(told, other, 0.0).reverse_chronological) << "told, whatever the scan declares";
  EXPECT_FALSE(EffectiveTiming(BeamTimingConfig{}, turn, 0.0).Rewrites()) << "declared: as the message says";
  // The retimed turn starts a sweep before the stamp.
  EXPECT_NEAR(RetimeScan(turn, EffectiveTiming(automatic, turn, 0.0)).stamp_s, 100.0 - driver.sweep_s, 1e-9);
}

}  // namespace
}  // namespace ddslam::lidar_ingest
