// The stamp-ordered merge: events come out in stamp order whatever the arrival order across the
// streams (an active scan stream holds the others); strict mode holds a stream until the other passes it; live mode
// releases late ones; an event older than its stream's previous one is refused; Flush empties in order; and the
// covariance ellipse of known matrices.
#include "fastslam/event_merger.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fastslam/ellipse.hpp"

namespace ddslam::fastslam {
namespace {

using Kind = EventMerger::Kind;
EventMerger::Event Odom(double t) { return {t, Kind::kOdometry, {t, 0, 0}, {}, {}}; }
EventMerger::Event Seen(double t) { return {t, Kind::kObservations, {}, {{1, 1.0, 0.0}}, {}}; }
EventMerger::Event Scan(double t) { return {t, Kind::kScan, {}, {}, {{{1.0, 0.0}}, {}}}; }

// The released stamps, + 0.5 for observations and + 0.25 for scans (to tell the streams apart).
std::vector<double> Drain(EventMerger& m, double now_s = 0) {
  std::vector<double> out;
  while (const auto e = m.Pop(now_s)) {
    out.push_back(e->stamp_s + (e->kind == Kind::kObservations ? 0.5 : e->kind == Kind::kScan ? 0.25 : 0.0));
  }
  return out;
}

TEST(EventMerger, ReleasesInStampOrderWhateverTheArrivalOrder) {
  EventMerger m(-1);
  // All the odometry arrives before any observation (one reader drained before the other).
  for (double t : {1.0, 2.0, 3.0, 4.0}) ASSERT_TRUE(m.Push(Odom(t), 0));
  EXPECT_TRUE(Drain(m).empty());  // strict: an observation stamped before 1.0 could still come
  ASSERT_TRUE(m.Push(Seen(2.0), 0));
  EXPECT_EQ(Drain(m), (std::vector<double>{1.0, 2.0, 2.5}));  // odometry first at equal stamps
  ASSERT_TRUE(m.Push(Seen(3.5), 0));
  EXPECT_EQ(Drain(m), (std::vector<double>{3.0, 4.0}));  // odometry 3.0, then the sighting at 3.5 (+0.5)
  EXPECT_EQ(m.queued(), 1u);                             // odometry at 4.0 waits: a sighting before it may still come
  ASSERT_TRUE(m.Push(Seen(5.0), 0));
  ASSERT_TRUE(m.Push(Seen(6.0), 0));
  EXPECT_EQ(Drain(m), (std::vector<double>{4.0}));
  const auto rest = m.Flush();  // the sightings after the last odometry
  ASSERT_EQ(rest.size(), 2u);
  EXPECT_DOUBLE_EQ(rest[0].stamp_s, 5.0);
  EXPECT_EQ(rest[1].kind, Kind::kObservations);
  EXPECT_EQ(m.queued(), 0u);
}

TEST(EventMerger, RefusesAnEventOlderThanItsStreamsPrevious) {
  EventMerger m(-1);
  ASSERT_TRUE(m.Push(Odom(2.0), 0));
  EXPECT_FALSE(m.Push(Odom(1.0), 0));
  EXPECT_TRUE(m.Push(Seen(0.5), 0));  // the other stream has its own order
}

TEST(EventMerger, AStreamSteppingBackFarAndGoingOnFromThereRestartedAndGoesOn) {
  EventMerger m(0.5, false, 1.0);
  bool restarted = true;
  ASSERT_TRUE(m.Push(Odom(100.0), 0, &restarted));
  EXPECT_FALSE(restarted);
  ASSERT_TRUE(m.Push(Odom(100.2), 0, &restarted));
  EXPECT_FALSE(m.Push(Odom(99.5), 0, &restarted));  // 0.7 s back: a stale sample, refused
  EXPECT_FALSE(restarted);
  // 97 s back: the driver started over, followed at its kStepBackToFollow-th sample in a row.
  EXPECT_FALSE(m.Push(Odom(3.0), 0, &restarted));
  EXPECT_FALSE(m.Push(Odom(3.1), 0, &restarted));
  EXPECT_FALSE(restarted);
  EXPECT_EQ(m.queued(), 2u);
  ASSERT_TRUE(m.Push(Odom(3.2), 0, &restarted));
  EXPECT_TRUE(restarted);
  EXPECT_EQ(m.queued(), 1u);  // the old timeline's waiting events went
  ASSERT_TRUE(m.Push(Odom(3.3), 0, &restarted));
  EXPECT_FALSE(restarted);
  const auto rest = m.Flush();
  ASSERT_EQ(rest.size(), 2u);
  EXPECT_DOUBLE_EQ(rest[0].stamp_s, 3.2);
}

// One foreign peer's sample stamped 0 between the driver's: dropped, and nothing waiting is lost.
TEST(EventMerger, OneEventStampedFarInThePastIsDroppedAndTheWaitingOnesStay) {
  EventMerger m(-1, false, 1.0);
  bool restarted = false;
  ASSERT_TRUE(m.Push(Odom(100.0), 0));
  ASSERT_TRUE(m.Push(Odom(100.2), 0));
  EXPECT_FALSE(m.Push(Odom(0.0), 0, &restarted));
  EXPECT_FALSE(restarted);
  ASSERT_TRUE(m.Push(Odom(100.4), 0));
  EXPECT_FALSE(m.Push(Odom(0.1), 0, &restarted));  // the run back starts again: not a restart
  EXPECT_FALSE(m.Push(Odom(0.2), 0, &restarted));
  EXPECT_FALSE(restarted);
  EXPECT_EQ(m.Flush().size(), 3u);
}

TEST(EventMerger, LiveModeReleasesWhatWaitedTooLongByTheWallClock) {
  EventMerger m(0.5);
  m.Push(Odom(1.0), 100.0);
  m.Push(Odom(1.2), 100.2);
  m.Push(Odom(1.4), 100.4);
  EXPECT_TRUE(Drain(m, 100.4).empty());                         // no observation yet, the oldest has waited 0.4 s
  EXPECT_EQ(Drain(m, 100.7), (std::vector<double>{1.0, 1.2}));  // 0.7 and 0.5 s waited: released
  EXPECT_EQ(Drain(m, 100.9), (std::vector<double>{1.4}));
}

TEST(EventMerger, LiveModeWaitsTheWallClockWhateverTheDataStampsSay) {
  // Odometry once every 2 s of data (a slow log, or a slow base): data stamps far apart must not
  // release an event before the observations of the same instant had their wall-clock chance.
  EventMerger m(0.5);
  m.Push(Odom(10.0), 50.0);
  m.Push(Odom(12.0), 50.01);
  EXPECT_TRUE(Drain(m, 50.02).empty());
  m.Push(Seen(10.0), 50.03);  // the sighting of 10.0 s arrives 30 ms later
  EXPECT_EQ(Drain(m, 50.04), (std::vector<double>{10.0, 10.5}));
}

TEST(EventMerger, AnActiveScanStreamHoldsTheOthersUntilItPassesThem) {
  EventMerger m(-1, true);
  m.Push(Odom(1.0), 0);
  m.Push(Seen(1.0), 0);
  EXPECT_TRUE(Drain(m).empty());  // a scan stamped before 1.0 could still come
  m.Push(Scan(1.0), 0);
  EXPECT_EQ(Drain(m), (std::vector<double>{1.0, 1.5, 1.25}));  // equal stamps: odometry, observations, scan
  m.Push(Odom(2.0), 0);
  m.Push(Seen(2.0), 0);
  EXPECT_TRUE(Drain(m).empty());  // the scan stream has not passed 2.0
  m.Push(Scan(2.5), 0);
  EXPECT_EQ(Drain(m), (std::vector<double>{2.0, 2.5}));  // the scan at 2.5 waits for odometry to pass it
  EXPECT_EQ(m.queued(), 1u);
  EventMerger without(-1);  // scans off: odometry and observations alone
  without.Push(Odom(1.0), 0);
  without.Push(Seen(1.0), 0);
  EXPECT_EQ(Drain(without), (std::vector<double>{1.0, 1.5}));
}

TEST(Ellipse, AxesAndAngleOfKnownCovariances) {
  const Ellipse round = CovarianceEllipse(Eigen::Matrix2d::Identity() * 4.0, 2.0);
  EXPECT_NEAR(round.semi_major_m, 4.0, 1e-12);
  EXPECT_NEAR(round.semi_minor_m, 4.0, 1e-12);
  // Variances 9 along (1, 1)/sqrt(2) and 1 across it.
  Eigen::Matrix2d c;
  c << 5, 4, 4, 5;
  const Ellipse tilted = CovarianceEllipse(c, 1.0);
  EXPECT_NEAR(tilted.semi_major_m, 3.0, 1e-12);
  EXPECT_NEAR(tilted.semi_minor_m, 1.0, 1e-12);
  EXPECT_NEAR(tilted.angle_rad, M_PI / 4, 1e-12);
}

}  // namespace
}  // namespace ddslam::fastslam
