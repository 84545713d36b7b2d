#pragma once
// Median, p95 and max of a long run's update times in fixed memory.
#include <array>
#include <cstddef>
#include <cstdint>

namespace ddslam {

// Durations counted in logarithmic buckets 1 % wide from 0.1 us to 1000 s (9 KB, whatever the
// count): a quantile comes back within 1 % of the exact order statistic, the max exactly.
class DurationSummary {
 public:
  void Add(double seconds);
  size_t count() const { return count_; }
  double max_s() const { return max_s_; }
  // The q-quantile (0..1) by the nearest-rank rule on index q * (count - 1); 0 when empty.
  double Quantile(double q) const;

 private:
  static constexpr double kSmallest_s = 1e-7;
  static constexpr double kBucketRatio = 1.01;
  static constexpr size_t kBuckets = 2315;  // ln(1e10) / ln(1.01), rounded up
  static size_t BucketOf(double seconds);
  std::array<uint32_t, kBuckets> counts_{};
  size_t count_ = 0;
  double max_s_ = 0;
};

}  // namespace ddslam
