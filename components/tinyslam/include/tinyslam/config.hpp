#pragma once
// Parameters of the tinySLAM backend (units in the names). Defaults are the ones the accuracy
// runs use; tinyslam/config_keys.hpp declares every key (ranges, units, docs).
#include <cstdint>
#include <string>

#include "grid/cell_model.hpp"
#include "odometry/gyro.hpp"

namespace ddslam::tinyslam {

// The map: resolution, extent and the cell model of paper section III.
struct MapConfig {
  double resolution_m = 0.1;
  bool growable = true;
  double initial_size_m = 20.0;  // square, centred on the first pose
  grid::CellModel cell_model = grid::CellModel::kModified;
  float occupied_value = 0.95f;
  float free_value = 0.01f;
  // Base model: the occupied value is spread over this width around each hit (tinySLAM's "hole").
  double hole_width_m = 0.2;
  // Dynamic occupancy estimator (paper section III-C): the hit cell's value follows the fraction of
  // its area beyond the normal to the beam.
  bool occupancy_estimator = false;
  // Quality of a scan inserted at the odometry pose, and of one the matcher corrected (section III:
  // a corrected pose is less certain, so its scan counts less).
  float insert_quality = 0.9f;
  float refined_insert_quality = 0.6f;
  // What a never-observed cell scores in the matcher. 0 (not 0.5): otherwise the matcher prefers
  // end points in unexplored space to end points next to the walls it has seen.
  float unknown_match_value = 0.0f;
  // A beam with no return (+Inf) marks free space up to this range; 0 disables it.
  double no_return_free_range_m = 0.0;
};

// The Monte-Carlo scan matcher (paper section III-A).
struct MatcherConfig {
  double sigma_xy_m = 0.1;
  double sigma_yaw_rad = 0.05;
  int max_iterations = 800;       // candidate poses tried per scan, in all
  int max_failed_attempts = 40;   // failures in a row before the search narrows
  int max_narrowings = 5;         // narrowings before the search ends
  double narrowing_factor = 0.5;  // sigma multiplier at each narrowing
  int match_beams = 270;          // the narrowest search scores about this many beams, evenly spread
  int coarse_match_beams = 90;    // ... and the wider searches before it about this many
  uint64_t seed = 1;
  // Weak odometry prior: the searched objective is score - xy * d_xy^2 - yaw * d_yaw^2, measured from
  // the odometry prediction. Without it the walk drifts along corridors, where the score is flat.
  double odometry_prior_xy_per_m2 = 1.0;
  double odometry_prior_yaw_per_rad2 = 0.3;
  // Optional coarse search before the Monte-Carlo walk, for odometry whose heading error between
  // scans exceeds what the walk recovers (Intel's raw odometry: p99 25 degrees): every combination
  // of the yaw offsets in +-window at the step with the x/y offsets in +-window at the step, scored
  // on about coarse_sweep_beams beams; the walk starts from the best. A 0 window sweeps nothing
  // in that dimension; both 0 switch the sweep off.
  double coarse_yaw_window_rad = 0.6;
  double coarse_yaw_step_rad = 0.035;
  double coarse_xy_window_m = 0.2;
  double coarse_xy_step_m = 0.1;
  int coarse_sweep_beams = 60;  // the sweep scores about this many beams, evenly spread
};

// Weighing the match against the odometry prediction (tinyslam/odometry_fusion.hpp, Eqs. 1-3).
struct OdometryFusionConfig {
  bool enabled = true;
  // Eq. (1): the score difference worth one unit of log-likelihood (the smaller, the more the match
  // outweighs odometry), and the central differences' steps.
  double score_temperature = 0.004;
  double curvature_step_cells = 3.0;
  double curvature_step_rad = 0.05;
  // The odometry step's standard deviations Q_0, Eq. (2).
  double xy_sigma_min_m = 0.001;
  double xy_sigma_per_m = 0.05;
  double xy_sigma_per_rad = 0.02;
  double yaw_sigma_min_rad = 0.0005;
  double yaw_sigma_per_m = 0.02;
  double yaw_sigma_per_rad = 0.05;
  // Eq. (3): a disagreement of this many standard deviations halves the odometry's weight.
  double disagreement_scale = 2.0;
  // Eq. (4): the odometry noise scale at the start, its learning rates up and down (both 0: fixed)
  // and its bounds.
  double noise_scale_initial = 1.0;
  // Only directions where the match's information is at least this fraction of the odometry's
  // (lambda_i of Eq. 3) judge the odometry; where the scan says nothing, d_i is 0 whatever Q is.
  double judging_information_ratio = 0.3;
  double noise_increase_rate = 0.2;
  double noise_decrease_rate = 0.02;
  double noise_scale_min = 0.01;
  double noise_scale_max = 100.0;
};

// Loop closure: submaps, the closure search and the pose graph (tinyslam/loop_closure.hpp).
// What loop closure rebuilds the map from after an optimisation.
enum class MapRebuild {
  kAuto,     // submaps when the front end matches its local submaps; nodes when it matches the rebuilt
             // map (local_front_end off, or a resumed session), which must then be exact
  kSubmaps,  // the frozen submaps' cells at their optimised poses, then the unfrozen nodes' scans
  kNodes,    // every node's scan at its own optimised pose (exact, a ray trace per scan)
};

struct LoopClosureConfig {
  bool enabled = true;
  // The front end matches against local submaps of the last scans instead of the global grid
  // (tinyslam/local_submaps.hpp); a local submap is full after local_submap_scans scans or
  // local_submap_travel_m, and is matched once it holds local_submap_min_scans.
  bool local_front_end = true;
  int local_submap_scans = 200;
  double local_submap_travel_m = 20.0;
  int local_submap_min_scans = 3;
  // A scan becomes a graph node when the robot moved or turned this much since the last node.
  double node_min_travel_m = 0.2;
  double node_min_turn_rad = 0.2;
  // A submap is finished (frozen) after this many nodes or this much travel, whichever comes first.
  int submap_nodes = 30;
  double submap_max_travel_m = 6.0;
  // Returns farther than this are left out of the submaps and the closure search.
  double max_range_m = 15.0;
  // The search: every search_every_nodes nodes, the nearest max_submaps_per_search frozen submaps
  // with a node within the window plus search_reach_m of the estimate, excluding submaps holding
  // one of the last skip_recent_nodes nodes (the front end already matches against those).
  int search_every_nodes = 2;
  int max_submaps_per_search = 3;
  double search_reach_m = 4.0;
  int skip_recent_nodes = 60;
  // The window: window_sigmas standard deviations of the drift since the last closure (the odometry's
  // step covariances chained, drift_covariance.hpp), +- window_m to window_max_m in x and y (the
  // larger axis) and +- window_min_rad to window_rad in yaw. A closure is accepted within the same
  // number of sigmas (Mahalanobis) of the graph's pose, see verify_m.
  double window_sigmas = 5.0;
  double window_m = 1.0;
  double window_max_m = 5.0;
  double window_min_rad = 0.1;
  double window_rad = 0.5;
  int search_beams = 120;  // about this many returns scored, evenly spread
  double min_score = 0.5;
  int pyramid_depth = 6;
  int pyramid_cache = 8;  // pyramids of frozen submaps kept built (the others are rebuilt when searched)
  // Verification: a closure is accepted when the pose it implies agrees with the graph's estimate
  // within these or within window_sigmas (Mahalanobis) of the drift since the last closure, or with
  // the relative pose implied by another closure found within verify_nodes.
  double verify_m = 0.3;
  double verify_rad = 0.1;
  int verify_nodes = 20;
  // Edge standard deviations: between consecutive nodes (growing with their distance) and of a closure.
  double step_sigma_xy_m = 0.01;
  double step_sigma_xy_per_m = 0.02;
  double step_sigma_yaw_rad = 0.005;
  double step_sigma_yaw_per_m = 0.01;
  // A closure's information is its score's curvature (Eq. 1 of tinyslam/odometry_fusion.hpp, over
  // these steps and at this temperature) on the submap, capped at these sigmas: along a corridor a
  // closure says nothing.
  double closure_score_temperature = 0.01;
  double closure_curvature_step_m = 0.2;
  double closure_curvature_step_rad = 0.05;
  // A submap's tie to each of its nodes.
  double submap_sigma_xy_m = 0.02;
  double submap_sigma_yaw_rad = 0.005;
  // A closure with less than this fraction of the capped information in some direction is refused.
  double closure_min_information_ratio = 0.01;
  double closure_sigma_xy_m = 0.02;
  double closure_sigma_yaw_rad = 0.005;
  // At most one optimisation per this many nodes (the first closure is optimised at once), and: in
  // deterministic mode, per optimize_every_fraction of the graph's nodes if more (an optimisation
  // costs about the graph's size, so a fixed interval makes a long run's total quadratic in its
  // length; a fraction of the graph keeps it linear); live, not before the back end has waited
  // long enough since the last one for optimising to take at most live_optimisation_duty of its
  // time (corrections as often as that allows, the cost bounded to that share of a core).
  int optimize_every_nodes = 10;
  double optimize_every_fraction = 0.05;
  double live_optimisation_duty = 0.3;
  // Deterministic mode (lossless replay): a correction found at node n is applied at node n + this,
  // the front end waiting for the back end if it has not finished; otherwise as soon as it is ready.
  bool deterministic = false;
  int apply_lag_nodes = 10;
  MapRebuild map_rebuild = MapRebuild::kAuto;
};

// Localization on a fixed map (tinyslam/localization.hpp): when tracking is lost and how the pose
// is found again.
struct LocalizationConfig {
  // The loaded map's occupied cells are spread over their neighbours with this sigma, in cells
  // (MatchGridFromMap, tinyslam/localization.hpp); 0: matched as loaded. Measured on Intel's saved
  // 0.1 m map, tracked from the right pose: 0.5 cells loses the robot in the long corridor, 1.2 to
  // 2 cells track it (relations 0.139 m), 3 cells starts to cost (0.143 m).
  double map_blur_sigma_cells = 1.5;
  // A tracked scan whose match scores below lost_score, or below lost_score_ratio of the running
  // mean of the good matches' scores (a wrong pose still fits part of a scan), is a poor match;
  // lost_after_scans poor matches in a row and the pose is lost.
  double lost_score = 0.3;
  double lost_score_ratio = 0.75;
  int lost_after_scans = 5;
  // A relocalisation (branch and bound, tinyslam/correlative_matcher.hpp) must score at least this;
  // it is confirmed (relocalised -> tracking) by confirm_scans good matches in a row.
  double relocalise_min_score = 0.55;
  int confirm_scans = 5;
  // An initial pose (configured or on /initialpose) is searched within these of it: at least
  // initial_window_m / initial_window_rad, or 3 sigma of the pose's covariance, at most
  // initial_window_max_m / pi.
  double initial_window_m = 1.0;
  double initial_window_rad = 0.5;
  double initial_window_max_m = 5.0;
  // The pose matched from the initial pose is kept when it scores at least this fraction of the
  // search's best (both scored on every return, interpolated).
  double initial_pose_score_ratio = 0.9;
  // A tracked match scoring under lost_score is searched again by branch and bound within
  // initial_window_m and initial_window_rad of the odometry's prediction; a better fitting pose is
  // weighed against the odometry as a match is, and kept.
  bool poor_match_search = true;
  // A whole-map search keeps up to `hypotheses` poses: the score's peaks, no two within
  // hypothesis_separation_m and hypothesis_separation_rad of each other. Each is tracked by the
  // following scans, as the pose is. One is dropped when its match is poor (below lost_score), when
  // it comes within the separation of a better one, or, from its hypothesis_min_scans-th scan on (1:
  // at the search already), when its mean score falls below hypothesis_score_ratio of the best
  // hypothesis' mean. The robot stays lost until one is left: an ambiguous scan fits several places
  // (a corridor, twin rooms). 1: the search's best pose is taken at once.
  int hypotheses = 12;
  double hypothesis_separation_m = 1.0;
  double hypothesis_separation_rad = 0.5;
  double hypothesis_score_ratio = 0.9;
  int hypothesis_min_scans = 1;
  // Returns scored by a relocalisation (about this many, evenly spread) and the depth of the map's
  // max-pooled pyramid.
  int search_beams = 180;
  int pyramid_depth = 7;
  // A larger map is refused: the match grid and the pyramid take (6 + 4 x pyramid_depth) bytes per
  // cell (16 M cells, the paper's 4000 x 4000: 570 MB).
  int64_t max_map_cells = 16 * 1024 * 1024;
};

// Where each scan's predicted motion comes from (tinyslam/motion_prediction.hpp, Eq. 5).
enum class MotionSource {
  kOdometry,  // the odometry topic's step (the paper)
  kScans,     // no odometry: the constant velocity of the last poses
  kImu,       // no odometry: the constant velocity's translation, the gyro's turn (Eq. 5g)
};

struct MotionConfig {
  MotionSource source = MotionSource::kOdometry;
  // Scans alone: the velocity is measured over the poses of this last span (at least two poses); a
  // gap longer than max_gap_s between scans leaves the motion unknown (a wide prior).
  double velocity_window_s = 0.3;
  double max_gap_s = 1.0;
  // ... clamped to these (a faster "velocity" is a bad match, not a motion).
  double max_speed_mps = 2.0;
  double max_yaw_rate_radps = 3.0;
  // Eq. (5): the prediction's standard deviations.
  double xy_sigma_min_m = 0.02;
  double accel_sigma_mps2 = 2.0;
  double yaw_sigma_min_rad = 0.01;
  double angular_accel_sigma_radps2 = 4.0;
  // Scans alone, the coarse sweep covers 3 sigma of the prediction (at least the matcher's coarse
  // windows), at most these.
  double max_search_m = 1.0;
  double max_search_rad = 1.0;
  // source imu: the gyro (odometry/gyro.hpp) and the sigma of its turn over a scan interval.
  odometry::GyroConfig gyro;
  double gyro_yaw_sigma_rad = 0.01;
};

struct TinySlamConfig {
  MotionConfig motion;
  MapConfig map;
  MatcherConfig matcher;
  OdometryFusionConfig odometry_fusion;
  LoopClosureConfig loop_closure;
  LocalizationConfig localization;

  // Throws std::invalid_argument naming the key (e.g. "map.resolution_m") for a bad combination.
  void Validate() const;
};

}  // namespace ddslam::tinyslam
