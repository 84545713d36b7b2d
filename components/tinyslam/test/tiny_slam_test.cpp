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
