// Occupancy grids of several robots, each drawn in its own map frame from the part of a room it
// saw, with noise: the frames found over the whole map (G1-G3), refined from a near guess (G4), kept
// apart when the maps share nothing or fit in two places, and merged into the room (G5).
#include "map_merge/grid_merge.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

namespace ddslam::map_merge {
namespace {

using Segment = std::pair<grid::Point2, grid::Point2>;

// config/sim/room.yaml's walls: a 10 m x 8 m room, two inner walls and a pillar.
std::vector<Segment> Room() {
  std::vector<Segment> walls;
  const auto line = [&](std::vector<grid::Point2> points) {
    for (size_t i = 0; i + 1 < points.size(); ++i) walls.emplace_back(points[i], points[i + 1]);
  };
  line({{0, 0}, {10, 0}, {10, 8}, {0, 8}, {0, 0}});
  line({{4.2, 2.5}, {4.2, 8.0}});
  line({{6.5, 4.8}, {10.0, 4.8}});
  line({{7.0, 2.5}, {7.5, 2.5}, {7.5, 3.0}, {7.0, 3.0}, {7.0, 2.5}});
  return walls;
}

// A plain 10 m x 6 m box: the same from a half turn (two places fit).
std::vector<Segment> Box() { return {{{0, 0}, {10, 0}}, {{10, 0}, {10, 6}}, {{10, 6}, {0, 6}}, {{0, 6}, {0, 0}}}; }

double DistanceToSegment(const grid::Point2& p, const Segment& s) {
  const double dx = s.second.x_m - s.first.x_m, dy = s.second.y_m - s.first.y_m;
  const double t =
      std::clamp(((p.x_m - s.first.x_m) * dx + (p.y_m - s.first.y_m) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(p.x_m - s.first.x_m - t * dx, p.y_m - s.first.y_m - t * dy);
}

// What a robot whose map frame is `frame` (in the world) mapped of the world's x in [x_from, x_to]:
// walls occupied (100), the rest free (0), unknown elsewhere; `flip` of the known cells read wrong.
grid::OccupancyMap SeenFrom(const std::vector<Segment>& walls, const grid::Pose2& frame, double x_from, double x_to,
                            double flip, std::mt19937& rng) {
  grid::OccupancyMap map;
  map.resolution_m = 0.05;
  map.width = map.height = 320;  // 16 m, the room anywhere in it
  map.origin = {-8.0, -8.0, 0.0};
  map.data.assign(static_cast<size_t>(map.width * map.height), -1);
  std::bernoulli_distribution wrong(flip);
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const grid::Point2 w =
          grid::Transform(frame, {map.origin.x_m + (x + 0.5) * 0.05, map.origin.y_m + (y + 0.5) * 0.05});
      if (w.x_m < x_from || w.x_m > x_to || w.y_m < -0.05 || w.y_m > 8.05) continue;
      double nearest = INFINITY;
      for (const Segment& s : walls) nearest = std::min(nearest, DistanceToSegment(w, s));
      bool occupied = nearest < 0.05;
      if (nearest > 0.15 && wrong(rng)) occupied = !occupied;
      map.data[static_cast<size_t>(y * map.width + x)] = occupied ? 100 : 0;
    }
  }
  return map;
}

void ExpectFrame(const GridAlignment& a, const grid::Pose2& expected, double tolerance_m, double tolerance_rad) {
  ASSERT_TRUE(a.aligned) << a.why_apart;
  EXPECT_NEAR(a.robot_in_merged.x_m, expected.x_m, tolerance_m);
  EXPECT_NEAR(a.robot_in_merged.y_m, expected.y_m, tolerance_m);
  EXPECT_NEAR(grid::WrapAngle(a.robot_in_merged.yaw_rad - expected.yaw_rad), 0.0, tolerance_rad);
}

const grid::Pose2 kFrameA{1.5, 1.5, 0.0}, kFrameB{8.0, 6.0, 2.2};
// Robot A saw the room up to x = 7 m, robot B from x = 3 m: 4 of the 10 m in common.
constexpr double kAUpToX = 7.0, kBFromX = 3.0;

TEST(GridMerge, TwoRobotsOverlappingARoomAreAlignedOverTheWholeMapAtAnyHeading) {
  std::mt19937 rng(3);
  const grid::OccupancyMap a = SeenFrom(Room(), kFrameA, -0.1, kAUpToX, 0.003, rng);
  const grid::OccupancyMap b = SeenFrom(Room(), kFrameB, kBFromX, 10.1, 0.003, rng);
  const GridAlignment found = AlignGridMap(a, b, GridAlignmentOptions{});
  EXPECT_TRUE(found.whole_map);
  ExpectFrame(found, grid::Between(kFrameA, kFrameB), 0.05, 0.02);
  EXPECT_GT(found.agree, 3 * found.conflict);
  EXPECT_LT(found.second_support_m2, 0.8 * found.support_m2);
}

TEST(GridMerge, ANearGuessIsRefinedInItsWindowWithoutAWholeMapSearch) {
  std::mt19937 rng(4);
  const grid::OccupancyMap a = SeenFrom(Room(), kFrameA, -0.1, kAUpToX, 0.003, rng);
  const grid::OccupancyMap b = SeenFrom(Room(), kFrameB, kBFromX, 10.1, 0.003, rng);
  const grid::Pose2 truth = grid::Between(kFrameA, kFrameB);
  const grid::Pose2 guess{truth.x_m + 0.3, truth.y_m - 0.2, truth.yaw_rad + 0.1};
  const GridAlignment refined = AlignGridMap(a, b, GridAlignmentOptions{}, guess);
  EXPECT_FALSE(refined.whole_map);
  ExpectFrame(refined, truth, 0.05, 0.02);
}

TEST(GridMerge, AGuessFarOffFallsBackToTheWholeMap) {
  std::mt19937 rng(5);
  const grid::OccupancyMap a = SeenFrom(Room(), kFrameA, -0.1, kAUpToX, 0.003, rng);
  const grid::OccupancyMap b = SeenFrom(Room(), kFrameB, kBFromX, 10.1, 0.003, rng);
  const grid::Pose2 truth = grid::Between(kFrameA, kFrameB);
  const GridAlignment found = AlignGridMap(a, b, GridAlignmentOptions{}, grid::Pose2{truth.x_m - 3, truth.y_m, 1.0});
  EXPECT_TRUE(found.whole_map);
  ExpectFrame(found, truth, 0.05, 0.02);
}

TEST(GridMerge, MapsThatShareNoPlaceStayApart) {
  std::mt19937 rng(6);
  const grid::OccupancyMap a = SeenFrom(Room(), kFrameA, -0.1, 3.9, 0.003, rng);
  const grid::OccupancyMap b = SeenFrom(Room(), kFrameB, 6.1, 10.1, 0.003, rng);
  const GridAlignment found = AlignGridMap(a, b, GridAlignmentOptions{});
  EXPECT_FALSE(found.aligned);
  EXPECT_FALSE(found.why_apart.empty());
}

TEST(GridMerge, ARoomThatFitsInTwoPlacesIsAmbiguousAndStaysApart) {
  std::mt19937 rng(7);
  const grid::OccupancyMap a = SeenFrom(Box(), kFrameA, -0.1, 10.1, 0.0, rng);
  const grid::OccupancyMap b = SeenFrom(Box(), kFrameB, -0.1, 10.1, 0.0, rng);
  const GridAlignment found = AlignGridMap(a, b, GridAlignmentOptions{});
  EXPECT_FALSE(found.aligned);
  EXPECT_NE(found.why_apart.find("ambiguous"), std::string::npos) << found.why_apart;
  EXPECT_GE(found.second_support_m2, 0.8 * found.support_m2);
}

TEST(GridMerge, TheMergedGridIsTheRoomBothRobotsSaw) {
  std::mt19937 rng(8);
  const grid::OccupancyMap a = SeenFrom(Room(), kFrameA, -0.1, kAUpToX, 0.0, rng);
  const grid::OccupancyMap b = SeenFrom(Room(), kFrameB, kBFromX, 10.1, 0.0, rng);
  const grid::OccupancyMap whole = SeenFrom(Room(), kFrameA, -0.1, kAUpToX, 0.0, rng);
  const GridAlignment found = AlignGridMap(a, b, GridAlignmentOptions{});
  ASSERT_TRUE(found.aligned) << found.why_apart;
  const grid::OccupancyMap merged = MergeGrids({{&a, {}}, {&b, found.robot_in_merged}}, 0.05);
  // Every wall cell of the whole room has a merged wall within 0.1 m.
  int walls = 0, found_walls = 0;
  for (int y = 0; y < whole.height; ++y) {
    for (int x = 0; x < whole.width; ++x) {
      if (whole.data[static_cast<size_t>(y * whole.width + x)] != 100) continue;
      ++walls;
      const double wx = whole.origin.x_m + (x + 0.5) * 0.05, wy = whole.origin.y_m + (y + 0.5) * 0.05;
      bool near = false;
      for (int dy = -2; dy <= 2 && !near; ++dy) {
        for (int dx = -2; dx <= 2 && !near; ++dx) {
          const int mx = static_cast<int>(std::floor((wx - merged.origin.x_m) / 0.05)) + dx;
          const int my = static_cast<int>(std::floor((wy - merged.origin.y_m) / 0.05)) + dy;
          if (mx < 0 || my < 0 || mx >= merged.width || my >= merged.height) continue;
          near = merged.data[static_cast<size_t>(my * merged.width + mx)] >= 65;
        }
      }
      found_walls += near ? 1 : 0;
    }
  }
  ASSERT_GT(walls, 500);
  EXPECT_GT(found_walls, 0.97 * walls) << found_walls << " of " << walls;
}

TEST(GridMerge, AReducedCellTakesTheLargestKnownValueOfItsCells) {
  grid::OccupancyMap map;
  map.width = 4;
  map.height = 2;
  map.data = {-1, -1, 0, 30, -1, -1, 100, 0};
  const grid::OccupancyMap reduced = ReduceMap(map, 2);
  ASSERT_EQ(reduced.width, 2);
  ASSERT_EQ(reduced.height, 1);
  EXPECT_DOUBLE_EQ(reduced.resolution_m, 0.1);
  EXPECT_EQ(reduced.data, (std::vector<int8_t>{-1, 100}));
}

TEST(GridMerge, GridsPlacedFarApartAreRefusedNotAllocated) {
  std::mt19937 rng(10);
  const grid::OccupancyMap a = SeenFrom(Room(), kFrameA, -0.1, kAUpToX, 0.0, rng);
  try {
    MergeGrids({{&a, {}}, {&a, grid::Pose2{1e6, 1e6, 0.0}}}, 0.05);
    FAIL() << "a merged grid of 4e14 cells was made";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the merged grid would be"), std::string::npos) << e.what();
  }
}

TEST(GridMerge, AMapWhoseSizeIsNotItsCellsIsRefusedByName) {
  grid::OccupancyMap bad;
  bad.width = 10;
  bad.height = 10;
  bad.data.assign(50, 0);
  std::mt19937 rng(9);
  const grid::OccupancyMap good = SeenFrom(Room(), kFrameA, -0.1, kAUpToX, 0.0, rng);
  try {
    AlignGridMap(good, bad, GridAlignmentOptions{});
    FAIL() << "a bad map was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the robot's map has 50 cells"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ddslam::map_merge
