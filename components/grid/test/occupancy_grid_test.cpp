// Growth, lookup, interpolation, export and ray tracing of the occupancy grid.
#include "grid/occupancy_grid.hpp"

#include <gtest/gtest.h>

#include "grid/ray_trace.hpp"

namespace ddslam::grid {
namespace {

TEST(OccupancyGrid, CellsMapToWorldAndBack) {
  OccupancyGrid g(0.1, 10, 20, {-0.5, -1.0}, false);
  const Cell c = g.CellOf({0.04, 0.05});
  EXPECT_EQ(c.x, 5);
  EXPECT_EQ(c.y, 10);
  EXPECT_NEAR(g.CellCenter(c).x_m, 0.05, 1e-12);
  EXPECT_NEAR(g.CellCenter(c).y_m, 0.05, 1e-12);
  EXPECT_EQ(g.CellOf({-0.51, 0}).x, -1);
}

TEST(OccupancyGrid, GrowsKeepingContentInPlace) {
  OccupancyGrid g(0.05, 20, 20, {0, 0}, true);
  const Point2 p{0.52, 0.33};
  g.Observe(g.CellOf(p), 0.95f, 1.0f, CellModel::kModified);
  ASSERT_TRUE(g.EnsureContains({-3.0, 4.0}, 0.5));
  EXPECT_TRUE(g.Contains(g.CellOf({-3.5, 4.5})));
  EXPECT_FLOAT_EQ(g.Probability(g.CellOf(p)), 0.95f);
  EXPECT_EQ(g.Count(g.CellOf(p)), 1);
  EXPECT_FLOAT_EQ(g.Probability(g.CellOf({-3.0, 4.0})), 0.5f);
}

TEST(OccupancyGrid, FixedGridRefusesToGrow) {
  OccupancyGrid g(0.1, 10, 10, {0, 0}, false);
  EXPECT_FALSE(g.EnsureContains({5, 5}, 0));
  g.Observe({-1, 3}, 0.95f, 1.0f, CellModel::kBase);  // ignored, no crash
  EXPECT_EQ(g.width(), 10);
}

TEST(OccupancyGrid, BilinearInterpolationBetweenCentres) {
  OccupancyGrid g(1.0, 4, 4, {0, 0}, false);
  g.Observe({1, 1}, 1.0f, 1.0f, CellModel::kModified);  // p = 1 at centre (1.5, 1.5)
  EXPECT_NEAR(g.InterpolatedMatchValue({1.5, 1.5}), 1.0, 1e-9);
  EXPECT_NEAR(g.InterpolatedMatchValue({2.0, 1.5}), 0.75, 1e-9);
  EXPECT_NEAR(g.InterpolatedMatchValue({2.0, 2.0}), 0.625, 1e-9);
  EXPECT_NEAR(g.InterpolatedMatchValue({3.5, 3.5}), 0.5, 1e-9);
}

TEST(OccupancyGrid, UnknownCellsScoreTheirMatchValueButStayUnknown) {
  OccupancyGrid g(1.0, 4, 4, {0, 0}, false, 0.0f);
  g.Observe({1, 1}, 1.0f, 1.0f, CellModel::kModified);
  EXPECT_NEAR(g.InterpolatedMatchValue({2.0, 1.5}), 0.5, 1e-9);  // half-way to an unknown neighbour
  EXPECT_NEAR(g.InterpolatedMatchValue({3.5, 3.5}), 0.0, 1e-9);
  EXPECT_NEAR(g.InterpolatedMatchValue({-3.0, 1.5}), 0.0, 1e-9);  // outside the grid
  EXPECT_FLOAT_EQ(g.Probability({2, 2}), 0.5f);
  // The base model's first update of an unknown cell starts from 0.5, not from the match value.
  g.Observe({2, 2}, 1.0f, 0.2f, CellModel::kBase);
  EXPECT_FLOAT_EQ(g.Probability({2, 2}), 0.6f);
  EXPECT_EQ(g.ToOccupancyData()[static_cast<size_t>(2 * 4 + 3)], -1);
}

TEST(OccupancyGrid, ExportMarksUnobservedUnknown) {
  OccupancyGrid g(0.1, 3, 1, {0, 0}, false);
  g.Observe({0, 0}, 0.01f, 1.0f, CellModel::kModified);
  g.Observe({2, 0}, 0.95f, 1.0f, CellModel::kModified);
  EXPECT_EQ(g.ToOccupancyData(), (std::vector<int8_t>{1, -1, 95}));
  EXPECT_EQ(OccupancyGrid::kBytesPerCell, 6u);
}

TEST(RayTrace, VisitsEveryCellOnceFromStartToEnd) {
  std::vector<Cell> cells;
  TraceLine({0, 0}, {5, 2}, [&](Cell c) { cells.push_back(c); });
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells.front().x, 0);
  EXPECT_EQ(cells.back().x, 5);
  EXPECT_EQ(cells.back().y, 2);
  cells.clear();
  TraceLine({3, 3}, {3, -2}, [&](Cell c) { cells.push_back(c); });
  ASSERT_EQ(cells.size(), 6u);
  for (size_t i = 0; i < cells.size(); ++i) EXPECT_EQ(cells[i].y, 3 - static_cast<int>(i));
  cells.clear();
  TraceLine({1, 1}, {1, 1}, [&](Cell c) { cells.push_back(c); });
  EXPECT_EQ(cells.size(), 1u);
}

}  // namespace
}  // namespace ddslam::grid
