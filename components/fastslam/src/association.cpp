// Data association and landmark existence (see association.hpp). Eq. A-numbers are this project's,
// docs/fastslam.md.
#include "fastslam/association.hpp"

#include <algorithm>
#include <cmath>

namespace ddslam::fastslam {

double IdLogLikelihood(const FastSlamConfig& config, int32_t label, uint32_t id) {
  if (config.id_weight == 0 || label == static_cast<int64_t>(id)) return 0.0;
  const double eps = config.id_error_probability;
  return config.id_weight * std::log(eps / (1.0 - eps));  // Eq. A2
}

double NewLandmarkLogLikelihood(const FastSlamConfig& config, const Eigen::Matrix2d& Q) {
  return -0.5 * config.new_landmark_mahalanobis2 - 0.5 * std::log((2.0 * M_PI * Q).determinant());  // Eq. A1
}

namespace {

// One candidate pairing of observation `k` with the landmark `key`.
struct Candidate {
  size_t k;
  uint32_t key;
  double log_likelihood, id_log_likelihood;
  double score() const { return log_likelihood + id_log_likelihood; }
};

}  // namespace

std::vector<Match> AssociateMaximumLikelihood(const FastSlamConfig& config, const LandmarkKeys& keys,
                                              const PoseGaussian& pose, const LandmarkMap& map,
                                              const std::vector<Observation>& observations,
                                              const std::vector<Eigen::Matrix2d>& noise,
                                              double largest_landmark_variance_m2) {
  std::vector<Match> matches(observations.size());
  std::vector<Candidate> candidates;
  const double g = config.new_landmark_mahalanobis2;
  const Eigen::Matrix3d& P = pose.covariance;
  for (size_t k = 0; k < observations.size(); ++k) {
    const Observation& z = observations[k];
    const double log_p0 = NewLandmarkLogLikelihood(config, noise[k]);
    matches[k].log_likelihood = log_p0;
    const Eigen::Vector2d implied = InverseMeasurement(pose.mean, z.range_m, z.bearing_rad);
    // Eq. A6: the implied point's spread from the sensor and the pose (the landmark's is added per candidate).
    const double r2 = z.range_m * z.range_m;
    const double spread_m2 = noise[k](0, 0) + r2 * noise[k](1, 1) + 2 * (P(0, 0) + P(1, 1) + r2 * P(2, 2));
    const double reach_m2 = 4 * g * (spread_m2 + largest_landmark_variance_m2);
    const double radius_m = std::min(config.association_search_radius_m, std::sqrt(reach_m2));
    keys.ForEachNear(map, implied, radius_m, [&](uint32_t key, const LandmarkEstimate& landmark) {
      const double d2 = (landmark.mean - implied).squaredNorm();
      if (d2 > radius_m * radius_m || d2 > 4 * g * (spread_m2 + landmark.covariance.trace())) return;
      const ProposalFit fit = FitUnderGaussian(pose, landmark, z, noise[k]);
      const Candidate c{k, key, fit.log_likelihood, IdLogLikelihood(config, landmark.label, z.id)};
      // Eq. A3: only pairings likelier than a new landmark (p0, whose id term is 0).
      if (c.score() >= log_p0) candidates.push_back(c);
    });
  }
  // The likeliest pairs first; ties by observation and key, so that the order is the same everywhere.
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.score() != b.score()) return a.score() > b.score();
    return a.k != b.k ? a.k < b.k : a.key < b.key;
  });
  std::vector<uint32_t> taken;
  for (const Candidate& c : candidates) {
    if (matches[c.k].key != Match::kNewLandmark || std::count(taken.begin(), taken.end(), c.key) > 0) continue;
    matches[c.k] = {c.key, c.log_likelihood, c.id_log_likelihood};
    taken.push_back(c.key);
  }
  return matches;
}

std::vector<Match> AssociateKnown(const LandmarkMap& map, const std::vector<Observation>& observations) {
  std::vector<Match> matches(observations.size());
  for (size_t k = 0; k < observations.size(); ++k) {
    if (map.Find(observations[k].id) != nullptr) matches[k].key = observations[k].id;
  }
  return matches;
}

void SensorReach::Observe(const Observation& z) {
  measured_.max_range_m = std::max(measured_.max_range_m, z.range_m);
  measured_.min_bearing_rad = std::min(measured_.min_bearing_rad, z.bearing_rad);
  measured_.max_bearing_rad = std::max(measured_.max_bearing_rad, z.bearing_rad);
}

bool SensorReach::ExpectedInView(const grid::Pose2& x, const Eigen::Vector2d& m) const {
  const double view_m = view_range_m();
  if ((m - Eigen::Vector2d(x.x_m, x.y_m)).squaredNorm() > view_m * view_m) return false;  // before the atan2
  const Eigen::Vector2d rb = PredictMeasurement(x, m);
  const double fraction = config_.view_fraction;
  if (config_.fov_rad > 0) return std::abs(rb(1)) <= fraction * config_.fov_rad / 2;
  return rb(1) >= fraction * measured_.min_bearing_rad && rb(1) <= fraction * measured_.max_bearing_rad;
}

double SensorReach::detection_probability() const {
  if (config_.detection_probability > 0) return config_.detection_probability;
  constexpr double kPriorFrames = 20, kPrior = 0.5;
  return (static_cast<double>(measured_.seen_in_view) + kPrior * kPriorFrames) /
         (static_cast<double>(measured_.expected_in_view) + kPriorFrames);  // Eq. A5
}

ExistenceCount DecayUnseen(const LandmarkKeys* keys, const SensorReach& reach, const grid::Pose2& x,
                           const std::vector<uint32_t>& matched, const std::vector<uint32_t>& created,
                           LandmarkMap& map) {
  ExistenceCount count;
  const double range_m = reach.view_range_m();
  if (!(range_m > 0)) return count;
  const auto holds = [](const std::vector<uint32_t>& list, uint32_t key) {
    return std::find(list.begin(), list.end(), key) != list.end();
  };
  std::vector<std::pair<uint32_t, LandmarkEstimate>> missed;
  const auto consider = [&](uint32_t key, const LandmarkEstimate& landmark) {
    if (holds(created, key) || !reach.ExpectedInView(x, landmark.mean)) return;
    ++count.expected;
    if (holds(matched, key)) {
      ++count.seen;
    } else {
      missed.emplace_back(key, landmark);
    }
  };
  if (keys != nullptr) {
    keys->ForEachNear(map, Eigen::Vector2d(x.x_m, x.y_m), range_m, consider);
  } else {
    map.ForEach(consider);
  }
  const float miss_cost = static_cast<float>(reach.detection_probability());
  for (auto& [key, landmark] : missed) {
    landmark.existence -= miss_cost;  // Eq. A4
    if (landmark.existence < 0) {
      map.Erase(key);
      ++count.removed;
    } else {
      map.Set(key, landmark);
    }
  }
  return count;
}

void CountSighting(LandmarkEstimate& landmark, uint32_t id, int max_count) {
  landmark.existence = std::min(landmark.existence + 1.0f, static_cast<float>(max_count));
  if (landmark.label == static_cast<int64_t>(id)) {
    ++landmark.label_votes;
  } else if (landmark.label_votes <= 1) {
    landmark.label = static_cast<int32_t>(id);
    landmark.label_votes = 1;
  } else {
    --landmark.label_votes;
  }
}

}  // namespace ddslam::fastslam
