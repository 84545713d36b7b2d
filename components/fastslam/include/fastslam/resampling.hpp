#pragma once
// Particle weights and low-variance resampling (Thrun, Burgard, Fox, Table 4.4).
#include <random>
#include <vector>

namespace ddslam::fastslam {

// Normalised weights exp(l_i - max l) / sum, from log weights (stable for very small likelihoods).
std::vector<double> NormalisedWeights(const std::vector<double>& log_weights);

// The effective sample size Neff = 1 / sum(w_i^2) of normalised weights.
double EffectiveSampleSize(const std::vector<double>& weights);

// Low-variance (systematic) resampling: one random offset r in [0, 1/M), then the particles at
// r + m / M of the cumulative weight, m = 0..M-1. Each particle i is drawn floor(M w_i) or
// ceil(M w_i) times. Returns the M parent indices in increasing order.
std::vector<size_t> LowVarianceResample(const std::vector<double>& weights, std::mt19937_64& rng);

}  // namespace ddslam::fastslam
