// The per-particle occupancy grid: log-odds along a ray (free before the hit, occupied at it), the
// decay of occupied evidence, cells behind hits returning to unknown after the configured count,
// copy-on-write tiles between copies, and a FastSLAM filter mapping the synthetic room.
#include "fastslam/particle_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fastslam/fast_slam.hpp"
#include "synthetic_world.hpp"

namespace ddslam::fastslam {
namespace {

GridConfig SmallGrid() {
  GridConfig c;
  c.enabled = true;
  c.resolution_m = 0.1;
  c.size_m = 10.0;  // cells 0..99, the origin at cell (50, 50)
  c.occupied_half_life_s = 0;
  c.behind_hit_depth_m = 0.3;
  c.behind_hit_reset_count = 3;
  return c;
}

LaserRays Ray(double x_m, double y_m) {
  LaserRays r;
  r.hits_m = {{x_m, y_m}};
  return r;
}

TEST(ParticleGrid, AHitIsOccupiedAndTheCellsBeforeItFree) {
  ParticleGrid g(SmallGrid());
  ASSERT_EQ(g.width_cells(), 100);
  g.Integrate({0.05, 0.05, 0}, Ray(1.0, 0), 0.0);  // from cell (50, 50) to cell (60, 50)
  for (int x = 50; x < 60; ++x) EXPECT_NEAR(g.LogOdds(x, 50, 0), -0.4, 1e-3) << x;
  EXPECT_NEAR(g.LogOdds(60, 50, 0), 0.85, 1e-3);
  EXPECT_EQ(g.LogOdds(61, 50, 0), 0.0);  // behind the hit: never observed
  EXPECT_EQ(g.LogOdds(55, 51, 0), 0.0);
  g.Integrate({0.05, 0.05, 0}, Ray(1.0, 0), 1.0);
  EXPECT_NEAR(g.LogOdds(60, 50, 1), 1.7, 1e-3);
  const std::vector<int8_t> cells = g.ToOccupancy(1);
  EXPECT_EQ(cells[50 * 100 + 60], 85);  // 1 - 1 / (1 + e^1.7) = 0.846
  EXPECT_EQ(cells[50 * 100 + 55], 31);  // 1 - 1 / (1 + e^-0.8) = 0.310
  EXPECT_EQ(cells[0], -1);
}

TEST(ParticleGrid, TheMountAndThePoseMoveTheRay) {
  ParticleGrid g(SmallGrid());
  LaserRays r = Ray(1.0, 0);
  r.mount = {0.2, 0, 0};
  g.Integrate({0.05, 0.05, M_PI / 2}, r, 0.0);  // laser 0.2 m ahead of a robot facing +y
  EXPECT_GT(g.LogOdds(50, 62, 0), 0);           // the hit at (0.05, 1.25)
  EXPECT_LT(g.LogOdds(50, 52, 0), 0);
}

TEST(ParticleGrid, OccupiedEvidenceHalvesEveryHalfLifeAndFreeSpaceStays) {
  GridConfig c = SmallGrid();
  c.occupied_half_life_s = 10;
  ParticleGrid g(c);
  g.Integrate({0.05, 0.05, 0}, Ray(1.0, 0), 0.0);
  EXPECT_NEAR(g.LogOdds(60, 50, 10), 0.425, 1e-3);
  EXPECT_NEAR(g.LogOdds(60, 50, 20), 0.2125, 1e-3);
  EXPECT_NEAR(g.LogOdds(55, 50, 20), -0.4, 1e-3);
  // A new hit adds to the decayed value.
  g.Integrate({0.05, 0.05, 0}, Ray(1.0, 0), 10.0);
  EXPECT_NEAR(g.LogOdds(60, 50, 10), 0.425 + 0.85, 2e-3);
}

TEST(ParticleGrid, CellsBehindHitsReturnToUnknownAfterTheConfiguredCount) {
  ParticleGrid g(SmallGrid());                     // reset after 3 observations behind a hit
  g.Integrate({0.05, 0.05, 0}, Ray(1.0, 0), 0.0);  // a wall at cell 60
  ASSERT_GT(g.LogOdds(60, 50, 0), 0);
  // Something appears at cell 58: the old wall is now 0.2 m behind each hit.
  for (int scan = 1; scan <= 2; ++scan) g.Integrate({0.05, 0.05, 0}, Ray(0.8, 0), scan);
  EXPECT_GT(g.LogOdds(60, 50, 2), 0) << "two observations behind a hit: still known";
  EXPECT_LT(g.LogOdds(59, 50, 2), 0);  // free space behind the new obstacle is forgotten too
  g.Integrate({0.05, 0.05, 0}, Ray(0.8, 0), 3);
  EXPECT_EQ(g.LogOdds(60, 50, 3), 0.0) << "the third: unknown again";
  EXPECT_EQ(g.LogOdds(59, 50, 3), 0.0);
  EXPECT_EQ(g.LogOdds(61, 50, 3), 0.0);  // never observed: nothing to forget
  EXPECT_GT(g.LogOdds(58, 50, 3), 0);
  // A direct observation restarts the count.
  g.Integrate({0.05, 0.05, 0}, Ray(1.0, 0), 4);
  g.Integrate({0.05, 0.05, 0}, Ray(0.8, 0), 5);
  g.Integrate({0.05, 0.05, 0}, Ray(0.8, 0), 6);
  EXPECT_GT(g.LogOdds(60, 50, 6), 0);
}

TEST(ParticleGrid, CopiesShareTilesUntilOneWrites) {
  ParticleGrid a(SmallGrid());
  a.Integrate({0.05, 0.05, 0}, Ray(1.0, 0), 0.0);   // cells 50..60 of row 50: tile (3, 3) of 16 x 16
  a.Integrate({0.05, 0.05, 0}, Ray(-3.0, 0), 0.0);  // cells 20..50: tiles (1, 3), (2, 3), (3, 3)
  ASSERT_EQ(a.tiles(), 3u);
  ParticleGrid b = a;
  EXPECT_EQ(a.unshared_tiles(), 0u);
  b.Integrate({0.05, 0.05, 0}, Ray(1.0, 0), 1.0);  // touches tile (3, 3) only
  EXPECT_EQ(b.unshared_tiles(), 1u);
  EXPECT_EQ(a.unshared_tiles(), 1u);
  EXPECT_NEAR(a.LogOdds(60, 50, 1), 0.85, 1e-3);  // the original is unchanged
  EXPECT_NEAR(b.LogOdds(60, 50, 1), 1.7, 1e-3);
  EXPECT_NEAR(b.LogOdds(25, 50, 1), -0.4, 1e-3);  // the shared tile reads the same through both
}

TEST(ParticleGrid, BadOptionsAreNamed) {
  GridConfig c = SmallGrid();
  c.log_odds_miss = 0.4;
  try {
    c.Validate();
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grid.log_odds_miss"), std::string::npos) << e.what();
  }
  c = SmallGrid();
  c.behind_hit_reset_count = 0;
  EXPECT_THROW(ParticleGrid{c}, std::invalid_argument);
}

TEST(FastSlamGrid, TheBestParticleMapsTheSyntheticRoom) {
  // The 8 m x 6 m room, driven around with mildly noisy odometry and no landmarks: the best
  // particle's occupied cells lie on the room's walls, and its free cells inside it.
  const auto room = tinyslam::testing::Room();
  FastSlamConfig config;
  config.particles = 30;
  config.seed = 3;
  config.alphas = {0.001, 0.001, 0.001, 0.001};
  config.grid.enabled = true;
  config.grid.resolution_m = 0.1;
  config.grid.size_m = 20;
  config.grid.beams = 180;
  FastSlam slam(config);
  const grid::Pose2 start{2.0, 1.0, 0.0};
  slam.set_initial_pose(start);
  for (int step = 0; step <= 60; ++step) {
    // Along the bottom of the room, then up its right side.
    const grid::Pose2 truth =
        step <= 40 ? grid::Pose2{2.0 + 0.1 * step, 1.0, 0.0} : grid::Pose2{6.0, 1.0 + 0.1 * (step - 40), M_PI / 2};
    slam.Predict(grid::Between(start, truth));  // the odometry frame starts at the start pose
    const tinyslam::Scan scan = room.ScanFrom(truth, 360, 2 * M_PI * 359 / 360, 12.0);
    slam.AddScan(RaysOf(scan), step * 0.1);
  }
  const ParticleGrid& g = slam.best().grid;
  const std::vector<int8_t> cells = g.ToOccupancy(6.0);
  size_t occupied = 0, on_walls = 0, free = 0, free_inside = 0;
  for (int y = 0; y < g.width_cells(); ++y) {
    for (int x = 0; x < g.width_cells(); ++x) {
      const int8_t v = cells[static_cast<size_t>(y * g.width_cells() + x)];
      const double wx = g.origin_m().x_m + (x + 0.5) * 0.1, wy = g.origin_m().y_m + (y + 0.5) * 0.1;
      bool near_wall = false;  // within one world cell (0.2 m) of a '#'
      for (double dx : {-0.2, 0.0, 0.2}) {
        for (double dy : {-0.2, 0.0, 0.2}) {
          const int col = static_cast<int>(std::floor((wx + dx) / 0.2)),
                    row = static_cast<int>(std::floor((wy + dy) / 0.2));
          near_wall = near_wall || (col >= 0 && row >= 0 && col < 40 && row < 30 && room.Occupied(col, row));
        }
      }
      if (v >= 65) {
        ++occupied;
        on_walls += near_wall;
      } else if (v >= 0 && v <= 25) {
        ++free;
        free_inside += wx > 0 && wx < 8 && wy > 0 && wy < 6;
      }
    }
  }
  EXPECT_GT(occupied, 250u);  // the room's perimeter alone is 280 m / 0.1 m
  EXPECT_GT(static_cast<double>(on_walls) / static_cast<double>(occupied), 0.97) << on_walls << " of " << occupied;
  EXPECT_GT(free, 2500u);
  EXPECT_GT(static_cast<double>(free_inside) / static_cast<double>(free), 0.999);  // rays slip through corners
}

}  // namespace
}  // namespace ddslam::fastslam
