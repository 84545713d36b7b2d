// The tinySLAM improvements paper, Table II: one partially occupied cell observed 12 times, a hit
// (0.95) for each beam that meets its occupied part and a miss (0.01) otherwise.
#include "grid/cell_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ddslam::grid {
namespace {

constexpr float kHit = 0.95f;
constexpr float kMiss = 0.01f;
constexpr int kObservations = 12;

// The observation sequence for an actual occupancy: "forward" = hits first, "backward" = misses first.
std::vector<float> Sequence(double occupancy, bool hits_first) {
  const int hits = static_cast<int>(std::lround(occupancy * kObservations));
  std::vector<float> values;
  for (int i = 0; i < kObservations; ++i) {
    const bool hit = hits_first ? i < hits : i >= kObservations - hits;
    values.push_back(hit ? kHit : kMiss);
  }
  return values;
}

double Base(const std::vector<float>& values, float quality) {
  float p = 0.5f;
  for (float v : values) p = UpdateBaseCell(p, v, quality);
  return p;
}

double Modified(const std::vector<float>& values, float quality) {
  float mean = 0.5f;
  uint16_t count = 0;
  for (float v : values) mean = UpdateModifiedCell(mean, count, v, quality);
  return mean;
}

double Round3(double v) { return std::round(v * 1000.0) / 1000.0; }

struct Row {
  double occupancy;
  double base_forward, base_backward, modified;
};

TEST(CellModelTableII, BaseModelIsOrderDependentModifiedIsNot) {
  const std::vector<Row> table = {{0.25, 0.105, 0.502, 0.245}, {0.5, 0.225, 0.737, 0.48}, {0.75, 0.460, 0.858, 0.715}};
  for (const Row& row : table) {
    SCOPED_TRACE(row.occupancy);
    EXPECT_DOUBLE_EQ(Round3(Base(Sequence(row.occupancy, true), 0.2f)), row.base_forward);
    EXPECT_DOUBLE_EQ(Round3(Base(Sequence(row.occupancy, false), 0.2f)), row.base_backward);
    EXPECT_DOUBLE_EQ(Round3(Modified(Sequence(row.occupancy, true), 1.0f)), row.modified);
    EXPECT_DOUBLE_EQ(Round3(Modified(Sequence(row.occupancy, false), 1.0f)), row.modified);
  }
}

TEST(CellModel, EffectiveValuePullsLowQualityTowardsUnknown) {  // Eq. 2
  EXPECT_FLOAT_EQ(EffectiveValue(0.95f, 1.0f), 0.95f);
  EXPECT_FLOAT_EQ(EffectiveValue(0.95f, 0.0f), 0.5f);
  EXPECT_FLOAT_EQ(EffectiveValue(0.01f, 0.5f), 0.255f);
}

TEST(CellModel, ModifiedCellAveragesEffectiveValuesAtAnyQuality) {  // Eq. 2 inside the running mean
  // A hit and a miss at quality 0.6, a hit at quality 1: effective values 0.77, 0.206 and 0.95
  // (by hand: 0.5 + 0.45 x 0.6, 0.5 - 0.49 x 0.6), mean 0.642, in every order.
  const std::vector<std::pair<float, float>> observations = {{kHit, 0.6f}, {kMiss, 0.6f}, {kHit, 1.0f}};
  for (const std::vector<int>& order : {std::vector<int>{0, 1, 2}, {2, 1, 0}, {1, 2, 0}}) {
    float mean = 0.5f;
    uint16_t count = 0;
    for (int i : order) mean = UpdateModifiedCell(mean, count, observations[i].first, observations[i].second);
    EXPECT_NEAR(mean, 0.642f, 1e-6f);
    EXPECT_EQ(count, 3);
  }
  // One low-quality observation alone is its effective value, not the raw one.
  float mean = 0.5f;
  uint16_t count = 0;
  EXPECT_NEAR(UpdateModifiedCell(mean, count, kHit, 0.2f), 0.59f, 1e-6f);
}

TEST(CellModel, ModifiedCountSaturatesWithoutOverflow) {
  float mean = 0.5f;
  uint16_t count = 65534;
  mean = UpdateModifiedCell(mean, count, 0.95f, 1.0f);
  mean = UpdateModifiedCell(mean, count, 0.95f, 1.0f);
  EXPECT_EQ(count, 65535);
  EXPECT_GT(mean, 0.5f);
}

}  // namespace
}  // namespace ddslam::grid
