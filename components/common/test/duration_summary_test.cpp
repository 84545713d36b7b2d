// DurationSummary against exact order statistics of the same seeded samples.
#include "common/duration_summary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace ddslam {
namespace {

double ExactQuantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

TEST(DurationSummary, QuantilesWithinOnePercentOfTheExactOrderStatistics) {
  std::mt19937 rng(20261218);
  std::lognormal_distribution<double> took_s(std::log(2e-3), 0.8);  // update times around 2 ms
  std::vector<double> samples;
  DurationSummary summary;
  for (int i = 0; i < 100000; ++i) {
    samples.push_back(took_s(rng));
    summary.Add(samples.back());
  }
  EXPECT_EQ(summary.count(), samples.size());
  EXPECT_EQ(summary.max_s(), *std::max_element(samples.begin(), samples.end()));
  for (double q : {0.0, 0.1, 0.5, 0.95, 0.99}) {
    const double exact = ExactQuantile(samples, q);
    EXPECT_NEAR(summary.Quantile(q), exact, 0.01 * exact) << "q = " << q;
  }
  EXPECT_EQ(summary.Quantile(1.0), summary.max_s());
}

TEST(DurationSummary, EmptyZeroAndOutOfRangeValues) {
  DurationSummary summary;
  EXPECT_EQ(summary.Quantile(0.5), 0.0);
  summary.Add(0.0);
  summary.Add(-1.0);                                      // not a duration: ignored
  summary.Add(std::numeric_limits<double>::quiet_NaN());  // ignored
  EXPECT_EQ(summary.count(), 1u);
  EXPECT_EQ(summary.Quantile(0.5), 0.0);
  summary.Add(5000.0);  // beyond the last bucket: counted there, the max exact
  EXPECT_EQ(summary.count(), 2u);
  EXPECT_EQ(summary.max_s(), 5000.0);
  EXPECT_EQ(summary.Quantile(1.0), 5000.0);
}

}  // namespace
}  // namespace ddslam
