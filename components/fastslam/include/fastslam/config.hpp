#pragma once
// Parameters of the FastSLAM backend (units in the names); config/fastslam.yaml lists every key.
#include <array>
#include <cstdint>

#include "fastslam/particle_grid.hpp"

namespace ddslam::fastslam {

struct FastSlamConfig {
  int particles = 30;  // M (paper: 30)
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
};

}  // namespace ddslam::fastslam
