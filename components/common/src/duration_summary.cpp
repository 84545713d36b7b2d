// Fixed-memory duration quantiles (see duration_summary.hpp).
#include "common/duration_summary.hpp"

#include <algorithm>
#include <cmath>

namespace ddslam {

size_t DurationSummary::BucketOf(double seconds) {
  if (!(seconds > kSmallest_s)) return 0;
  const double index = std::log(seconds / kSmallest_s) / std::log(kBucketRatio);
  return std::min(kBuckets - 1, static_cast<size_t>(index));
}

void DurationSummary::Add(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return;
  ++counts_[BucketOf(seconds)];
  ++count_;
  max_s_ = std::max(max_s_, seconds);
}

double DurationSummary::Quantile(double q) const {
  if (count_ == 0) return 0.0;
  const size_t rank = static_cast<size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_ - 1));
  if (rank + 1 == count_) return max_s_;  // the largest value is known exactly
  size_t seen = 0;
  for (size_t b = 0; b < kBuckets; ++b) {
    seen += counts_[b];
    if (seen > rank) {
      // The bucket's geometric middle, but never above the largest value seen.
      const double middle_s = kSmallest_s * std::pow(kBucketRatio, static_cast<double>(b) + 0.5);
      return std::min(middle_s, max_s_);
    }
  }
  return max_s_;
}

}  // namespace ddslam
