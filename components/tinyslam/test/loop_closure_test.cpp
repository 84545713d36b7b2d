// Loop closure on a drifted loop: a robot drives around a block twice with odometry that turns a
// little too far every metre (metres off after a lap); tinySLAM's matcher is off, so the front end is the odometry and
// only loop closure can take the drift out. Also: the same run twice gives the same poses, live mode applies its
// corrections without being waited for, and kept scans are thinned evenly.
#include "tinyslam/loop_closure.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "synthetic_world.hpp"
#include "tinyslam/tiny_slam.hpp"

namespace ddslam::tinyslam {
namespace {

// A 24 m x 14 m building: a 4 m wide corridor around a 16 m x 6 m block, with niches and pillars at
// irregular places so that no stretch of corridor looks like another.
testing::SyntheticWorld LoopWorld() {
  const int cols = 240, rows = 140;  // 0.1 m cells
  std::vector<std::string> grid(rows, std::string(cols, '.'));
  const auto fill = [&](int x0, int y0, int x1, int y1) {  // from the bottom-left, inclusive
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) grid[static_cast<size_t>(rows - 1 - y)][static_cast<size_t>(x)] = '#';
    }
  };
  fill(0, 0, cols - 1, 1);
  fill(0, rows - 2, cols - 1, rows - 1);
  fill(0, 0, 1, rows - 1);
  fill(cols - 2, 0, cols - 1, rows - 1);
  fill(40, 40, 199, 99);  // the block
  // Pillars and niches (the block's edges dented, boxes on the outer walls).
  fill(70, 36, 73, 39);
  fill(120, 2, 126, 6);
  fill(160, 30, 162, 32);
  fill(205, 60, 209, 75);
  fill(225, 100, 237, 103);
  fill(150, 100, 165, 104);
  fill(90, 125, 93, 137);
  fill(55, 110, 57, 112);
  fill(2, 80, 8, 84);
  fill(30, 20, 32, 22);
  return testing::SyntheticWorld(grid, 0.1);
}

// The true path: `laps` times around the corridor's centre line (2 m from the walls), 0.25 m steps,
// turning on the spot at the corners in 0.3 rad steps.
std::vector<grid::Pose2> LoopPath(int laps = 2) {
  const double corners[4][2] = {{2.0, 2.0}, {22.0, 2.0}, {22.0, 12.0}, {2.0, 12.0}};
  std::vector<grid::Pose2> path;
  double yaw = 0;
  for (int lap = 0; lap < laps; ++lap) {
    for (int c = 0; c < 4; ++c) {
      const double* a = corners[c];
      const double* b = corners[(c + 1) % 4];
      const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
      const int steps = static_cast<int>(length / 0.25);
      for (int i = 0; i < steps; ++i)
        path.push_back({a[0] + (b[0] - a[0]) * i / steps, a[1] + (b[1] - a[1]) * i / steps, yaw});
      const double target = grid::WrapAngle(yaw + M_PI / 2);
      for (int i = 1; i <= 5; ++i) path.push_back({b[0], b[1], grid::WrapAngle(yaw + M_PI / 2 * i / 5)});
      yaw = target;
    }
  }
  return path;
}

// Odometry: the true steps, 2 % too long and turning 0.15 degrees per metre too far.
std::vector<grid::Pose2> DriftedOdometry(const std::vector<grid::Pose2>& path) {
  std::vector<grid::Pose2> odometry{path.front()};
  for (size_t i = 1; i < path.size(); ++i) {
    const grid::Pose2 step = grid::Between(path[i - 1], path[i]);
    const double d = std::hypot(step.x_m, step.y_m);
    odometry.push_back(
        grid::Compose(odometry.back(), {step.x_m * 1.02, step.y_m * 1.02, step.yaw_rad + 0.15 * M_PI / 180 * d}));
  }
  return odometry;
}

TinySlamConfig OdometryFrontEnd(bool loop_closure, bool deterministic) {
  TinySlamConfig config;
  config.matcher.max_iterations = 0;
  config.matcher.coarse_yaw_window_rad = 0;
  config.matcher.coarse_xy_window_m = 0;
  config.odometry_fusion.enabled = false;
  config.map.initial_size_m = 30;
  config.loop_closure.enabled = loop_closure;
  config.loop_closure.deterministic = deterministic;
  config.loop_closure.submap_max_travel_m = 3.0;
  config.loop_closure.window_max_m = 8.0;
  return config;
}

struct LoopRun {
  std::vector<grid::Pose2> poses;  // the trajectory, corrected
  LoopClosureStats stats;
  double rmse_m = 0;
  std::optional<grid::OccupancyGrid> running_map;  // after the last scan, before Finish
  std::optional<grid::OccupancyGrid> map;          // at the end
};

LoopRun RunLoop(const TinySlamConfig& config, int laps = 2) {
  const auto world = LoopWorld();
  const std::vector<grid::Pose2> path = LoopPath(laps);
  const std::vector<grid::Pose2> odometry = DriftedOdometry(path);
  TinySlam slam(config);
  LoopRun run;
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < path.size(); ++i) {
    // Live, the scans come at the sensor's rate (100 Hz here), not as fast as the front end takes them.
    if (!config.loop_closure.deterministic) std::this_thread::sleep_until(start + std::chrono::milliseconds(10 * i));
    Scan scan = world.ScanFrom(path[i], 360, 2 * M_PI * 359 / 360, 8.0);
    scan.stamp_s = 0.2 * static_cast<double>(i);
    const TinySlam::Update update = slam.AddScan(scan, odometry[i]);
    EXPECT_TRUE(update.accepted) << update.rejection;
    run.poses.push_back(update.pose);
  }
  run.running_map = *slam.map();
  slam.Finish();
  run.map = *slam.map();
  if (config.loop_closure.enabled) {
    run.poses = slam.ScanPoses();
    run.stats = *slam.loop_closure_stats();
  }
  double sum = 0;
  for (size_t i = 0; i < path.size(); ++i)
    sum += std::pow(run.poses[i].x_m - path[i].x_m, 2) + std::pow(run.poses[i].y_m - path[i].y_m, 2);
  run.rmse_m = std::sqrt(sum / static_cast<double>(path.size()));
  return run;
}

TEST(LoopClosure, TakesTheDriftOutOfATwiceDrivenLoop) {
  const LoopRun odometry = RunLoop(OdometryFrontEnd(false, true));
  const LoopRun closed = RunLoop(OdometryFrontEnd(true, true));
  std::printf(
      "position rmse: odometry %.3f m, loop closure %.3f m (%zu nodes, %zu submaps, %zu closures of %zu "
      "candidates, %zu optimisations, %zu corrections)\n",
      odometry.rmse_m, closed.rmse_m, closed.stats.nodes, closed.stats.submaps, closed.stats.closures,
      closed.stats.candidates, closed.stats.optimisations, closed.stats.corrections);
  ASSERT_EQ(closed.poses.size(), odometry.poses.size());
  EXPECT_GT(odometry.rmse_m, 1.0);  // the case needs loop closure
  EXPECT_LT(closed.rmse_m, 0.15 * odometry.rmse_m);
  EXPECT_GT(closed.stats.closures, 10u);
  EXPECT_GT(closed.stats.corrections, 0u);
  // The second lap ends where it started: the loop is closed.
  const grid::Pose2& end = closed.poses.back();
  EXPECT_LT(std::hypot(end.x_m - 2.0, end.y_m - 2.0), 0.2) << end.x_m << ", " << end.y_m;
}

TEST(LoopClosure, ADeterministicRunGivesTheSamePosesEveryTime) {
  const LoopRun first = RunLoop(OdometryFrontEnd(true, true));
  const LoopRun second = RunLoop(OdometryFrontEnd(true, true));
  ASSERT_EQ(first.poses.size(), second.poses.size());
  for (size_t i = 0; i < first.poses.size(); ++i) {
    ASSERT_EQ(first.poses[i].x_m, second.poses[i].x_m) << i;
    ASSERT_EQ(first.poses[i].y_m, second.poses[i].y_m) << i;
    ASSERT_EQ(first.poses[i].yaw_rad, second.poses[i].yaw_rad) << i;
  }
  EXPECT_EQ(first.stats.closures, second.stats.closures);
}

// The cells of `map` above `threshold` (occupied).
std::vector<grid::Cell> OccupiedCells(const grid::OccupancyGrid& map, float threshold = 0.7f) {
  std::vector<grid::Cell> cells;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.Count({x, y}) > 0 && map.Probability({x, y}) > threshold) cells.push_back({x, y});
    }
  }
  return cells;
}

// The fraction of `from`'s occupied cells with an occupied cell of `to` within `reach` cells.
double OccupiedFoundWithin(const grid::OccupancyGrid& from, const grid::OccupancyGrid& to, int reach) {
  const std::vector<grid::Cell> cells = OccupiedCells(from);
  size_t found = 0;
  for (const grid::Cell& c : cells) {
    const grid::Cell at = to.CellOf(from.CellCenter(c));
    bool hit = false;
    for (int dy = -reach; dy <= reach && !hit; ++dy) {
      for (int dx = -reach; dx <= reach && !hit; ++dx) {
        const grid::Cell n{at.x + dx, at.y + dy};
        hit = to.Count(n) > 0 && to.Probability(n) > 0.7f;
      }
    }
    found += hit;
  }
  return cells.empty() ? 0.0 : static_cast<double>(found) / static_cast<double>(cells.size());
}

// The map rebuilt from the frozen submaps at their optimised poses (the default with the local
// front end) against the one rebuilt from every node's scan, as each run holds it after its last
// scan: the same trajectory (the front end matches its local submaps, not the rebuilt map), the
// same walls within a cell, and those walls where the world's are. At the end of the data the
// submaps' run rebuilds from every node, as the nodes' run does when (as here) a closure came after
// its last optimisation: the maps that are saved are the same.
TEST(LoopClosure, TheMapRebuiltFromSubmapsHoldsTheWallsTheNodesDo) {
  TinySlamConfig by_nodes = OdometryFrontEnd(true, true);
  by_nodes.loop_closure.map_rebuild = MapRebuild::kNodes;
  TinySlamConfig by_submaps = by_nodes;
  by_submaps.loop_closure.map_rebuild = MapRebuild::kSubmaps;
  const LoopRun nodes = RunLoop(by_nodes);
  const LoopRun submaps = RunLoop(by_submaps);
  ASSERT_GT(submaps.stats.corrections, 1u);
  ASSERT_GT(submaps.stats.submaps, 10u);
  ASSERT_EQ(nodes.poses.size(), submaps.poses.size());
  for (size_t i = 0; i < nodes.poses.size(); ++i) {
    ASSERT_EQ(nodes.poses[i].x_m, submaps.poses[i].x_m) << i;
    ASSERT_EQ(nodes.poses[i].yaw_rad, submaps.poses[i].yaw_rad) << i;
  }
  const grid::OccupancyGrid& merged = *submaps.running_map;
  const grid::OccupancyGrid& exact = *nodes.running_map;
  // The merged map is not the exact one (else this case would test nothing)...
  ASSERT_NE(merged.probability_cells(), exact.probability_cells());
  const double exact_in_merged = OccupiedFoundWithin(exact, merged, 1);
  const double merged_in_exact = OccupiedFoundWithin(merged, exact, 1);
  // The world's walls, drawn as a map of the same cells.
  const auto world = LoopWorld();
  grid::OccupancyGrid walls(0.1, 240, 140, {0, 0}, false);
  for (int y = 0; y < 140; ++y) {
    for (int x = 0; x < 240; ++x) {
      if (world.Occupied(x, y)) walls.Observe({x, y}, 1.0f, 1.0f, grid::CellModel::kModified);
    }
  }
  const double merged_on_walls = OccupiedFoundWithin(merged, walls, 2);
  std::printf(
      "occupied cells: by nodes %zu, by submaps %zu; within a cell of the other: %.3f / %.3f; submaps' within 2 "
      "cells of the world's walls: %.3f (by nodes %.3f)\n",
      OccupiedCells(exact).size(), OccupiedCells(merged).size(), exact_in_merged, merged_in_exact, merged_on_walls,
      OccupiedFoundWithin(exact, walls, 2));
  // ... but holds the same walls, where the world has them.
  EXPECT_GT(exact_in_merged, 0.95);
  EXPECT_GT(merged_in_exact, 0.95);
  EXPECT_GT(merged_on_walls, 0.95);
  // Nothing observed is lost: the merged map knows the cells the exact one knows.
  size_t known = 0, known_in_both = 0;
  for (int y = 0; y < exact.height(); ++y) {
    for (int x = 0; x < exact.width(); ++x) {
      if (exact.Count({x, y}) == 0) continue;
      ++known;
      known_in_both += merged.Count(merged.CellOf(exact.CellCenter({x, y}))) > 0;
    }
  }
  EXPECT_GT(static_cast<double>(known_in_both), 0.98 * static_cast<double>(known));
  // The end of the data rebuilds from every node.
  EXPECT_EQ(submaps.map->probability_cells(), nodes.map->probability_cells());
  EXPECT_EQ(submaps.map->count_cells(), nodes.map->count_cells());
}

// An optimisation costs about the graph's size: at a fixed interval a long run's optimisations
// would cost the square of its length. At a fraction of the graph's size they stay few, each
// correction comes a little later, and the loop stays closed.
TEST(LoopClosure, OptimisingAtAFractionOfTheGraphKeepsOptimisationsFewAndTheLoopClosed) {
  const int laps = 3;
  TinySlamConfig fixed = OdometryFrontEnd(true, true);
  fixed.loop_closure.optimize_every_fraction = 0;
  TinySlamConfig growing = fixed;
  growing.loop_closure.optimize_every_fraction = 0.1;
  const LoopRun odometry = RunLoop(OdometryFrontEnd(false, true), laps);
  const LoopRun every = RunLoop(fixed, laps);
  const LoopRun fewer = RunLoop(growing, laps);
  std::printf(
      "%d laps, odometry %.3f m; every %d nodes: %.3f m, %zu optimisations; at 10 %% of the graph: %.3f m, "
      "%zu optimisations (%zu nodes)\n",
      laps, odometry.rmse_m, fixed.loop_closure.optimize_every_nodes, every.rmse_m, every.stats.optimisations,
      fewer.rmse_m, fewer.stats.optimisations, fewer.stats.nodes);
  EXPECT_LT(fewer.stats.optimisations * 3, every.stats.optimisations);
  // The interval is 10 nodes up to 100 nodes, then 10 % of the graph: the graph grows by a tenth
  // between two optimisations.
  const size_t bound = 10 + static_cast<size_t>(std::log(fewer.stats.nodes / 100.0) / std::log(1.1)) + 2;
  EXPECT_LE(fewer.stats.optimisations, bound);
  EXPECT_GE(fewer.stats.closures, every.stats.closures - every.stats.closures / 20);  // the same searches
  EXPECT_LT(fewer.rmse_m, 0.15 * odometry.rmse_m);
  EXPECT_LT(fewer.rmse_m, every.rmse_m + 0.03);
  const grid::Pose2& end = fewer.poses.back();
  EXPECT_LT(std::hypot(end.x_m - 2.0, end.y_m - 2.0), 0.2) << end.x_m << ", " << end.y_m;
}

// The schedule itself: the first closure at once; never twice within optimize_every_nodes; in
// deterministic mode at 5 % of the graph; live when the wait since the last optimisation keeps
// optimising to 30 % of the back end's time (a 7 s solve: 16.3 s of waiting).
TEST(LoopClosure, OptimisationsAreDueByTheGraphsSizeInAReplayAndByTheirOwnCostLive) {
  LoopClosureConfig config;
  config.deterministic = true;
  EXPECT_TRUE(OptimisationDue(config, 3, 0, 0, 0.0, 0.0));
  EXPECT_FALSE(OptimisationDue(config, 109, 100, 5, 1e9, 0.0));       // within 10 nodes
  EXPECT_TRUE(OptimisationDue(config, 110, 100, 5, 0.0, 1e9));        // 10 nodes, 5 % of 111 is 5
  EXPECT_FALSE(OptimisationDue(config, 10600, 10100, 50, 1e9, 0.0));  // 5 % of 10601 is 530
  EXPECT_TRUE(OptimisationDue(config, 10640, 10100, 50, 0.0, 1e9));   // 5 % of 10641 is 532
  config.deterministic = false;
  EXPECT_TRUE(OptimisationDue(config, 10110, 10100, 50, 16.4, 7.0));  // 7 / (7 + 16.4) < 0.3
  EXPECT_FALSE(OptimisationDue(config, 10110, 10100, 50, 16.0, 7.0));
  EXPECT_FALSE(OptimisationDue(config, 10109, 10100, 50, 1e9, 0.0));  // within 10 nodes, live too
  EXPECT_TRUE(OptimisationDue(config, 10110, 10100, 50, 0.0, 0.0));   // fast solves: every 10 nodes
}

// Live: the front end never waits; whatever the back end finishes is applied when it is ready, and
// Finish applies the last optimisation. (When the back end falls behind, nodes go unsearched: the
// bound is looser than the deterministic one.)
TEST(LoopClosure, LiveModeAppliesCorrectionsWhenReady) {
  const LoopRun odometry = RunLoop(OdometryFrontEnd(false, true));
  const LoopRun live = RunLoop(OdometryFrontEnd(true, false));
  std::printf("live: rmse %.3f m, %zu closures, %zu corrections, %zu nodes not searched\n", live.rmse_m,
              live.stats.closures, live.stats.corrections, live.stats.skipped_searches);
  EXPECT_LT(live.rmse_m, 0.3 * odometry.rmse_m);
  EXPECT_GT(live.stats.corrections, 0u);
}

// A resumed session's graph starts at the restore; the maps it rebuilds keep the restored map (the
// scans before the restore are in no graph). Marked here by cells outside the building that no
// later scan can reach.
TEST(LoopClosure, MapsRebuiltAfterAResumeKeepTheRestoredMap) {
  const auto world = LoopWorld();
  const std::vector<grid::Pose2> path = LoopPath();
  const std::vector<grid::Pose2> odometry = DriftedOdometry(path);
  const TinySlamConfig config = OdometryFrontEnd(true, true);
  const size_t restart = 120;
  TinySlam before(config);
  for (size_t i = 0; i < restart; ++i)
    before.AddScan(world.ScanFrom(path[i], 360, 2 * M_PI * 359 / 360, 8.0), odometry[i]);
  grid::OccupancyGrid restored = *before.map();
  std::vector<grid::Cell> marks;
  const grid::Cell corner = restored.CellOf({-10.0, -10.0});
  for (int i = 0; i < 20; ++i) marks.push_back({corner.x + i, corner.y});
  for (const grid::Cell& c : marks) restored.Observe(c, 0.95f, 1.0f, grid::CellModel::kModified);
  TinySlam after(config);
  after.Restore(before.pose(), before.last_odometry(), before.scans_inserted(), restored);
  for (size_t i = restart; i < path.size(); ++i)
    after.AddScan(world.ScanFrom(path[i], 360, 2 * M_PI * 359 / 360, 8.0), odometry[i]);
  after.Finish();
  ASSERT_GT(after.loop_closure_stats()->corrections, 0u);
  for (const grid::Cell& c : marks) {
    const grid::Cell in_after = after.map()->CellOf(restored.CellCenter(c));
    EXPECT_EQ(after.map()->Count(in_after), 1) << c.x << ", " << c.y;
    EXPECT_NEAR(after.map()->Probability(in_after), 0.95f, 1e-6);
  }
  EXPECT_EQ(after.ScanPoses().size(), path.size() - restart);
}

TEST(KeptScan, ThinsItsReturnsEvenlyAndKeepsTheirGeometry) {
  KeptScan scan;
  for (int i = 0; i < 100; ++i) scan.ends_xy_m.push_back({static_cast<float>(i), 1.0f});
  EXPECT_EQ(scan.Ends().size(), 100u);
  const std::vector<BeamEnd> thinned = scan.Ends(30);
  EXPECT_EQ(thinned.size(), 25u);  // every 4th
  EXPECT_DOUBLE_EQ(thinned[1].point.x_m, 4.0);
  EXPECT_NEAR(thinned[1].range_m, std::hypot(4.0, 1.0), 1e-12);
  EXPECT_NEAR(thinned[1].angle_rad, std::atan2(1.0, 4.0), 1e-12);
}

TEST(LoopClosure, ConfigErrorsNameTheKey) {
  TinySlamConfig config;
  config.loop_closure.min_score = 1.5;
  try {
    config.Validate();
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("loop_closure.min_score"), std::string::npos) << e.what();
  }
  config = TinySlamConfig{};
  config.loop_closure.window_max_m = 0.5;
  EXPECT_THROW(config.Validate(), std::invalid_argument);
  config = TinySlamConfig{};
  config.loop_closure.optimize_every_fraction = 1.5;
  EXPECT_THROW(config.Validate(), std::invalid_argument);
  config = TinySlamConfig{};
  config.loop_closure.live_optimisation_duty = 0;
  try {
    config.Validate();
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("loop_closure.live_optimisation_duty"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ddslam::tinyslam
