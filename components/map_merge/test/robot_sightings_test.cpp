// Two robots that see each other, each with its trajectory in its own map frame: robot 2's frame
// found from the sightings alone (either way round, a few wrong ones left out), too few sightings
// kept apart, trajectories interpolated only where they have poses.
#include "map_merge/robot_sightings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace ddslam::map_merge {
namespace {

// A robot driving a circle of `radius_m` about `centre` (world frame), one pose per 0.1 s for 60 s,
// written in its map frame `frame` (the world pose of that frame).
RobotTrajectory Circle(const grid::Point2& centre, double radius_m, double phase_rad, const grid::Pose2& frame) {
  RobotTrajectory t;
  const grid::Pose2 world_in_frame = grid::Between(frame, grid::Pose2{});
  for (int k = 0; k <= 600; ++k) {
    const double s = 0.1 * k, a = phase_rad + 0.1 * s;
    const grid::Pose2 world{centre.x_m + radius_m * std::cos(a), centre.y_m + radius_m * std::sin(a), a + M_PI / 2};
    t.push_back({s, grid::Compose(world_in_frame, world)});
  }
  return t;
}

// What robot `seer` measures of `seen` at t (true world poses), with range and bearing noise.
RobotSighting Sight(size_t seer, size_t seen, double t, const grid::Pose2& seer_world, const grid::Pose2& seen_world,
                    std::mt19937& rng) {
  std::normal_distribution<double> range_noise(0.0, 0.05), bearing_noise(0.0, 0.02);
  const grid::Pose2 rel = grid::Between(seer_world, seen_world);
  return {t, seer, seen, std::hypot(rel.x_m, rel.y_m) + range_noise(rng),
          std::atan2(rel.y_m, rel.x_m) + bearing_noise(rng)};
}

struct TwoRobots {
  std::vector<RobotTrajectory> trajectories;
  std::vector<RobotSighting> sightings;
};

const grid::Pose2 kFrame1{0.0, 0.0, 0.0}, kFrame2{4.0, -1.0, 2.0};

TwoRobots Make(int sightings, std::mt19937& rng) {
  const RobotTrajectory world1 = Circle({0, 0}, 2.0, 0.0, grid::Pose2{});
  const RobotTrajectory world2 = Circle({3, 1}, 1.5, 1.0, grid::Pose2{});
  TwoRobots r;
  r.trajectories = {Circle({0, 0}, 2.0, 0.0, kFrame1), Circle({3, 1}, 1.5, 1.0, kFrame2)};
  for (int k = 0; k < sightings; ++k) {
    const size_t i = static_cast<size_t>(k * 600 / sightings) + 3;
    const double t = world1[i].stamp_s + 0.05;  // between two poses
    const grid::Pose2 p1 = grid::Interpolate(world1[i].pose, world1[i + 1].pose, 0.5);
    const grid::Pose2 p2 = grid::Interpolate(world2[i].pose, world2[i + 1].pose, 0.5);
    r.sightings.push_back(k % 2 == 0 ? Sight(0, 1, t, p1, p2, rng) : Sight(1, 0, t, p2, p1, rng));
  }
  return r;
}

TEST(RobotSightings, ARobotsFrameIsFoundFromTheSightingsBothWaysRound) {
  std::mt19937 rng(11);
  TwoRobots r = Make(80, rng);
  for (int k = 0; k < 8; ++k) r.sightings[static_cast<size_t>(k * 9)].range_m += 3.0;  // 10 % wrong
  const RobotAlignment a =
      AlignBySightings(r.sightings, r.trajectories, {grid::Pose2{}, std::nullopt}, 1, "robot2", SightingOptions{});
  ASSERT_TRUE(a.aligned) << a.why_apart;
  EXPECT_EQ(a.robot, "robot2");
  EXPECT_EQ(a.shared, 80);
  EXPECT_GE(a.inliers, 70);
  EXPECT_LE(a.inliers, 72) << "the wrong ones are left out";
  const grid::Pose2 truth = grid::Between(kFrame1, kFrame2);
  EXPECT_NEAR(a.robot_in_merged.x_m, truth.x_m, 0.05);
  EXPECT_NEAR(a.robot_in_merged.y_m, truth.y_m, 0.05);
  EXPECT_NEAR(grid::WrapAngle(a.robot_in_merged.yaw_rad - truth.yaw_rad), 0.0, 0.02);
  // The robots' streams interleave as they arrive: the same sightings in another order, the same frame.
  std::mt19937 shuffle(13);
  std::shuffle(r.sightings.begin(), r.sightings.end(), shuffle);
  const RobotAlignment again =
      AlignBySightings(r.sightings, r.trajectories, {grid::Pose2{}, std::nullopt}, 1, "robot2", SightingOptions{});
  EXPECT_EQ(again.robot_in_merged.x_m, a.robot_in_merged.x_m);
  EXPECT_EQ(again.robot_in_merged.yaw_rad, a.robot_in_merged.yaw_rad);
  EXPECT_EQ(again.inliers, a.inliers);
}

TEST(RobotSightings, TooFewSightingsOrNoPlacedPartnerKeepARobotApart) {
  std::mt19937 rng(12);
  const TwoRobots few = Make(6, rng);
  const RobotAlignment a =
      AlignBySightings(few.sightings, few.trajectories, {grid::Pose2{}, std::nullopt}, 1, "robot2", SightingOptions{});
  EXPECT_FALSE(a.aligned);
  EXPECT_EQ(a.why_apart, "6 sightings with placed robots, 10 needed");
  const TwoRobots many = Make(80, rng);
  const RobotAlignment alone =
      AlignBySightings(many.sightings, many.trajectories, {std::nullopt, std::nullopt}, 1, "robot2", SightingOptions{});
  EXPECT_FALSE(alone.aligned) << "robot 1 is not placed either";
}

TEST(RobotSightings, ATrajectoryIsInterpolatedOnlyBetweenClosePoses) {
  const RobotTrajectory t = {{0.0, {0, 0, 0}}, {1.0, {1, 0, 0.2}}, {5.0, {2, 0, 0}}};
  const auto mid = PoseAtStamp(t, 0.5, 1.0);
  ASSERT_TRUE(mid.has_value());
  EXPECT_DOUBLE_EQ(mid->x_m, 0.5);
  EXPECT_NEAR(mid->yaw_rad, 0.1, 1e-12);
  EXPECT_TRUE(PoseAtStamp(t, 1.0, 1.0).has_value());
  EXPECT_FALSE(PoseAtStamp(t, 3.0, 1.0).has_value()) << "across a 4 s gap";
  EXPECT_FALSE(PoseAtStamp(t, -0.1, 1.0).has_value());
  EXPECT_FALSE(PoseAtStamp(t, 5.1, 1.0).has_value());
}

}  // namespace
}  // namespace ddslam::map_merge
