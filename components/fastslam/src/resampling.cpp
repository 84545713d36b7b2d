// Weights and resampling (see resampling.hpp).
#include "fastslam/resampling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ddslam::fastslam {

std::vector<double> NormalisedWeights(const std::vector<double>& log_weights) {
  if (log_weights.empty()) return {};
  const double top = *std::max_element(log_weights.begin(), log_weights.end());
  std::vector<double> w(log_weights.size());
  double sum = 0;
  for (size_t i = 0; i < w.size(); ++i) sum += w[i] = std::exp(log_weights[i] - top);
  for (double& v : w) v /= sum;
  return w;
}

double EffectiveSampleSize(const std::vector<double>& weights) {
  double squares = 0;
  for (double w : weights) squares += w * w;
  return squares > 0 ? 1.0 / squares : 0.0;
}

std::vector<size_t> LowVarianceResample(const std::vector<double>& weights, std::mt19937_64& rng) {
  const size_t M = weights.size();
  if (M == 0) throw std::invalid_argument("resampling needs particles");
  std::vector<size_t> parents;
  parents.reserve(M);
  const double step = 1.0 / static_cast<double>(M);
  const double r = std::uniform_real_distribution<double>(0.0, step)(rng);
  double cumulative = weights[0];
  size_t i = 0;
  for (size_t m = 0; m < M; ++m) {
    const double u = r + static_cast<double>(m) * step;
    while (u > cumulative && i + 1 < M) cumulative += weights[++i];
    parents.push_back(i);
  }
  return parents;
}

}  // namespace ddslam::fastslam
