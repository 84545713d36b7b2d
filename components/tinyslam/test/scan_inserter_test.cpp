// Scan insertion: free cells, hits, REP 117 special values, blurring and the occupancy estimator.
#include "tinyslam/scan_inserter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ddslam::tinyslam {
namespace {

using grid::Cell;

Scan OneBeam(float range) {
  Scan s;
  s.angle_min_rad = 0;
  s.angle_increment_rad = 0.01;
  s.range_min_m = 0.1;
  s.range_max_m = 10;
  s.ranges_m = {range};
  return s;
}

MapConfig Modified() {
  MapConfig m;
  m.resolution_m = 0.1;
  return m;
}

TEST(ScanInserter, FreeAlongTheBeamOccupiedAtTheHit) {
  grid::OccupancyGrid g(0.1, 40, 40, {-2, -2}, false);
  const Scan s = OneBeam(1.0f);
  ScanInserter(Modified()).Insert(g, {0.05, 0.05, 0}, s, UsableReturns(s), 1.0f);
  EXPECT_NEAR(g.Probability(g.CellOf({0.55, 0.05})), 0.01f, 1e-6);
  EXPECT_NEAR(g.Probability(g.CellOf({1.05, 0.05})), 0.95f, 1e-6);
  EXPECT_EQ(g.Count(g.CellOf({1.15, 0.05})), 0);
  EXPECT_EQ(g.Count(g.CellOf({1.5, 0.05})), 0);  // beyond the hit: untouched
  EXPECT_EQ(g.Count(g.CellOf({0.05, 0.55})), 0);
}

TEST(ScanInserter, SpecialRangesAreNeverObstacles) {
  grid::OccupancyGrid g(0.1, 40, 40, {-2, -2}, false);
  const float inf = std::numeric_limits<float>::infinity();
  for (float r : {std::numeric_limits<float>::quiet_NaN(), inf, -inf, 0.05f, 12.0f}) {
    const Scan s = OneBeam(r);
    ScanInserter(Modified()).Insert(g, {0.05, 0.05, 0}, s, UsableReturns(s), 1.0f);
  }
  for (int x = 0; x < 40; ++x) EXPECT_EQ(g.Count({x, 20}), 0) << x;
  // With a no-return range, +Inf clears free space but sets no hit.
  MapConfig m = Modified();
  m.no_return_free_range_m = 1.0;
  const Scan s = OneBeam(inf);
  ScanInserter(m).Insert(g, {0.05, 0.05, 0}, s, UsableReturns(s), 1.0f);
  EXPECT_NEAR(g.Probability(g.CellOf({0.95, 0.05})), 0.01f, 1e-6);
  for (int x = 0; x < 40; ++x) EXPECT_LT(g.Probability({x, 20}), 0.5f + 1e-6f);
}

TEST(ScanInserter, BaseModelBlursTheObstacleOverTheHoleWidth) {
  grid::OccupancyGrid g(0.1, 40, 40, {-2, -2}, false);
  MapConfig m = Modified();
  m.cell_model = grid::CellModel::kBase;
  m.hole_width_m = 0.4;
  const Scan s = OneBeam(1.0f);
  ScanInserter(m).Insert(g, {0.0, 0.05, 0}, s, UsableReturns(s), 1.0f);
  // Cell centres at 0.95 and 1.05 are 0.05 from the hit: 0.95 - 0.94 * 0.25.
  EXPECT_NEAR(g.Probability(g.CellOf({1.05, 0.05})), 0.95 - 0.94 * 0.25, 1e-5);
  EXPECT_NEAR(g.Probability(g.CellOf({0.95, 0.05})), 0.95 - 0.94 * 0.25, 1e-5);
  EXPECT_NEAR(g.Probability(g.CellOf({1.15, 0.05})), 0.95 - 0.94 * 0.75, 1e-5);
  EXPECT_NEAR(g.Probability(g.CellOf({0.45, 0.05})), 0.01, 1e-6);  // before the hole: free
}

TEST(ScanInserter, EstimatorWeightsTheHitByTheOccupiedFraction) {
  MapConfig m = Modified();
  m.occupancy_estimator = true;
  for (const auto& [range, fraction] : {std::pair{1.05f, 0.5}, std::pair{1.025f, 0.75}, std::pair{1.075f, 0.25}}) {
    grid::OccupancyGrid g(0.1, 40, 40, {-2, -2}, false);
    const Scan s = OneBeam(range);
    ScanInserter(m).Insert(g, {0.0, 0.05, 0}, s, UsableReturns(s), 1.0f);
    EXPECT_NEAR(g.Probability(g.CellOf({1.05, 0.05})), 0.01 + 0.94 * fraction, 1e-5) << range;
  }
}

TEST(ScanInserter, EstimatorSetsThePeakOfTheBaseModelsBlur) {
  // Hit at 1.05 m, the centre of its cell: occupied fraction 0.5, so the peak is 0.01 + 0.94 * 0.5,
  // and the neighbours 0.1 m away along the beam (hole 0.4 m, half 0.2 m) get half of the peak's excess.
  MapConfig m = Modified();
  m.cell_model = grid::CellModel::kBase;
  m.hole_width_m = 0.4;
  m.occupancy_estimator = true;
  grid::OccupancyGrid g(0.1, 40, 40, {-2, -2}, false);
  const Scan s = OneBeam(1.05f);
  ScanInserter(m).Insert(g, {0.0, 0.05, 0}, s, UsableReturns(s), 1.0f);
  const double peak = 0.01 + 0.94 * 0.5;
  EXPECT_NEAR(g.Probability(g.CellOf({1.05, 0.05})), peak, 1e-5);
  EXPECT_NEAR(g.Probability(g.CellOf({1.15, 0.05})), peak - (peak - 0.01) * 0.5, 1e-5);
}

}  // namespace
}  // namespace ddslam::tinyslam
