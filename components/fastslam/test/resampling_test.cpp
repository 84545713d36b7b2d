// Weights, Neff and low-variance resampling with known weights.
#include "fastslam/resampling.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ddslam::fastslam {
namespace {

TEST(Resampling, WeightsFromLogsAndTheEffectiveSampleSize) {
  const auto w = NormalisedWeights({std::log(1.0), std::log(3.0), -1e6});  // the last underflows to 0
  EXPECT_NEAR(w[0], 0.25, 1e-12);
  EXPECT_NEAR(w[1], 0.75, 1e-12);
  EXPECT_NEAR(w[2], 0.0, 1e-12);
  EXPECT_NEAR(EffectiveSampleSize({0.25, 0.25, 0.25, 0.25}), 4.0, 1e-12);
  EXPECT_NEAR(EffectiveSampleSize({1.0, 0, 0, 0}), 1.0, 1e-12);
}

TEST(Resampling, LowVarianceKeepsMAndDrawsFloorOrCeilOfMw) {
  const std::vector<double> w{0.5, 0.125, 0.3, 0.075};
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    std::mt19937_64 rng(seed);
    const auto parents = LowVarianceResample(w, rng);
    ASSERT_EQ(parents.size(), 4u);
    std::vector<int> copies(4, 0);
    for (size_t p : parents) copies[p]++;
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_GE(copies[i], static_cast<int>(std::floor(4 * w[i]))) << "seed " << seed << " particle " << i;
      EXPECT_LE(copies[i], static_cast<int>(std::ceil(4 * w[i]))) << "seed " << seed << " particle " << i;
    }
    EXPECT_EQ(copies[0], 2);  // M w = 2 exactly
  }
  std::mt19937_64 rng(3);
  EXPECT_EQ(LowVarianceResample({0.0, 1.0, 0.0}, rng), (std::vector<size_t>{1, 1, 1}));
}

}  // namespace
}  // namespace ddslam::fastslam
