// The FastSLAM parameters declared once: every range and rule here is what loading and Validate check.
#include "fastslam/config_keys.hpp"

namespace ddslam::fastslam {

using keys::Range;

const keys::KeySet<GridConfig>& GridKeys() {
  using G = GridConfig;
  static const auto keys =
      keys::KeySet<G>()
          .Flag("enabled", &G::enabled,
                "The per-particle occupancy grid (paper section III-D; needs /scan); /map is the best particle's.")
          .Number("resolution_m", &G::resolution_m, Range::Closed(1e-3, 10.0), "m", "Side of a grid cell.")
          .Number("size_m", &G::size_m, Range::Closed(1e-3, 2000.0), "m",
                  "Side of the square grid, centred on the map origin.")
          .Number("log_odds_hit", &G::log_odds_hit, Range::Open(0.0, 32.0), "", "Log odds a return adds to its cell.")
          .Number("log_odds_miss", &G::log_odds_miss, Range::Open(-32.0, 0.0), "",
                  "Log odds a beam adds to each cell it crosses.")
          .Number("log_odds_limit", &G::log_odds_limit, Range::Open(0.0, 32.0), "", "|log odds| is clamped to this.")
          .Number("occupied_half_life_s", &G::occupied_half_life_s, Range::Closed(0.0, 1e9), "s",
                  "Occupied evidence halves over this much data time; 0: no decay.")
          .Number("behind_hit_depth_m", &G::behind_hit_depth_m, Range::Closed(0.0, 100.0), "m",
                  "Cells this far beyond a return count as behind it ...")
          .Number("behind_hit_reset_count", &G::behind_hit_reset_count, Range::Closed(1, 65535), "",
                  "... and become unknown after this many such observations.")
          .Number("beams", &G::beams, Range::Closed(1, 100000), "", "Beams of each scan used, evenly spread.")
          .Number("update_every_n_scans", &G::update_every_n_scans, Range::Closed(1, 100000), "",
                  "The grids are updated with every n-th scan.")
          .Require("size_m", "must be at least one cell", [](const G& g) { return g.size_m >= g.resolution_m; })
          .Require("size_m", "more than 20000 cells a side",
                   [](const G& g) { return g.size_m / g.resolution_m <= 20000; });
  return keys;
}

const keys::KeySet<FastSlamConfig>& FastSlamKeys() {
  using F = FastSlamConfig;
  static const auto keys =
      keys::KeySet<F>()
          .Number("particles", &F::particles, Range::Closed(1, 1000000), "", "M, the number of particles.")
          .Numbers("alphas", &F::alphas, Range::AtLeast(0.0), "",
                   "sample_motion_model_odometry: rot<-rot, rot<-trans, trans<-trans, trans<-rot (paper Eqs. 8-17).")
          .Number("range_variance_m2", &F::range_variance_m2, Range::Closed(1e-12, 1e6), "m^2", "Q: range variance.")
          .Number("bearing_variance_rad2", &F::bearing_variance_rad2, Range::Closed(1e-12, 1e6), "rad^2",
                  "Q: bearing variance.")
          .Flag("use_observation_covariance", &F::use_observation_covariance,
                "A sighting's own covariance (aruco sends one) instead of Q; off: Q for all.")
          .Number("observation_variance_floor", &F::observation_variance_floor, Range::Closed(0.0, 1e6), "",
                  "A sighting's covariance is at least this times Q.")
          .Number("initial_landmark_variance_m2", &F::initial_landmark_variance_m2, Range::Closed(0.0, 1e6), "m^2",
                  "Floor of a new landmark's variance per axis.")
          .Number("outlier_gate_mahalanobis2", &F::outlier_gate_mahalanobis2, Range::Closed(0.0, 1e6), "",
                  "Innovations above this squared Mahalanobis distance update nothing (13.8: 99.9 %); 0: off.")
          .Number("resample_threshold", &F::resample_threshold, Range::Closed(0.0, 1.0), "",
                  "Resample when Neff < this * particles (paper: 0.5).")
          .Number("seed", &F::seed, Range::AtLeast(0), "", "Seed of the filter's random generator.")
          .Section("grid", &F::grid, GridKeys());
  return keys;
}

void FastSlamConfig::Validate() const { FastSlamKeys().Validate(*this); }
void GridConfig::Validate() const {
  if (auto why = GridKeys().FirstViolation(*this)) throw std::invalid_argument("grid." + *why);
}

}  // namespace ddslam::fastslam
