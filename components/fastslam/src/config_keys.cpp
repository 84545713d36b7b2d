// The FastSLAM parameters declared once: every range and rule here is what loading and Validate check.
#include "fastslam/config_keys.hpp"

#include <cmath>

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

const keys::KeySet<ExistenceConfig>& ExistenceKeys() {
  using E = ExistenceConfig;
  static const auto keys =
      keys::KeySet<E>()
          .Choice("mode", &E::mode, {{"auto", E::Mode::kAuto}, {"on", E::Mode::kOn}, {"off", E::Mode::kOff}},
                  "Landmark existence counters: auto is on with association ml, off with known.")
          .Number("max_count", &E::max_count, Range::Closed(1, 1000000), "",
                  "The counter rises no further: a landmark gone leaves after max_count / p_D misses.")
          .Number("new_count", &E::new_count, Range::Closed(0, 1000000), "", "A new landmark's counter.")
          .Number("detection_probability", &E::detection_probability, Range::Closed(0.0, 1.0), "",
                  "What a miss costs the counter (p_D); 0: measured, mapped landmarks seen / expected in view.")
          .Number("range_m", &E::range_m, Range::Closed(0.0, 1e6), "m",
                  "The sensor's range for 'expected in view'; 0: the largest range sighted so far.")
          .Number("fov_rad", &E::fov_rad, Range::Closed(0.0, 2 * M_PI), "rad",
                  "The sensor's field of view, symmetric; 0: the span of the bearings sighted so far.")
          .Number("view_fraction", &E::view_fraction, Range::Closed(0.0, 1.0), "",
                  "Only landmarks within this fraction of the range and the field of view are expected.")
          .Require("new_count", "must be at most max_count", [](const E& e) { return e.new_count <= e.max_count; });
  return keys;
}

const keys::KeySet<FastSlamConfig>& FastSlamKeys() {
  using F = FastSlamConfig;
  static const auto keys =
      keys::KeySet<F>()
          .Number("particles", &F::particles, Range::Closed(1, 1000000), "", "M, the number of particles.")
          .Choice("association", &F::association,
                  {{"known", Association::kKnown}, {"ml", Association::kMaximumLikelihood}},
                  "known: a sighting is of the landmark its marker id names; ml: per particle, of the most likely "
                  "landmark (ids a hint, id_weight).")
          .Choice("proposal", &F::proposal, {{"fastslam1", Proposal::kFastSlam1}, {"fastslam2", Proposal::kFastSlam2}},
                  "fastslam1: poses drawn from the motion model; fastslam2: from it conditioned on the sightings.")
          .Number("new_landmark_mahalanobis2", &F::new_landmark_mahalanobis2, Range::Open(0.0, 1e6), "",
                  "ml: p0, the new-landmark likelihood, is an innovation's at this squared Mahalanobis distance.")
          .Number("id_weight", &F::id_weight, Range::Closed(0.0, 1.0), "",
                  "ml: how much the marker id's likelihood counts; 0: ids ignored.")
          .Number("id_error_probability", &F::id_error_probability, Range::Open(0.0, 0.5), "",
                  "ml: the chance a sighting's id is misread.")
          .Number("association_search_radius_m", &F::association_search_radius_m, Range::Open(0.0, 1e4), "m",
                  "ml: candidates lie within this of where a sighting puts its landmark.")
          .Number("association_cell_m", &F::association_cell_m, Range::Closed(0.01, 1e4), "m",
                  "ml: the cells of the landmarks' keys (landmark ids on /landmark_map are cell and slot).")
          .Section("existence", &F::existence, ExistenceKeys())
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
