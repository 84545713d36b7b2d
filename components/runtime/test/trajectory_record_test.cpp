// TrajectoryRecord: what it keeps, its precision, and the thinned /trajectory views.
#include "runtime/trajectory_record.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/msg_conversions.hpp"

namespace ddslam {
namespace {

TrajectoryRecord Straight(size_t n) {
  TrajectoryRecord record;
  for (size_t i = 0; i < n; ++i) record.Append(1000.0 + 0.025 * i, {0.01 * i, -0.02 * i, 0.001 * i});
  return record;
}

TEST(TrajectoryRecord, KeepsEveryPoseToFloatPrecision) {
  TrajectoryRecord record;
  record.Append(1.7e9 + 0.025, {123.456789, -98.7654321, 3.1});
  ASSERT_EQ(record.size(), 1u);
  const TrajectoryPoint p = record.at(0);
  EXPECT_EQ(p.stamp_s, 1.7e9 + 0.025);  // stamps stay doubles: exact
  EXPECT_NEAR(p.pose.x_m, 123.456789, 1e-5);
  EXPECT_NEAR(p.pose.y_m, -98.7654321, 1e-5);
  EXPECT_NEAR(p.pose.yaw_rad, 3.1, 1e-6);
  EXPECT_THROW(record.at(1), std::out_of_range);
}

TEST(TrajectoryRecord, PointsAndAssignRoundTrip) {
  const TrajectoryRecord record = Straight(1000);
  TrajectoryRecord back;
  back.Assign(record.Points());
  ASSERT_EQ(back.size(), 1000u);
  for (size_t i : {size_t{0}, size_t{517}, size_t{999}}) {
    EXPECT_EQ(back.at(i).stamp_s, record.at(i).stamp_s);
    EXPECT_EQ(back.at(i).pose.x_m, record.at(i).pose.x_m);
    EXPECT_EQ(back.at(i).pose.yaw_rad, record.at(i).pose.yaw_rad);
  }
}

TEST(TrajectoryRecord, WholePathWhenUnbounded) {
  const TrajectoryRecord record = Straight(12345);
  const auto path = record.ToPath("map", 2000.0, 0);
  EXPECT_EQ(path.header().frame_id(), "map");
  EXPECT_EQ(msgs::ToSeconds(path.header().stamp()), 2000.0);
  ASSERT_EQ(path.poses().size(), 12345u);
  EXPECT_EQ(path.poses()[7].header().frame_id(), "map");
  EXPECT_NEAR(msgs::ToSeconds(path.poses()[7].header().stamp()), 1000.0 + 0.025 * 7, 1e-6);
  EXPECT_NEAR(msgs::ToPose2(path.poses()[7].pose()).y_m, -0.14, 1e-6);
}

TEST(TrajectoryRecord, ThinnedPathIsBoundedEvenAndEndsAtTheNewestPose) {
  for (size_t n : {size_t{1}, size_t{5000}, size_t{5001}, size_t{9999}, size_t{10000}, size_t{72001}}) {
    const TrajectoryRecord record = Straight(n);
    const auto path = record.ToPath("map", 0.0, 5000);
    ASSERT_LE(path.poses().size(), 5000u) << n;
    ASSERT_GE(path.poses().size(), std::min<size_t>(n, 2500)) << n;
    EXPECT_EQ(msgs::ToSeconds(path.poses().front().header().stamp()), record.at(0).stamp_s) << n;
    EXPECT_NEAR(msgs::ToSeconds(path.poses().back().header().stamp()), record.at(n - 1).stamp_s, 1e-6) << n;
    // Even: consecutive kept poses (but the last) are one stride apart.
    if (path.poses().size() > 2) {
      const double step_s =
          msgs::ToSeconds(path.poses()[1].header().stamp()) - msgs::ToSeconds(path.poses()[0].header().stamp());
      for (size_t i = 2; i + 1 < path.poses().size(); ++i) {
        EXPECT_NEAR(
            msgs::ToSeconds(path.poses()[i].header().stamp()) - msgs::ToSeconds(path.poses()[i - 1].header().stamp()),
            step_s, 1e-6)
            << n << " at " << i;
      }
    }
  }
  EXPECT_TRUE(TrajectoryRecord().ToPath("map", 0.0, 10).poses().empty());
}

}  // namespace
}  // namespace ddslam
