// Pairing scans with odometry: waiting, interpolation, live skipping, the wall-clock wait, lossless
// never dropping, and stamps that jump (tf2-style: back = restart once the stream goes on from there,
// far ahead = outlier unless it does).
#include "tinyslam/scan_pairing.hpp"

#include <gtest/gtest.h>

#include <vector>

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

ScanPairingConfig Lossless() {
  ScanPairingConfig c;
  c.process_every_scan = true;
  return c;
}

ScanPairingConfig Live(double odom_wait_s = 0.5) {
  ScanPairingConfig c;
  c.odom_wait_s = odom_wait_s;
  return c;
}

TEST(ScanPairing, ScansAloneAreReadyAtOnceInOrderWithTheSameStampChecks) {
  ScanPairingConfig c = Lossless();
  c.scans_alone = true;
  ScanPairing pairing(c);
  EXPECT_EQ(pairing.AddScan(At(1.0), 0.0).admission, Admission::kQueued);
  EXPECT_EQ(pairing.AddScan(At(1.1), 0.0).admission, Admission::kQueued);
  EXPECT_EQ(pairing.AddScan(At(1.1), 0.0).admission, Admission::kDuplicate);
  const ScanPairing::Taken taken = pairing.Take(0.0);
  ASSERT_EQ(taken.ready.size(), 2u);
  EXPECT_DOUBLE_EQ(taken.ready[0].scan.stamp_s, 1.0);
  EXPECT_DOUBLE_EQ(taken.ready[1].scan.stamp_s, 1.1);
  EXPECT_FALSE(taken.ready[0].sweep_motion);
  EXPECT_TRUE(taken.dropped.empty());
  EXPECT_EQ(pairing.pending(), 0u);
  // Live, only the newest of those waiting is processed, as with odometry.
  ScanPairingConfig live = Live();
  live.scans_alone = true;
  ScanPairing live_pairing(live);
  for (double t : {2.0, 2.1, 2.2}) live_pairing.AddScan(At(t), 0.0);
  const ScanPairing::Taken newest = live_pairing.Take(0.0);
  ASSERT_EQ(newest.ready.size(), 1u);
  EXPECT_DOUBLE_EQ(newest.ready[0].scan.stamp_s, 2.2);
  EXPECT_EQ(newest.skipped, 2u);
}

TEST(ScanPairing, WithAGyroAScanAloneWaitsForTheGyroToPassItsStamp) {
  ScanPairingConfig c = Lossless();
  c.scans_alone = true;
  c.gyro_gated = true;
  ScanPairing pairing(c);
  pairing.AddScan(At(1.0), 0.0);
  pairing.AddScan(At(1.1), 0.0);
  EXPECT_TRUE(pairing.Take(0.0).ready.empty()) << "no gyro sample yet";
  pairing.AddGyroStamp(1.05);
  ScanPairing::Taken taken = pairing.Take(0.0);
  ASSERT_EQ(taken.ready.size(), 1u);
  EXPECT_DOUBLE_EQ(taken.ready[0].scan.stamp_s, 1.0);
  pairing.AddGyroStamp(1.02);  // never backwards
  EXPECT_TRUE(pairing.Take(0.0).ready.empty());
  EXPECT_EQ(pairing.Flush().ready.size(), 1u) << "the end of the data: what waits goes on what the gyro has";
  // Live, a scan waits at most odom_wait_s for the gyro, then goes on without it.
  ScanPairingConfig live = Live();
  live.scans_alone = true;
  live.gyro_gated = true;
  ScanPairing live_pairing(live);
  live_pairing.AddScan(At(2.0), 10.0);
  EXPECT_TRUE(live_pairing.Take(10.0).ready.empty());
  taken = live_pairing.Take(10.0 + live.odom_wait_s + 0.01);
  ASSERT_EQ(taken.ready.size(), 1u);
  EXPECT_TRUE(taken.dropped.empty());
}

TEST(ScanPairing, AScanWaitsForOdometryCoveringItsStampAndGetsTheInterpolatedPose) {
  ScanPairing pairing(Lossless());
  EXPECT_EQ(pairing.AddScan(At(1.5), 0.0).admission, Admission::kQueued);
  EXPECT_TRUE(pairing.Take(0.0).ready.empty());  // no odometry yet
  pairing.AddOdometry(1.0, {0, 0, 0});
  EXPECT_TRUE(pairing.Take(0.0).ready.empty());  // odometry does not reach 1.5 s yet
  pairing.AddOdometry(2.0, {2, 0, 0.2});
  const auto taken = pairing.Take(0.0);
  ASSERT_EQ(taken.ready.size(), 1u);
  EXPECT_DOUBLE_EQ(taken.ready[0].scan.stamp_s, 1.5);
  EXPECT_NEAR(taken.ready[0].odom_pose.x_m, 1.0, 1e-12);
  EXPECT_NEAR(taken.ready[0].odom_pose.yaw_rad, 0.1, 1e-12);
  EXPECT_EQ(pairing.pending(), 0u);
}

TEST(ScanPairing, ATimedScanWaitsForOdometryOverItsSweepAndCarriesTheMotion) {
  ScanPairing pairing(Lossless());
  Scan scan = At(1.0);
  scan.ranges_m.assign(11, 2.0f);
  scan.time_increment_s = 0.02;  // the last beam 0.2 s after the first
  pairing.AddScan(scan, 0.0);
  pairing.AddOdometry(0.9, {0, 0, 0});
  pairing.AddOdometry(1.1, {0.2, 0, 0.2});
  EXPECT_TRUE(pairing.Take(0.0).ready.empty());  // the stamp is covered, the sweep is not
  pairing.AddOdometry(1.3, {0.4, 0, 0.4});
  const auto taken = pairing.Take(0.0);
  ASSERT_EQ(taken.ready.size(), 1u);
  ASSERT_TRUE(taken.ready[0].sweep_motion.has_value());
  EXPECT_NEAR(taken.ready[0].sweep_motion->yaw_rad, 0.2, 1e-9);  // from 1.0 s (0.1 rad) to 1.2 s (0.3 rad)

  // At the end of the data a scan whose sweep is never covered goes without deskew.
  Scan last = At(1.25);
  last.ranges_m.assign(11, 2.0f);
  last.time_increment_s = 0.02;
  pairing.AddScan(last, 0.0);
  EXPECT_TRUE(pairing.Take(0.0).ready.empty());
  const auto flushed = pairing.Flush();
  ASSERT_EQ(flushed.ready.size(), 1u);
  EXPECT_FALSE(flushed.ready[0].sweep_motion.has_value());
  EXPECT_EQ(pairing.pending(), 0u);

  // Deskew off: the same scan is ready once its stamp is covered.
  ScanPairingConfig off = Lossless();
  off.deskew = false;
  ScanPairing plain(off);
  plain.AddOdometry(0.9, {0, 0, 0});
  plain.AddScan(scan, 0.0);
  plain.AddOdometry(1.1, {0.2, 0, 0.2});
  const auto plain_taken = plain.Take(0.0);
  ASSERT_EQ(plain_taken.ready.size(), 1u);
  EXPECT_FALSE(plain_taken.ready[0].sweep_motion.has_value());
}

TEST(ScanPairing, AnOdometryPoseThatJumpsFasterThanARobotDrivesIsARestart) {
  // A respawned odometry process integrates again from zero with stamps that go on.
  ScanPairing pairing(Lossless());
  EXPECT_EQ(pairing.AddOdometry(10.0, {12.0, 7.0, 1.0}).admission, Admission::kQueued);
  EXPECT_EQ(pairing.AddOdometry(10.05, {12.02, 7.0, 1.0}).admission, Admission::kQueued);  // 0.4 m/s
  const auto restart = pairing.AddOdometry(11.0, {0.0, 0.0, 0.0});
  EXPECT_EQ(restart.admission, Admission::kRestart);
  EXPECT_NE(restart.message.find("odometry jumped 13.91 m in 0.950 s"), std::string::npos) << restart.message;
  // Nothing interpolates across the jump: a scan between the old and new poses has no odometry.
  pairing.AddScan(At(10.5), 0.0);
  pairing.AddOdometry(11.1, {0.04, 0.0, 0.0});
  const auto taken = pairing.Take(0.0);
  EXPECT_TRUE(taken.ready.empty());
  ASSERT_EQ(taken.dropped.size(), 1u);
  // Off: the same jump is followed as motion.
  ScanPairingConfig off = Lossless();
  off.odom_max_speed_mps = 0;
  ScanPairing plain(off);
  plain.AddOdometry(10.0, {12.0, 7.0, 1.0});
  EXPECT_EQ(plain.AddOdometry(11.0, {0.0, 0.0, 0.0}).admission, Admission::kQueued);
}

TEST(ScanPairing, LosslessKeepsEveryScanInOrderHoweverLongOdometryLags) {
  // 5 Hz scans arriving long before 20 Hz odometry (two DDS streams, the scans' the faster): the
  // case that lost hundreds of scans when a bound on waiting scans dropped them.
  ScanPairing pairing(Lossless());
  for (int i = 0; i < 3000; ++i) ASSERT_EQ(pairing.AddScan(At(0.2 * i), 1e6).admission, Admission::kQueued);
  EXPECT_TRUE(pairing.Take(1e9).dropped.empty());  // a wall clock far past any wait: lossless waits
  size_t ready = 0;
  for (int k = 0; k <= 4 * 3000; ++k) {
    pairing.AddOdometry(0.05 * k, {0.05 * k, 0, 0});
    const auto taken = pairing.Take(1e9);
    EXPECT_TRUE(taken.dropped.empty());
    EXPECT_EQ(taken.skipped, 0u);
    for (const auto& pair : taken.ready) {
      EXPECT_NEAR(pair.odom_pose.x_m, pair.scan.stamp_s, 1e-9);
      EXPECT_NEAR(pair.scan.stamp_s, 0.2 * static_cast<double>(ready), 1e-9);
      ++ready;
    }
  }
  EXPECT_EQ(ready, 3000u);
  // What no later scan can need is forgotten: the pose at the last scan and the four after it remain.
  EXPECT_EQ(pairing.odometry_held(), 5u);
}

TEST(ScanPairing, LiveProcessesOnlyTheNewestReadyScan) {
  ScanPairing pairing(Live());
  pairing.AddOdometry(0.0, {});
  for (double t : {0.1, 0.2, 0.3}) ASSERT_EQ(pairing.AddScan(At(t), 0.0).admission, Admission::kQueued);
  pairing.AddOdometry(0.35, {});
  const auto taken = pairing.Take(0.0);
  ASSERT_EQ(taken.ready.size(), 1u);
  EXPECT_DOUBLE_EQ(taken.ready[0].scan.stamp_s, 0.3);
  EXPECT_EQ(taken.skipped, 2u);
}

TEST(ScanPairing, LiveWaitsForOdometryByTheWallClockWhateverTheStamps) {
  // Odometry comes once per scan, a moment after it: the scan must wait, not be dropped at once
  // because its stamp is ahead of the newest odometry.
  ScanPairing pairing(Live(0.5));
  pairing.AddOdometry(9.95, {});
  size_t processed = 0;
  for (int i = 0; i < 100; ++i) {
    const double stamp = 10.0 + 0.1 * i, wall = 100.0 + 0.1 * i;
    ASSERT_EQ(pairing.AddScan(At(stamp), wall).admission, Admission::kQueued);
    const auto before = pairing.Take(wall);
    EXPECT_TRUE(before.dropped.empty()) << i << ": " << before.dropped.front();
    pairing.AddOdometry(stamp + 0.001, {});  // 1 ms of data later, 20 ms of wall time later
    const auto taken = pairing.Take(wall + 0.02);
    EXPECT_TRUE(taken.dropped.empty());
    processed += taken.ready.size();
  }
  EXPECT_EQ(processed, 100u);
  // No odometry at all: the scan is given up once its wall-clock wait is over, not before.
  ASSERT_EQ(pairing.AddScan(At(30.0), 200.0).admission, Admission::kQueued);
  EXPECT_TRUE(pairing.Take(200.4).dropped.empty());
  const auto late = pairing.Take(200.6);
  ASSERT_EQ(late.dropped.size(), 1u);
  EXPECT_NE(late.dropped[0].find("within 0.500 s"), std::string::npos) << late.dropped[0];
}

TEST(ScanPairing, DuplicateScansAreRefused) {
  ScanPairing pairing(Lossless());
  ASSERT_EQ(pairing.AddScan(At(2.0), 0).admission, Admission::kQueued);
  EXPECT_EQ(pairing.AddScan(At(2.0), 0).admission, Admission::kDuplicate);
  EXPECT_EQ(pairing.AddScan(At(1.5), 0).admission, Admission::kDuplicate);  // within jump_back_s
  EXPECT_EQ(pairing.pending(), 1u);
  EXPECT_DOUBLE_EQ(*pairing.newest_scan_stamp_s(), 2.0);
}

TEST(ScanPairing, AScanBeforeTheFirstOdometryIsDropped) {
  ScanPairing pairing(Lossless());
  pairing.AddOdometry(1.0, {});
  ASSERT_EQ(pairing.AddScan(At(0.5), 0).admission, Admission::kQueued);
  pairing.AddOdometry(2.0, {});
  const auto taken = pairing.Take(0);
  EXPECT_TRUE(taken.ready.empty());
  ASSERT_EQ(taken.dropped.size(), 1u);
  EXPECT_NE(taken.dropped[0].find("no odometry that early"), std::string::npos);
}

TEST(ScanPairing, OneScanFarInTheFutureIsAnOutlierAndDoesNotStopTheStream) {
  ScanPairing pairing(Live());
  pairing.AddOdometry(100.0, {});
  ASSERT_EQ(pairing.AddScan(At(100.0), 0).admission, Admission::kQueued);
  const auto future = pairing.AddScan(At(1100.0), 0);
  EXPECT_EQ(future.admission, Admission::kOutlier);
  EXPECT_NE(future.message.find("outlier"), std::string::npos);
  EXPECT_DOUBLE_EQ(*pairing.newest_scan_stamp_s(), 100.0);  // it did not become the newest
  EXPECT_EQ(pairing.AddScan(At(100.1), 0).admission, Admission::kQueued);
  pairing.AddOdometry(100.2, {});
  EXPECT_EQ(pairing.Take(0).ready.size(), 1u);
}

// A misconfigured peer's one scan stamped 0 among the driver's: an outlier, and the scans waiting for
// odometry stay (lossless or live).
TEST(ScanPairing, OneScanStampedFarInThePastIsAnOutlierAndTheWaitingScansStay) {
  for (const bool lossless : {true, false}) {
    SCOPED_TRACE(lossless ? "lossless" : "live");
    ScanPairing pairing(lossless ? Lossless() : Live());
    pairing.AddOdometry(100.0, {});
    ASSERT_EQ(pairing.AddScan(At(100.2), 0).admission, Admission::kQueued);
    ASSERT_EQ(pairing.AddScan(At(100.4), 0).admission, Admission::kQueued);
    const auto zero = pairing.AddScan(At(0.0), 0);
    EXPECT_EQ(zero.admission, Admission::kOutlier);
    EXPECT_NE(zero.message.find("stamped 0.000 s, 100.400 s before the previous one: an outlier"), std::string::npos)
        << zero.message;
    EXPECT_EQ(pairing.pending(), 2u);
    EXPECT_EQ(pairing.AddScan(At(100.6), 0).admission, Admission::kQueued);
    pairing.AddOdometry(100.7, {});
    EXPECT_EQ(pairing.Take(0).ready.size(), lossless ? 3u : 1u);  // live takes the newest, skipping the rest
  }
}

// A source restarted, or a log replayed from its start: the stream steps back and goes on from there.
// After outliers_to_follow samples in a row (each after the one before) it is followed, as a jump
// ahead is: the scans waiting from before are dropped and the new ones flow.
TEST(ScanPairing, AStreamThatGoesOnFromAStepBackIsARestartAndGoodDataFlowsAgain) {
  ScanPairing pairing(Live());
  pairing.AddOdometry(100.0, {});
  ASSERT_EQ(pairing.AddScan(At(100.2), 0).admission, Admission::kQueued);
  EXPECT_EQ(pairing.AddScan(At(0.0), 0).admission, Admission::kOutlier);
  EXPECT_EQ(pairing.AddScan(At(0.2), 0).admission, Admission::kOutlier);
  const auto restart = pairing.AddScan(At(0.4), 0);
  EXPECT_EQ(restart.admission, Admission::kRestart);
  EXPECT_NE(restart.message.find("went back 99.800 s (to 0.400 s) and went on from there"), std::string::npos)
      << restart.message;
  EXPECT_EQ(pairing.pending(), 1u);  // 100.2 dropped: its stream restarted
  // A step back interrupted by the stream's own time starts counting again.
  ScanPairing interrupted(Live());
  ASSERT_EQ(interrupted.AddScan(At(100.0), 0).admission, Admission::kQueued);
  EXPECT_EQ(interrupted.AddScan(At(0.0), 0).admission, Admission::kOutlier);
  EXPECT_EQ(interrupted.AddScan(At(0.2), 0).admission, Admission::kOutlier);
  EXPECT_EQ(interrupted.AddScan(At(100.2), 0).admission, Admission::kQueued);
  EXPECT_EQ(interrupted.AddScan(At(0.4), 0).admission, Admission::kOutlier);
  EXPECT_EQ(interrupted.pending(), 2u);
}

TEST(ScanPairing, AnOdometrySourceThatRestartsIsFollowed) {
  ScanPairing pairing(Lossless());
  pairing.AddOdometry(50.0, {5, 0, 0});
  // A respawned odometry process starts again from stamp and pose zero: its first samples are
  // outliers until outliers_to_follow of them go on from there.
  EXPECT_EQ(pairing.AddOdometry(0.1, {0, 0, 0}).admission, Admission::kOutlier);
  EXPECT_EQ(pairing.AddOdometry(0.3, {0, 0, 0}).admission, Admission::kOutlier);
  const auto restart = pairing.AddOdometry(0.5, {0, 0, 0});
  EXPECT_EQ(restart.admission, Admission::kRestart);
  EXPECT_EQ(pairing.AddOdometry(0.5, {}).admission, Admission::kDuplicate);
  pairing.AddOdometry(1.0, {1, 0, 0});
  ASSERT_EQ(pairing.AddScan(At(0.75), 0).admission, Admission::kQueued);
  const auto taken = pairing.Take(0);
  ASSERT_EQ(taken.ready.size(), 1u);
  EXPECT_NEAR(taken.ready[0].odom_pose.x_m, 0.5, 1e-12);
}

TEST(ScanPairing, BothStreamsJumpingAheadTogetherAreFollowed) {
  // A live clock that jumps an hour ahead in both streams: after a few consistent samples the
  // streams follow the new time instead of dropping everything for ever.
  ScanPairing pairing(Live());
  pairing.AddOdometry(10.0, {});
  ASSERT_EQ(pairing.AddScan(At(10.0), 0).admission, Admission::kQueued);
  pairing.Take(0);
  EXPECT_EQ(pairing.AddScan(At(3610.0), 0).admission, Admission::kOutlier);
  EXPECT_EQ(pairing.AddScan(At(3610.2), 0).admission, Admission::kOutlier);
  EXPECT_EQ(pairing.AddScan(At(3610.4), 0).admission, Admission::kRestart);
  EXPECT_EQ(pairing.AddOdometry(3610.3, {3, 0, 0}).admission, Admission::kQueued);  // near the scans now
  EXPECT_EQ(pairing.AddOdometry(3610.5, {3.2, 0, 0}).admission, Admission::kQueued);
  const auto taken = pairing.Take(0);
  ASSERT_EQ(taken.ready.size(), 1u);
  EXPECT_NEAR(taken.ready[0].odom_pose.x_m, 3.1, 1e-9);  // from the new odometry only, not across the gap
}

// A recorded log with a 37 s pause (aces has two): replayed losslessly, nothing is dropped whichever
// stream's first sample after the pause arrives first, and no pose is interpolated across it.
// Also when the odometry stream is past the pause before the scans from before it have arrived.
TEST(ScanPairing, LosslessFollowsAGapInTheLogWhicheverStreamArrivesFirst) {
  for (const bool scan_first : {true, false}) {
    ScanPairing pairing(Lossless());
    pairing.AddOdometry(109.0, {1, 0, 0});
    ASSERT_EQ(pairing.AddScan(At(109.0), 0).admission, Admission::kQueued);
    ASSERT_EQ(pairing.Take(0).ready.size(), 1u);
    std::vector<Admission> admissions;
    for (int i = 0; i < 3; ++i) {
      const double t = 146.0 + i;
      if (scan_first) admissions.push_back(pairing.AddScan(At(t), 0).admission);
      admissions.push_back(pairing.AddOdometry(t, {2.0 + i, 0, 0}).admission);
      if (!scan_first) admissions.push_back(pairing.AddScan(At(t), 0).admission);
    }
    for (const Admission a : admissions) EXPECT_EQ(a, Admission::kQueued) << "scan first: " << scan_first;
    const auto taken = pairing.Take(0);
    EXPECT_TRUE(taken.dropped.empty());
    ASSERT_EQ(taken.ready.size(), 3u) << "scan first: " << scan_first;
    EXPECT_NEAR(taken.ready[0].odom_pose.x_m, 2.0, 1e-12);  // the pose after the gap, not between
  }
  ScanPairing pairing(Lossless());
  for (int i = 0; i <= 10; ++i) pairing.AddOdometry(100.0 + i, {static_cast<double>(i), 0, 0});
  for (int i = 0; i < 3; ++i) pairing.AddOdometry(150.0 + i, {20.0 + i, 0, 0});
  for (int i = 0; i <= 10; ++i) ASSERT_EQ(pairing.AddScan(At(100.5 + i * 0.9), 0).admission, Admission::kQueued);
  const auto taken = pairing.Take(0);
  EXPECT_TRUE(taken.dropped.empty()) << taken.dropped.front();
  ASSERT_EQ(taken.ready.size(), 11u);
  EXPECT_NEAR(taken.ready[0].odom_pose.x_m, 0.5, 1e-12);
}

}  // namespace
}  // namespace ddslam::tinyslam
