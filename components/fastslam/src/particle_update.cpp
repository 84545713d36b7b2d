// One particle's update with unknown association or the FastSLAM 2.0 proposal (see fast_slam.hpp).
#include <algorithm>

#include "fastslam/association.hpp"
#include "fastslam/fast_slam.hpp"
#include "fastslam/proposal.hpp"

namespace ddslam::fastslam {

std::optional<uint32_t> FastSlam::AddLandmark(Particle& p, const Observation& z, const Eigen::Matrix2d& Q) {
  LandmarkEstimate e = InitialiseLandmark(p.pose, z, Q, config_.initial_landmark_variance_m2);
  largest_landmark_variance_m2_ = std::max(largest_landmark_variance_m2_, e.covariance.trace());
  e.label = static_cast<int32_t>(z.id);
  e.label_votes = 1;
  e.existence = static_cast<float>(config_.existence.new_count);
  uint32_t key = z.id;
  if (config_.association == Association::kMaximumLikelihood) {
    const std::optional<uint32_t> free = keys_.FreeKey(p.landmarks, e.mean);
    if (!free) return std::nullopt;
    key = *free;
  }
  p.landmarks.Set(key, e);
  return key;
}

void FastSlam::UpdateParticle(Particle& p, const std::vector<Observation>& observations,
                              const std::vector<Eigen::Matrix2d>& noise) {
  const bool ml = config_.association == Association::kMaximumLikelihood;
  const bool fastslam2 = config_.proposal == Proposal::kFastSlam2;
  PoseGaussian pose{p.pose, fastslam2 ? p.motion_covariance : Eigen::Matrix3d::Zero()};
  const std::vector<Match> matches = ml ? AssociateMaximumLikelihood(config_, keys_, pose, p.landmarks, observations,
                                                                     noise, largest_landmark_variance_m2_)
                                        : AssociateKnown(p.landmarks, observations);
  const double gate = config_.outlier_gate_mahalanobis2;
  // Known association's outlier gate (as in FastSLAM 1.0's): such a sighting updates nothing.
  std::vector<bool> outlier(observations.size(), false);
  if (fastslam2) {
    // Eqs. P2-P5: the pose Gaussian conditioned on each mapped sighting in turn, then drawn.
    for (size_t k = 0; k < observations.size(); ++k) {
      if (matches[k].key == Match::kNewLandmark) continue;
      const LandmarkEstimate& landmark = *p.landmarks.Find(matches[k].key);
      if (!ml && gate > 0) {
        const ProposalFit fit = FitUnderGaussian(pose, landmark, observations[k], noise[k]);
        if (fit.mahalanobis2 > gate) {
          outlier[k] = true;
          p.log_weight += -0.5 * gate + fit.log_normaliser;  // bounded penalty, as FastSLAM 1.0's
          continue;
        }
      }
      p.log_weight += ConditionOnObservation(pose, landmark, observations[k], noise[k]) + matches[k].id_log_likelihood;
    }
    p.pose = SamplePose(pose, rng_);
    p.motion_covariance.setZero();
  }
  std::vector<uint32_t> matched, created;
  for (size_t k = 0; k < observations.size(); ++k) {
    const Observation& z = observations[k];
    const Match& match = matches[k];
    if (match.key == Match::kNewLandmark) {
      // ml: every particle decides for itself, so p0 weighs in (known: the same factor for all, left out).
      if (ml) p.log_weight += match.log_likelihood;
      const std::optional<uint32_t> key = AddLandmark(p, z, noise[k]);
      if (key) created.push_back(*key);
      ++(key ? association_stats_.new_landmarks : association_stats_.full_cells);
      continue;
    }
    if (outlier[k]) continue;
    const EkfUpdate u = UpdateLandmark(p.pose, *p.landmarks.Find(match.key), z, noise[k]);
    if (!fastslam2) {
      if (!ml && gate > 0 && u.mahalanobis2 > gate) {
        p.log_weight += -0.5 * gate + u.log_normaliser;
        continue;
      }
      p.log_weight += u.log_likelihood + match.id_log_likelihood;
    }
    LandmarkEstimate updated = u.estimate;
    ++association_stats_.associated;
    if (updated.label >= 0 && updated.label != static_cast<int64_t>(z.id)) ++association_stats_.label_mismatches;
    CountSighting(updated, z.id, config_.existence.max_count);
    p.landmarks.Set(match.key, updated);
    matched.push_back(match.key);
  }
  if (config_.existence_enabled()) {
    const ExistenceCount count = DecayUnseen(ml ? &keys_ : nullptr, reach_, p.pose, matched, created, p.landmarks);
    association_stats_.removed_landmarks += count.removed;
    frame_detections_.expected += count.expected;
    frame_detections_.seen += count.seen;
  }
}

}  // namespace ddslam::fastslam
