#pragma once
// Parameters of the FastSLAM backend (units in the names); config/fastslam.yaml lists every key.
#include <array>
#include <cstdint>

#include "fastslam/particle_grid.hpp"

namespace ddslam::fastslam {

// Which landmark an observation is of: its marker id (known), or per particle the most likely
// landmark of that particle's map (ml: maximum likelihood, Montemerlo et al. 2003).
enum class Association { kKnown, kMaximumLikelihood };
// Where a particle's pose is drawn from: the motion model (FastSLAM 1.0), or the motion model
// conditioned on the observations (FastSLAM 2.0, proposal.hpp).
enum class Proposal { kFastSlam1, kFastSlam2 };

// Landmark existence (association: ml): a counter per landmark, up by 1 when seen, down by the
// sensor's detection probability when expected in view and missed (a detector that misses often
// says little by a miss); below zero the landmark leaves the map (spurious or moved landmarks).
struct ExistenceConfig {
  enum class Mode { kAuto, kOn, kOff };
  Mode mode = Mode::kAuto;  // auto: on with association ml, off with known
  int max_count = 50;       // the counter stops rising here: a landmark gone leaves after max_count / p_D misses
  int new_count = 1;        // a new landmark's counter
  // The detection probability p_D: 0 measures it (mapped landmarks seen / expected in view, over
  // every particle, from a prior of 0.5 worth 20 frames); else this.
  // The sensor's reach, where a landmark is expected in view: 0 measures it from the data (the
  // largest range and the span of bearings of every sighting so far).
  double detection_probability = 0;
  double range_m = 0;
  double fov_rad = 0;          // symmetric about the x axis; 0: measured
  double view_fraction = 0.5;  // only landmarks within this fraction of the reach (range and bearing) count
};

struct FastSlamConfig {
  int particles = 30;  // M (paper: 30)
  Association association = Association::kKnown;
  Proposal proposal = Proposal::kFastSlam1;
  // association ml: a new landmark when no landmark's likelihood reaches p0 = the likelihood of an
  // innovation at this squared Mahalanobis distance under Q (25: 5 sigma; measured best on MRCLAM, docs/fastslam.md).
  double new_landmark_mahalanobis2 = 25.0;
  // association ml: the marker id as a hint: it is misread with id_error_probability, and its log
  // likelihood weighs in times id_weight (0: ids ignored; 1: the id is one more measurement).
  double id_weight = 1.0;
  double id_error_probability = 0.05;
  // association ml: landmarks farther than this from where an observation puts its landmark are not candidates.
  double association_search_radius_m = 3.0;
  double association_cell_m = 2.0;  // the side of the cells of the landmarks' keys (landmark_keys.hpp)
  ExistenceConfig existence;
  // sample_motion_model_odometry noise (paper Eqs. 8-17): alpha1 rot<-rot, alpha2 rot<-trans,
  // alpha3 trans<-trans, alpha4 trans<-rot; variances are alpha * (motion)^2.
  std::array<double, 4> alphas{0.00008, 0.00008, 0.00001, 0.00001};
  // Measurement noise Q = diag(range variance m^2, bearing variance rad^2) (paper: 0.7 on the diagonal).
  double range_variance_m2 = 0.7;
  double bearing_variance_rad2 = 0.7;
  // Per-sighting noise: when set, an observation that carries its own covariance (the aruco
  // process sends one) is weighed with it, floored at `observation_variance_floor` times Q; others use Q.
  bool use_observation_covariance = false;
  double observation_variance_floor = 0.0;
  // A new landmark's covariance: the inverse measurement model's, but at least this (m^2) per axis.
  double initial_landmark_variance_m2 = 0.0;
  // Outlier gate: an observation whose innovation has nu^T S^-1 nu above this (chi-square, 2 degrees
  // of freedom; 13.8 = 99.9 %) does not update that particle's landmark, and weighs the particle as
  // if it were at the gate. 0 switches the gate off.
  double outlier_gate_mahalanobis2 = 0.0;
  // Resample when Neff = 1 / sum(w^2) < resample_threshold * M (paper: M / 2).
  double resample_threshold = 0.5;
  uint64_t seed = 1;
  GridConfig grid;  // the optional per-particle occupancy grid

  // Throws std::invalid_argument naming the key.
  void Validate() const;
  bool existence_enabled() const {
    return existence.mode == ExistenceConfig::Mode::kOn ||
           (existence.mode == ExistenceConfig::Mode::kAuto && association == Association::kMaximumLikelihood);
  }
};

}  // namespace ddslam::fastslam
