// The front end's local submaps: two overlap (the next starts when the current is half full and takes
// its place when it is full), each holds its scans in its own frame, and loop closure's corrections
// move the frames, not the cells.
#include "tinyslam/local_submaps.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_world.hpp"

namespace ddslam::tinyslam {
namespace {

constexpr double kFovRad = 2 * M_PI * 359 / 360;

TEST(LocalSubmaps, TheNextStartsAtHalfAndTakesOverWhenTheCurrentIsFull) {
  MapConfig config;
  const ScanInserter inserter(config);
  const auto world = testing::Room();
  LocalSubmaps submaps(config, 4, 1000.0);
  EXPECT_EQ(submaps.MatchGrid(1), nullptr);
  const auto insert = [&](double x) {
    const grid::Pose2 pose{x, 2.0, 0.0};
    const Scan scan = world.ScanFrom(pose, 180, kFovRad, 8.0);
    submaps.Insert(inserter, pose, {}, UsableReturns(scan), {}, 0.9f);
  };
  insert(2.0);
  ASSERT_NE(submaps.MatchGrid(1), nullptr);
  EXPECT_EQ(submaps.MatchGrid(2), nullptr);  // one scan: not yet matched with min 2
  insert(2.1);
  EXPECT_EQ(submaps.current_scans(), 2);
  EXPECT_EQ(submaps.next_scans(), 0);
  insert(2.2);  // the current is half full: the next starts with this scan
  EXPECT_EQ(submaps.current_scans(), 3);
  EXPECT_EQ(submaps.next_scans(), 1);
  insert(2.3);
  const grid::OccupancyGrid* full = submaps.MatchGrid(1);
  EXPECT_EQ(submaps.current_scans(), 4);
  insert(2.4);  // the current was full: the next (2 scans) takes over and gets this one
  EXPECT_NE(submaps.MatchGrid(1), full);
  EXPECT_EQ(submaps.current_scans(), 3);
  EXPECT_NEAR(submaps.MatchFrame().x_m, 2.2, 1e-12);
}

TEST(LocalSubmaps, ScansLieInTheSubmapsFrameAndCorrectionsMoveTheFrame) {
  MapConfig config;
  config.resolution_m = 0.05;
  const ScanInserter inserter(config);
  const auto world = testing::Room();
  LocalSubmaps submaps(config, 100, 1000.0);
  const grid::Pose2 first{3.0, 2.5, 0.7};
  const grid::Pose2 mount{0.1, 0.0, 0.0};
  const Scan scan = world.ScanFrom(grid::Compose(first, mount), 360, kFovRad, 8.0);
  const std::vector<BeamEnd> ends = UsableReturns(scan);
  submaps.Insert(inserter, first, mount, ends, {}, 0.9f);
  const grid::OccupancyGrid* g = submaps.MatchGrid(1);
  ASSERT_NE(g, nullptr);
  // The frame: the first scan's pose.
  EXPECT_NEAR(submaps.MatchFrame().x_m, 3.0, 1e-12);
  EXPECT_NEAR(submaps.MatchFrame().yaw_rad, 0.7, 1e-12);
  // A return's end point, in the submap's frame, is an occupied cell.
  int occupied = 0;
  for (size_t i = 0; i < ends.size(); i += 10) {
    const grid::Point2 local =
        grid::Transform(grid::Compose(grid::Between(submaps.MatchFrame(), first), mount), ends[i].point);
    occupied += g->Probability(g->CellOf(local)) > 0.5f ? 1 : 0;
  }
  EXPECT_GE(occupied, static_cast<int>(ends.size() / 10) - 2);
  // Loop closure moves the map frame's poses: the submap's frame follows, its cells stay.
  const std::vector<float> before = g->probability_cells();
  const grid::Pose2 correction{0.3, -0.2, 0.05};
  submaps.ApplyCorrection(correction);
  const grid::Pose2 moved = grid::Compose(correction, first);
  EXPECT_NEAR(submaps.MatchFrame().x_m, moved.x_m, 1e-12);
  EXPECT_NEAR(submaps.MatchFrame().y_m, moved.y_m, 1e-12);
  EXPECT_NEAR(submaps.MatchFrame().yaw_rad, moved.yaw_rad, 1e-12);
  EXPECT_EQ(submaps.MatchGrid(1)->probability_cells(), before);
}

TEST(LocalSubmaps, FullByTravelAsWellAsByScans) {
  MapConfig config;
  const ScanInserter inserter(config);
  const auto world = testing::Room();
  LocalSubmaps submaps(config, 1000, 0.35);
  for (int i = 0; i < 6; ++i) {
    const grid::Pose2 pose{1.5 + 0.1 * i, 2.0, 0.0};
    submaps.Insert(inserter, pose, {}, UsableReturns(world.ScanFrom(pose, 180, kFovRad, 8.0)), {}, 0.9f);
  }
  // Full after 0.35 m of travel (at the fifth scan, 0.4 m); the next started once the first had
  // 0.2 m (at the fourth scan, x = 1.8) and took over at the sixth.
  EXPECT_EQ(submaps.current_scans(), 3);
  EXPECT_NEAR(submaps.MatchFrame().x_m, 1.8, 1e-12);
}

}  // namespace
}  // namespace ddslam::tinyslam
