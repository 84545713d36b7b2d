// Pairing scans with odometry: waiting, interpolation, live skipping, the odometry deadline, duplicates.
#include "tinyslam/scan_pairing.hpp"

#include <gtest/gtest.h>

namespace ddslam::tinyslam {
namespace {

Scan At(double stamp_s) {
  Scan s;
  s.stamp_s = stamp_s;
  s.angle_increment_rad = 0.1;
  s.range_max_m = 10;
  s.ranges_m = {1.0f};
  return s;
}

TEST(ScanPairing, AScanWaitsForOdometryCoveringItsStampAndGetsTheInterpolatedPose) {
  ScanPairing pairing({true, 0.5});
  EXPECT_TRUE(pairing.AddScan(At(1.5)).empty());
  EXPECT_TRUE(pairing.Take().ready.empty());  // no odometry yet
  ASSERT_TRUE(pairing.AddOdometry(1.0, {0, 0, 0}));
  EXPECT_TRUE(pairing.Take().ready.empty());  // odometry does not reach 1.5 s yet
  ASSERT_TRUE(pairing.AddOdometry(2.0, {2, 0, 0.2}));
  const auto taken = pairing.Take();
  ASSERT_EQ(taken.ready.size(), 1u);
  EXPECT_DOUBLE_EQ(taken.ready[0].scan.stamp_s, 1.5);
  EXPECT_NEAR(taken.ready[0].odom_pose.x_m, 1.0, 1e-12);
  EXPECT_NEAR(taken.ready[0].odom_pose.yaw_rad, 0.1, 1e-12);
  EXPECT_EQ(pairing.pending(), 0u);
}

TEST(ScanPairing, LosslessKeepsEveryScanInOrder) {
  ScanPairing pairing({true, 0.5});
  for (double t : {1.0, 2.0, 3.0, 4.0}) ASSERT_TRUE(pairing.AddScan(At(t)).empty());
  pairing.AddOdometry(0.0, {});
  pairing.AddOdometry(10.0, {10, 0, 0});  // far ahead: lossless waits, never drops
  const auto taken = pairing.Take();
  ASSERT_EQ(taken.ready.size(), 4u);
  EXPECT_EQ(taken.skipped, 0u);
  EXPECT_TRUE(taken.dropped.empty());
  for (size_t i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(taken.ready[i].odom_pose.x_m, 1.0 + static_cast<double>(i));
}

TEST(ScanPairing, LiveProcessesOnlyTheNewestReadyScan) {
  ScanPairing pairing({false, 0.5});
  pairing.AddOdometry(0.0, {});
  for (double t : {0.1, 0.2, 0.3}) ASSERT_TRUE(pairing.AddScan(At(t)).empty());
  pairing.AddOdometry(0.35, {});
  const auto taken = pairing.Take();
  ASSERT_EQ(taken.ready.size(), 1u);
  EXPECT_DOUBLE_EQ(taken.ready[0].scan.stamp_s, 0.3);
  EXPECT_EQ(taken.skipped, 2u);
}

TEST(ScanPairing, LiveDropsScansWhenOdometryLagsPastTheWait) {
  ScanPairing pairing({false, 0.5});
  pairing.AddOdometry(0.0, {});
  ASSERT_TRUE(pairing.AddScan(At(0.2)).empty());
  EXPECT_TRUE(pairing.Take().dropped.empty());  // 0.2 s behind: still waiting
  ASSERT_TRUE(pairing.AddScan(At(0.9)).empty());
  const auto taken = pairing.Take();  // the newest scan is 0.9 s past the odometry
  EXPECT_EQ(taken.dropped.size(), 2u);
  EXPECT_EQ(pairing.pending(), 0u);
}

TEST(ScanPairing, DuplicateAndOlderScansAreRefused) {
  ScanPairing pairing({true, 0.5});
  ASSERT_TRUE(pairing.AddScan(At(2.0)).empty());
  EXPECT_FALSE(pairing.AddScan(At(2.0)).empty());
  EXPECT_FALSE(pairing.AddScan(At(1.0)).empty());
  EXPECT_EQ(pairing.pending(), 1u);
  ASSERT_TRUE(pairing.newest_scan_stamp_s().has_value());
  EXPECT_DOUBLE_EQ(*pairing.newest_scan_stamp_s(), 2.0);
}

TEST(ScanPairing, AScanBeforeTheFirstOdometryIsDropped) {
  ScanPairing pairing({true, 0.5});
  pairing.AddOdometry(1.0, {});
  ASSERT_TRUE(pairing.AddScan(At(0.5)).empty());
  pairing.AddOdometry(2.0, {});
  const auto taken = pairing.Take();
  EXPECT_TRUE(taken.ready.empty());
  ASSERT_EQ(taken.dropped.size(), 1u);
  EXPECT_NE(taken.dropped[0].find("no odometry that early"), std::string::npos);
}

TEST(ScanPairing, TheLosslessMemoryBoundDropsTheOldest) {
  ScanPairingConfig config{true, 0.5};
  config.max_pending_lossless = 3;
  ScanPairing pairing(config);
  pairing.AddOdometry(0.0, {});
  for (double t : {1.0, 2.0, 3.0, 4.0}) ASSERT_TRUE(pairing.AddScan(At(t)).empty());
  const auto taken = pairing.Take();
  ASSERT_EQ(taken.dropped.size(), 1u);
  EXPECT_NE(taken.dropped[0].find("at 1.0"), std::string::npos);
  EXPECT_EQ(pairing.pending(), 3u);
}

}  // namespace
}  // namespace ddslam::tinyslam
