// The branch-and-bound correlative matcher: the pyramid holds block maxima, the search finds the
// pose the exhaustive search finds with a fraction of the scoring, and recovers a pose 0.7 m and
// 17 degrees away from where it was asked to look.
#include "tinyslam/correlative_matcher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "synthetic_world.hpp"
#include "tinyslam/scan_inserter.hpp"

namespace ddslam::tinyslam {
namespace {

TEST(MaxPooledPyramid, EachLevelHoldsTheMaximumOfItsBlock) {
  grid::OccupancyGrid g(0.1, 37, 29, {-1.0, 2.0}, false, 0.0f);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  std::uniform_int_distribution<int> col(0, 36), row(0, 28);
  for (int i = 0; i < 200; ++i) g.Observe({col(rng), row(rng)}, value(rng), 1.0f, grid::CellModel::kModified);
  const MaxPooledPyramid pyramid(g, 5);
  for (int d = 0; d < 5; ++d) {
    for (int y = -2; y < 31; y += 3) {
      for (int x = -2; x < 39; x += 2) {
        float expected = 0.0f;
        for (int dy = 0; dy < (1 << d); ++dy) {
          for (int dx = 0; dx < (1 << d); ++dx) {
            const bool inside = x + dx >= 0 && y + dy >= 0 && x + dx < 37 && y + dy < 29;
            if (inside) expected = std::max(expected, g.MatchValue({x + dx, y + dy}));
          }
        }
        ASSERT_FLOAT_EQ(pyramid.Value(d, x, y), expected) << "level " << d << " cell " << x << ", " << y;
      }
    }
  }
}

// The room mapped from a few exact poses, 0.05 m cells.
grid::OccupancyGrid MappedRoom(const testing::SyntheticWorld& world) {
  MapConfig config;
  grid::OccupancyGrid grid(0.05, 180, 140, {-0.5, -0.5}, false, 0.0f);
  for (const grid::Pose2& p : {grid::Pose2{3.0, 2.5, 0.3}, grid::Pose2{5.0, 3.5, 2.0}, grid::Pose2{2.0, 4.0, -1.0}}) {
    const Scan scan = world.ScanFrom(p, 360, 2 * M_PI * 359 / 360, 12.0);
    ScanInserter(config).Insert(grid, p, scan, UsableReturns(scan), 0.9f);
  }
  return grid;
}

TEST(CorrelativeMatcher, BranchAndBoundFindsWhatTheExhaustiveSearchFinds) {
  const auto world = testing::Room();
  const MaxPooledPyramid pyramid(MappedRoom(world), 6);
  const grid::Pose2 truth{3.6, 2.9, 0.8};
  const Scan scan = world.ScanFrom(truth, 360, 2 * M_PI * 359 / 360, 12.0);
  const std::vector<BeamEnd> ends = UsableReturns(scan);
  const grid::Pose2 guess{truth.x_m - 0.6, truth.y_m + 0.35, truth.yaw_rad - 0.3};  // 0.7 m, 17 degrees off
  const CorrelativeWindow window{1.0, 0.5};
  const auto fast = MatchInWindow(pyramid, ends, {}, guess, window, 0.3);
  const auto full = MatchInWindowExhaustively(pyramid, ends, {}, guess, window, 0.3);
  ASSERT_TRUE(fast && full);
  EXPECT_NEAR(fast->score, full->score, 1e-12);
  EXPECT_NEAR(fast->pose.x_m, truth.x_m, 0.075);
  EXPECT_NEAR(fast->pose.y_m, truth.y_m, 0.075);
  EXPECT_NEAR(grid::WrapAngle(fast->pose.yaw_rad - truth.yaw_rad), 0.0, 0.02);
  EXPECT_GT(fast->score, 0.45);
  // The bound saves most of the work: the window has 41 x 41 offsets at each of the yaws.
  EXPECT_LT(fast->candidates_scored * 20, full->candidates_scored)
      << fast->candidates_scored << " of " << full->candidates_scored;
}

// The best few poses: the first is MatchInWindow's, each scores what it says, best first, none below
// the minimum, no two within the separation of each other.
TEST(CorrelativeMatcher, TheBestFewAreDistinctPeaksBestFirst) {
  const auto world = testing::Room();
  const MaxPooledPyramid pyramid(MappedRoom(world), 6);
  const grid::Pose2 truth{3.6, 2.9, 0.8};
  const std::vector<BeamEnd> ends = UsableReturns(world.ScanFrom(truth, 180, M_PI, 12.0));
  const CorrelativeWindow window{2.0, M_PI}, separation{0.5, 0.3};
  const auto best = MatchInWindow(pyramid, ends, {}, truth, window, 0.2);
  const std::vector<CorrelativeMatch> few = BestMatchesInWindow(pyramid, ends, {}, truth, window, 0.2, 5, separation);
  ASSERT_TRUE(best);
  ASSERT_GE(few.size(), 2u);
  ASSERT_LE(few.size(), 5u);
  EXPECT_NEAR(few[0].score, best->score, 1e-12);
  EXPECT_NEAR(few[0].pose.x_m, best->pose.x_m, 1e-9);
  EXPECT_NEAR(few[0].pose.y_m, best->pose.y_m, 1e-9);
  for (size_t i = 0; i < few.size(); ++i) {
    EXPECT_GE(few[i].score, 0.2);
    if (i > 0) {
      EXPECT_LE(few[i].score, few[i - 1].score);
    }
    // Scored exactly: the exhaustive search over that one pose gives the same score.
    const auto at = MatchInWindowExhaustively(pyramid, ends, {}, few[i].pose, {0.0, 0.0}, 0.0);
    ASSERT_TRUE(at);
    EXPECT_NEAR(at->score, few[i].score, 1e-9) << "match " << i;
    for (size_t j = 0; j < i; ++j) {
      const bool apart = std::abs(few[i].pose.x_m - few[j].pose.x_m) > separation.linear_m - 1e-9 ||
                         std::abs(few[i].pose.y_m - few[j].pose.y_m) > separation.linear_m - 1e-9 ||
                         std::abs(grid::WrapAngle(few[i].pose.yaw_rad - few[j].pose.yaw_rad)) > separation.angular_rad;
      EXPECT_TRUE(apart) << "matches " << j << " and " << i;
    }
  }
  EXPECT_TRUE(BestMatchesInWindow(pyramid, ends, {}, truth, window, 0.2, 0, separation).empty());
}

// The search lies on the cell and angle grid; the refinement moves it off the grid towards the truth.
TEST(CorrelativeMatcher, RefinementMovesTheMatchOffTheGridTowardsTheTruth) {
  const auto world = testing::Room();
  const MaxPooledPyramid pyramid(MappedRoom(world), 6);
  double search_error_m = 0, refined_error_m = 0;
  for (const grid::Pose2& truth :
       {grid::Pose2{3.63, 2.91, 0.8}, grid::Pose2{4.37, 3.12, -0.4}, grid::Pose2{2.52, 3.58, 2.2}}) {
    const std::vector<BeamEnd> ends = UsableReturns(world.ScanFrom(truth, 360, 2 * M_PI * 359 / 360, 12.0));
    // Off the truth by fractions of a cell, so that no searched pose is the true one.
    const grid::Pose2 guess{truth.x_m + 0.323, truth.y_m - 0.214, truth.yaw_rad + 0.1013};
    const auto found = MatchInWindow(pyramid, ends, {}, guess, {0.5, 0.2}, 0.3);
    ASSERT_TRUE(found);
    const CorrelativeMatch refined = RefineMatch(pyramid, ends, {}, found->pose, AngularStep(pyramid, ends, {}));
    EXPECT_GE(refined.score, InterpolatedScore(pyramid, ends, {}, found->pose));
    search_error_m += std::hypot(found->pose.x_m - truth.x_m, found->pose.y_m - truth.y_m);
    refined_error_m += std::hypot(refined.pose.x_m - truth.x_m, refined.pose.y_m - truth.y_m);
    EXPECT_NEAR(grid::WrapAngle(refined.pose.yaw_rad - truth.yaw_rad), 0.0, 0.01);
  }
  std::printf("mean position error: search %.4f m, refined %.4f m\n", search_error_m / 3, refined_error_m / 3);
  EXPECT_LT(refined_error_m / 3, 0.025);
  EXPECT_LT(refined_error_m, search_error_m);
}

// Frozen submaps are stored as one byte a cell; their pyramid is the grid's to within 1/510.
TEST(MaxPooledPyramid, FromStoredBytesMatchesTheGridsWithinTheirRounding) {
  const grid::OccupancyGrid g = MappedRoom(testing::Room());
  std::vector<uint8_t> bytes;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) bytes.push_back(static_cast<uint8_t>(std::lround(255 * g.MatchValue({x, y}))));
  }
  const MaxPooledPyramid from_grid(g, 4), from_bytes(g.resolution_m(), g.origin(), g.width(), g.height(), bytes, 4);
  for (int d = 0; d < 4; ++d) {
    for (int y = -3; y < g.height(); y += 7) {
      for (int x = -3; x < g.width(); x += 5)
        ASSERT_NEAR(from_bytes.Value(d, x, y), from_grid.Value(d, x, y), 1.0 / 510);
    }
  }
  bytes.pop_back();
  EXPECT_THROW(MaxPooledPyramid(g.resolution_m(), g.origin(), g.width(), g.height(), bytes, 4), std::invalid_argument);
}

TEST(CorrelativeMatcher, NothingAboveTheMinimumScoreIsNoMatch) {
  const auto world = testing::Room();
  const MaxPooledPyramid pyramid(MappedRoom(world), 4);
  const Scan scan = world.ScanFrom({3.6, 2.9, 0.8}, 180, 2 * M_PI * 179 / 180, 12.0);
  // Searched far from where the scan was taken, the best pose scores low: refused above 0.5.
  EXPECT_FALSE(MatchInWindow(pyramid, UsableReturns(scan), {}, {7.5, 0.3, 2.5}, {0.3, 0.1}, 0.5));
  EXPECT_FALSE(MatchInWindow(pyramid, {}, {}, {3.6, 2.9, 0.8}, {0.3, 0.1}, 0.0));
  EXPECT_THROW(MaxPooledPyramid(grid::OccupancyGrid(0.1, 4, 4, {0, 0}, false), 0), std::invalid_argument);
}

}  // namespace
}  // namespace ddslam::tinyslam
