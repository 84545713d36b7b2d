#pragma once
// Per-particle data association for FastSLAM with unknown correspondences (Montemerlo et al. 2003;
// Probabilistic Robotics Table 13.2): each observation of a frame is of the most likely landmark of
// the particle's map, or of a new one when no landmark's likelihood reaches p0; two observations of
// one frame never take one landmark (mutually exclusive, the likeliest pairs first). And the
// landmark existence counters that let spurious and moved landmarks leave the map.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "fastslam/config.hpp"
#include "fastslam/landmark_keys.hpp"
#include "fastslam/landmark_map.hpp"
#include "fastslam/models.hpp"
#include "fastslam/proposal.hpp"

namespace ddslam::fastslam {

// What an observation was associated with.
struct Match {
  static constexpr uint32_t kNewLandmark = UINT32_MAX;
  uint32_t key = kNewLandmark;
  double log_likelihood = 0;     // of the geometry (Eq. 21, or Eq. P5 under a pose Gaussian); new: log p0
  double id_log_likelihood = 0;  // the id hint's share, already weighted by id_weight
};

// The id hint, Eq. A2: log p(id | landmark) relative to a new landmark's (which takes any id as its
// own): 0 when the landmark's label is the id, log(eps / (1 - eps)) otherwise, times id_weight.
double IdLogLikelihood(const FastSlamConfig& config, int32_t label, uint32_t id);
// log p0, Eq. A1: the likelihood of an innovation at new_landmark_mahalanobis2 under Q alone.
double NewLandmarkLogLikelihood(const FastSlamConfig& config, const Eigen::Matrix2d& Q);

// Maximum-likelihood association of one frame in one particle (Eq. A3): candidates are the
// landmarks near where each observation puts its landmark (seen from the pose Gaussian's mean),
// scored by the geometry's log likelihood under the pose Gaussian plus the id hint; pairs taken
// greedily from the likeliest, an observation and a landmark at most once; what is left, new.
// Only landmarks that could pass p0 are scored: a candidate needs nu^T L^-1 nu <= g (the id term
// and L >= Q only lower its score), which to first order bounds its distance from the implied
// point by g * trace(C), C the implied point's covariance (Eq. A6); the search looks within twice
// that (for the linearisation), with `largest_landmark_variance_m2` (the largest trace of any
// landmark's covariance) for the landmarks it has not yet seen, and at most association_search_radius_m.
std::vector<Match> AssociateMaximumLikelihood(const FastSlamConfig& config, const LandmarkKeys& keys,
                                              const PoseGaussian& pose, const LandmarkMap& map,
                                              const std::vector<Observation>& observations,
                                              const std::vector<Eigen::Matrix2d>& noise,
                                              double largest_landmark_variance_m2);

// Known association: the landmark with the observation's id, if the map holds it (the weight is
// the update's, not the match's: log_likelihood is left 0).
std::vector<Match> AssociateKnown(const LandmarkMap& map, const std::vector<Observation>& observations);

// The sensor's reach, where a landmark is expected in view: configured, or grown from the sightings.
class SensorReach {
 public:
  explicit SensorReach(const ExistenceConfig& config) : config_(config) {}
  void Observe(const Observation& z);
  // Whether a landmark at `m` would be seen from `x` (within view_fraction of the reach).
  bool ExpectedInView(const grid::Pose2& x, const Eigen::Vector2d& m) const;
  double range_m() const { return config_.range_m > 0 ? config_.range_m : measured_.max_range_m; }
  // Landmarks farther than this are never expected in view (view_fraction of the range).
  double view_range_m() const { return config_.view_fraction * range_m(); }
  // p_D, Eq. A5: configured, or the mapped landmarks expected in view that were seen, from a prior.
  double detection_probability() const;
  void CountDetections(uint64_t expected, uint64_t seen) {
    measured_.expected_in_view += expected;
    measured_.seen_in_view += seen;
  }
  // What it has measured, for checkpoints.
  struct Measured {
    double max_range_m = 0;
    double min_bearing_rad = 0, max_bearing_rad = 0;
    uint64_t expected_in_view = 0, seen_in_view = 0;
  };
  const Measured& measured() const { return measured_; }
  void Restore(const Measured& measured) { measured_ = measured; }

 private:
  ExistenceConfig config_;
  Measured measured_;
};

// What one frame's existence update found.
struct ExistenceCount {
  size_t removed = 0;
  uint64_t expected = 0, seen = 0;  // mapped landmarks expected in view, and of them seen (for p_D)
};
// Eq. A4: every landmark expected in view from `x`, neither `matched` nor `created` this frame,
// loses p_D, and leaves the map below zero. `keys`: the map's keys are cells (association ml), so
// only the cells in reach are looked at; null: every landmark is (marker ids as keys).
ExistenceCount DecayUnseen(const LandmarkKeys* keys, const SensorReach& reach, const grid::Pose2& x,
                           const std::vector<uint32_t>& matched, const std::vector<uint32_t>& created,
                           LandmarkMap& map);

// A sighting of `id` counted into a landmark's label vote (Boyer-Moore majority) and its existence.
void CountSighting(LandmarkEstimate& landmark, uint32_t id, int max_count);

}  // namespace ddslam::fastslam
