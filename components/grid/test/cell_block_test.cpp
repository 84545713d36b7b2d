// Cropping a grid's observed cells into a block and merging blocks back under rigid transforms.
#include "grid/cell_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace ddslam::grid {
namespace {

constexpr float kQuantum = 1.0f / 255.0f;  // a block keeps a probability to this

TEST(CellBlock, CropsToTheObservedCellsBoundingBox) {
  OccupancyGrid g(0.1, 20, 20, {-1.0, -1.0}, false);
  EXPECT_TRUE(CropObserved(g).empty());
  g.Observe({3, 4}, 0.9f, 1.0f, CellModel::kModified);
  g.Observe({10, 7}, 0.2f, 1.0f, CellModel::kModified);
  g.Observe({10, 7}, 0.2f, 1.0f, CellModel::kModified);
  const CellBlock b = CropObserved(g);
  ASSERT_EQ(b.width, 8);
  ASSERT_EQ(b.height, 4);
  EXPECT_NEAR(b.origin.x_m, -0.7, 1e-12);
  EXPECT_NEAR(b.origin.y_m, -0.6, 1e-12);
  EXPECT_EQ(b.count[0], 1);
  EXPECT_EQ(b.probability[0], 230);  // round(255 * 0.9)
  EXPECT_EQ(b.count[3 * 8 + 7], 2);
  EXPECT_EQ(b.probability[3 * 8 + 7], 51);  // round(255 * 0.2)
  size_t observed = 0;
  for (uint16_t n : b.count) observed += n > 0;
  EXPECT_EQ(observed, 2u);
  EXPECT_EQ(b.MemoryBytes(), 32u * 3u);
}

// A grid with `cells` random observations, modified model.
OccupancyGrid RandomGrid(uint32_t seed, int cells) {
  OccupancyGrid g(0.1, 40, 30, {-2.0, -1.5}, false);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(5, 34), y(3, 26);
  std::uniform_real_distribution<float> value(0.05f, 0.95f), quality(0.1f, 1.0f);
  for (int i = 0; i < cells; ++i) g.Observe({x(rng), y(rng)}, value(rng), quality(rng), CellModel::kModified);
  return g;
}

void ExpectSameCells(const OccupancyGrid& a, const OccupancyGrid& b, int dx, int dy, float tolerance) {
  size_t observed = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const Cell moved{x + dx, y + dy};
      ASSERT_EQ(a.Count({x, y}), b.Count(moved)) << "cell " << x << ", " << y;
      if (a.Count({x, y}) == 0) continue;
      ++observed;
      EXPECT_NEAR(a.Probability({x, y}), b.Probability(moved), tolerance) << "cell " << x << ", " << y;
    }
  }
  EXPECT_GT(observed, 100u);
}

TEST(CellBlock, MergedAtItsOwnFrameReproducesTheGrid) {
  const OccupancyGrid a = RandomGrid(1, 600);
  OccupancyGrid b(0.1, 40, 30, {-2.0, -1.5}, false);
  MergeBlock(b, {}, CropObserved(a));
  ExpectSameCells(a, b, 0, 0, kQuantum / 2 + 1e-6f);
}

TEST(CellBlock, MergedTranslatedByWholeCellsMovesEveryCell) {
  const OccupancyGrid a = RandomGrid(2, 600);
  OccupancyGrid b(0.1, 40, 30, {-2.0, -1.5}, false);
  MergeBlock(b, {0.3, -0.2, 0.0}, CropObserved(a));
  ExpectSameCells(a, b, 3, -2, kQuantum / 2 + 1e-6f);
}

TEST(CellBlock, MergedTurnedAQuarterTurnsEveryCell) {
  OccupancyGrid a(1.0, 3, 2, {0, 0}, false);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x)
      a.Observe({x, y}, 0.1f + 0.1f * static_cast<float>(3 * y + x), 1.0f, CellModel::kModified);
  }
  OccupancyGrid b(1.0, 10, 10, {-5, -5}, false);
  MergeBlock(b, {0, 0, M_PI / 2}, CropObserved(a));
  size_t observed = 0;
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x) observed += b.Count({x, y}) > 0;
  }
  EXPECT_EQ(observed, 6u);
  // Block cell (i, j), centre (i + 0.5, j + 0.5), turns to (-j - 0.5, i + 0.5): grid cell (4 - j, 5 + i).
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(b.Count({4 - j, 5 + i}), 1) << i << ", " << j;
      EXPECT_NEAR(b.Probability({4 - j, 5 + i}), a.Probability({i, j}), kQuantum);
    }
  }
}

TEST(CellBlock, MergingBlocksOfTheModifiedModelEqualsObservingEverything) {
  // The modified cell is the mean of its effective values: two halves merged are the whole.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> x(0, 19), y(0, 19);
  std::uniform_real_distribution<float> value(0.05f, 0.95f), quality(0.1f, 1.0f);
  OccupancyGrid first(0.05, 20, 20, {0, 0}, false), second(0.05, 20, 20, {0, 0}, false),
      whole(0.05, 20, 20, {0, 0}, false);
  for (int i = 0; i < 2000; ++i) {
    const Cell c{x(rng), y(rng)};
    const float v = value(rng), q = quality(rng);
    (i % 2 == 0 ? first : second).Observe(c, v, q, CellModel::kModified);
    whole.Observe(c, v, q, CellModel::kModified);
  }
  OccupancyGrid merged(0.05, 20, 20, {0, 0}, false);
  MergeBlock(merged, {}, CropObserved(first));
  MergeBlock(merged, {}, CropObserved(second));
  ExpectSameCells(whole, merged, 0, 0, kQuantum / 2 + 1e-5f);
}

TEST(CellBlock, AFixedGridDropsWhatFallsOutsideAndAGrowableOneGrows) {
  const OccupancyGrid a = RandomGrid(3, 300);
  const CellBlock block = CropObserved(a);
  OccupancyGrid fixed(0.1, 40, 30, {-2.0, -1.5}, false);
  MergeBlock(fixed, {100.0, 0.0, 0.3}, block);
  EXPECT_EQ(fixed.width(), 40);
  for (uint16_t n : fixed.count_cells()) ASSERT_EQ(n, 0);
  OccupancyGrid growable(0.1, 40, 30, {-2.0, -1.5}, true);
  MergeBlock(growable, {100.0, 0.0, 0.3}, block);
  EXPECT_TRUE(growable.Contains(growable.CellOf({100.0, 0.0})));
  size_t observed = 0, observations = 0, merged_observations = 0;
  for (uint16_t n : a.count_cells()) observations += n;
  for (uint16_t n : growable.count_cells()) {
    observed += n > 0;
    merged_observations += n;
  }
  // Nearest-cell resampling at 0.3 rad may take a block cell twice or skip one, never many.
  EXPECT_GT(observed, 200u);
  EXPECT_NEAR(static_cast<double>(merged_observations), static_cast<double>(observations), 0.15 * observations);
}

TEST(CellBlock, RefusesAnotherResolution) {
  const OccupancyGrid a = RandomGrid(4, 10);
  OccupancyGrid b(0.05, 10, 10, {0, 0}, true);
  EXPECT_THROW(MergeBlock(b, {}, CropObserved(a)), std::invalid_argument);
}

TEST(OccupancyGrid, MergeTakesTheCountWeightedMeanAndSaturates) {
  OccupancyGrid g(0.1, 4, 4, {0, 0}, false);
  g.Merge({1, 1}, 0.8f, 3);
  EXPECT_FLOAT_EQ(g.Probability({1, 1}), 0.8f);
  EXPECT_EQ(g.Count({1, 1}), 3);
  g.Merge({1, 1}, 0.4f, 1);
  EXPECT_FLOAT_EQ(g.Probability({1, 1}), 0.7f);
  EXPECT_EQ(g.Count({1, 1}), 4);
  g.Merge({1, 1}, 0.2f, 0);  // nothing to merge
  EXPECT_EQ(g.Count({1, 1}), 4);
  g.Merge({2, 2}, 0.9f, 65000);
  g.Merge({2, 2}, 0.1f, 65000);
  EXPECT_EQ(g.Count({2, 2}), 65535);
  EXPECT_NEAR(g.Probability({2, 2}), 0.5f, 1e-5f);
  g.Merge({9, 9}, 0.9f, 1);  // outside: ignored
}

}  // namespace
}  // namespace ddslam::grid
