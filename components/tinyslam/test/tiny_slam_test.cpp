// The tinySLAM loop: bad scans change nothing and say why; odometry deltas drive the prediction.
#include "tinyslam/tiny_slam.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "synthetic_world.hpp"

namespace ddslam::tinyslam {
namespace {

TEST(TinySlam, BadScansLeaveMapAndPoseUnchanged) {
  const auto world = testing::Room();
  TinySlamConfig c;
  c.map.initial_size_m = 12;
  TinySlam slam(c);
  const grid::Pose2 p{3.0, 2.5, 0.3};
  ASSERT_TRUE(slam.AddScan(world.ScanFrom(p, 180, 2 * M_PI * 179 / 180, 12.0), p).accepted);
  const std::vector<int8_t> before = slam.map()->ToOccupancyData();

  Scan all_nan = world.ScanFrom(p, 180, 2 * M_PI * 179 / 180, 12.0);
  for (float& r : all_nan.ranges_m) r = std::numeric_limits<float>::quiet_NaN();
  Scan empty = all_nan;
  empty.ranges_m.clear();
  Scan mismatched = world.ScanFrom(p, 180, 2 * M_PI * 179 / 180, 12.0);
  mismatched.intensities.resize(90);
  Scan bad_angles = world.ScanFrom(p, 180, 2 * M_PI * 179 / 180, 12.0);
  bad_angles.angle_increment_rad = std::numeric_limits<double>::infinity();

  for (const auto& [scan, reason] : {std::pair{all_nan, "usable"}, std::pair{empty, "no ranges"},
                                     std::pair{mismatched, "differ in length"}, std::pair{bad_angles, "angle"}}) {
    const auto u = slam.AddScan(scan, grid::Pose2{p.x_m + 1, p.y_m, p.yaw_rad});
    EXPECT_FALSE(u.accepted);
    EXPECT_NE(u.rejection.find(reason), std::string::npos) << u.rejection;
    EXPECT_DOUBLE_EQ(slam.pose().x_m, p.x_m);
  }
  EXPECT_EQ(slam.map()->ToOccupancyData(), before);
  EXPECT_EQ(slam.scans_inserted(), 1u);
}

TEST(TinySlam, OdometryDeltaIsAppliedInTheRobotFrame) {
  // With matching off, the SLAM pose follows odometry deltas composed onto the SLAM pose.
  const auto world = testing::Room();
  TinySlamConfig c;
  c.map.initial_size_m = 12;
  c.matcher.max_iterations = 0;
  c.matcher.coarse_yaw_window_rad = 0;
  c.matcher.coarse_xy_window_m = 0;
  TinySlam slam(c);
  const grid::Pose2 p0{3.0, 2.5, M_PI / 2};
  slam.AddScan(world.ScanFrom(p0, 90, 2 * M_PI * 89 / 90, 12.0), p0);
  const grid::Pose2 p1{3.0, 2.8, M_PI / 2 + 0.2};  // 0.3 m forward (along +y) and a turn
  const auto u = slam.AddScan(world.ScanFrom(p1, 90, 2 * M_PI * 89 / 90, 12.0), p1);
  EXPECT_NEAR(u.pose.x_m, 3.0, 1e-9);
  EXPECT_NEAR(u.pose.y_m, 2.8, 1e-9);
  EXPECT_NEAR(u.pose.yaw_rad, M_PI / 2 + 0.2, 1e-9);
  EXPECT_FALSE(u.corrected);
}

// Scans alone in the room, driven along an arc at 0.5 m/s and 0.4 rad/s, 10 Hz, slowing down halfway:
// the constant-velocity prediction brings a narrow search near the truth and the match corrects it
// (a prediction of no motion leaves the search 5 cm away from where it should look).
TEST(TinySlam, ScansAloneTrackAnArcThroughTheConstantVelocityPrediction) {
  const auto world = testing::Room();
  TinySlamConfig c;
  c.map.initial_size_m = 12;
  c.motion.source = MotionSource::kScans;
  // A narrow search: only a prediction near the truth finds it.
  c.matcher.coarse_yaw_window_rad = 0;
  c.matcher.coarse_xy_window_m = 0;
  c.matcher.sigma_xy_m = 0.005;
  c.matcher.sigma_yaw_rad = 0.002;
  c.matcher.max_iterations = 40;
  TinySlam slam(c);
  const grid::Pose2 start{2.5, 2.0, 0.3};
  double worst_m = 0, worst_rad = 0;
  grid::Pose2 truth = start;
  for (int k = 0; k < 30; ++k) {
    const double speed_mps = k < 15 ? 0.5 : 0.25;  // slows down halfway
    if (k > 0) truth = grid::Compose(truth, {speed_mps * 0.1, 0.0, 0.04});
    Scan scan = world.ScanFrom(truth, 360, 2 * M_PI * 359 / 360, 12.0);
    scan.stamp_s = 100.0 + 0.1 * k;
    const TinySlam::Update u = slam.AddScanAlone(scan, true);
    ASSERT_TRUE(u.accepted) << u.rejection;
    // The map frame starts at the first scan: the truth relative to the start.
    const grid::Pose2 expected = grid::Between(start, truth);
    worst_m = std::max(worst_m, std::hypot(u.pose.x_m - expected.x_m, u.pose.y_m - expected.y_m));
    worst_rad = std::max(worst_rad, std::abs(grid::WrapAngle(u.pose.yaw_rad - expected.yaw_rad)));
    if (k > 2) {
      EXPECT_LT(u.covariance(0, 0), 0.01) << "the match, not the wide prior, sets the covariance";
    }
  }
  EXPECT_LT(worst_m, 0.05);
  EXPECT_LT(worst_rad, 0.02);
  EXPECT_FALSE(slam.last_odometry());  // no odometry was ever taken
}

TEST(TinySlam, ConfigErrorsNameTheKey) {
  TinySlamConfig c;
  c.map.refined_insert_quality = 0.95f;
  try {
    TinySlam slam(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("map.refined_insert_quality"), std::string::npos);
  }
}

}  // namespace
}  // namespace ddslam::tinyslam
