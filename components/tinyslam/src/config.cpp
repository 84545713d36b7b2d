// The tinySLAM parameters declared once: every range and rule here is what loading and Validate check.
#include "tinyslam/config_keys.hpp"

namespace ddslam::tinyslam {

using keys::Range;

const keys::KeySet<MapConfig>& MapKeys() {
  using M = MapConfig;
  static const auto keys =
      keys::KeySet<M>()
          .Number("resolution_m", &M::resolution_m, Range::Closed(0.01, 1.0), "m", "Side of a grid cell.")
          .Flag("growable", &M::growable, "The map grows when a scan reaches past its edge.")
          .Number("initial_size_m", &M::initial_size_m, Range::Closed(0.1, 10000.0), "m",
                  "Side of the square first map, centred on the first pose.")
          .Choice("cell_model", &M::cell_model,
                  {{"base", grid::CellModel::kBase}, {"modified", grid::CellModel::kModified}},
                  "modified: averaging (paper Eq. 2); base: the original tinySLAM update with blurring.")
          .Number("occupied_value", &M::occupied_value, Range::OpenClosed(0.5, 1.0), "",
                  "Value a beam's end writes into its cell.")
          .Number("free_value", &M::free_value, Range::ClosedOpen(0.0, 0.5), "",
                  "Value the cells a beam crosses are written with.")
          .Number("hole_width_m", &M::hole_width_m, Range::Closed(0.0, 5.0), "m",
                  "Base model: width over which an obstacle is blurred.")
          .Flag("occupancy_estimator", &M::occupancy_estimator,
                "The dynamic occupancy estimator (paper section III-C).")
          .Number("insert_quality", &M::insert_quality, Range::OpenClosed(0.0, 1.0), "",
                  "Quality of a scan inserted at the odometry's pose.")
          .Number("refined_insert_quality", &M::refined_insert_quality, Range::OpenClosed(0.0, 1.0), "",
                  "Quality of a scan inserted at a pose the matcher corrected (at most insert_quality).")
          .Number("unknown_match_value", &M::unknown_match_value, Range::Closed(0.0, 1.0), "",
                  "What a never-observed cell scores in the matcher.")
          .Number("no_return_free_range_m", &M::no_return_free_range_m, Range::Closed(0.0, 1000.0), "m",
                  "Beams with no return clear free space this far (0: off).")
          .Require("initial_size_m", "must span at least 10 cells",
                   [](const M& m) { return m.initial_size_m >= 10 * m.resolution_m; })
          .Require("refined_insert_quality", "must be in (0, map.insert_quality]",
                   [](const M& m) { return m.refined_insert_quality <= m.insert_quality; });
  return keys;
}

const keys::KeySet<MatcherConfig>& MatcherKeys() {
  using M = MatcherConfig;
  static const auto keys =
      keys::KeySet<M>()
          .Number("sigma_xy_m", &M::sigma_xy_m, Range::OpenClosed(0.0, 10.0), "m",
                  "Monte-Carlo search: sigma of the random steps in x and y.")
          .Number("sigma_yaw_rad", &M::sigma_yaw_rad, Range::OpenClosed(0.0, 3.2), "rad",
                  "Monte-Carlo search: sigma of the random steps in yaw.")
          .Number("max_iterations", &M::max_iterations, Range::Closed(0, 1000000), "",
                  "Candidate poses tried per scan, in all (the paper's iteration limit).")
          .Number("max_failed_attempts", &M::max_failed_attempts, Range::Closed(1, 1000000), "",
                  "Failures in a row before the search narrows.")
          .Number("max_narrowings", &M::max_narrowings, Range::Closed(0, 100), "", "Narrowings before the search ends.")
          .Number("narrowing_factor", &M::narrowing_factor, Range::Open(0.0, 1.0), "",
                  "The sigmas' multiplier at each narrowing.")
          .Number("match_beams", &M::match_beams, Range::Closed(1, 100000), "",
                  "About this many beams, evenly spread, are scored in the narrowest search.")
          .Number("coarse_match_beams", &M::coarse_match_beams, Range::Closed(1, 100000), "",
                  "About this many beams are scored in the wider searches before the narrowest.")
          .Number("seed", &M::seed, Range::AtLeast(0), "", "Seed of the search's random generator.")
          .Number("odometry_prior_xy_per_m2", &M::odometry_prior_xy_per_m2, Range::Closed(0.0, 1e6), "1/m^2",
                  "Objective = score - this * (xy distance from the odometry pose)^2 - the yaw term.")
          .Number("odometry_prior_yaw_per_rad2", &M::odometry_prior_yaw_per_rad2, Range::Closed(0.0, 1e6), "1/rad^2",
                  "The yaw term: this * (yaw difference from the odometry pose)^2.")
          .Number("coarse_yaw_window_rad", &M::coarse_yaw_window_rad, Range::Closed(0.0, 3.2), "rad",
                  "Joint yaw x (x, y) sweep before the walk: +- this in yaw (both windows 0: no sweep).")
          .Number("coarse_yaw_step_rad", &M::coarse_yaw_step_rad, Range::Closed(1e-4, 1.0), "rad",
                  "The sweep's yaw step.")
          .Number("coarse_xy_window_m", &M::coarse_xy_window_m, Range::Closed(0.0, 5.0), "m",
                  "The sweep's window in x and y, +- this.")
          .Number("coarse_xy_step_m", &M::coarse_xy_step_m, Range::Closed(1e-3, 1.0), "m", "The sweep's x and y step.")
          .Number("coarse_sweep_beams", &M::coarse_sweep_beams, Range::Closed(1, 100000), "",
                  "The sweep scores about this many beams, evenly spread.");
  return keys;
}

const keys::KeySet<OdometryFusionConfig>& OdometryFusionKeys() {
  using F = OdometryFusionConfig;
  static const auto keys =
      keys::KeySet<F>()
          .Flag("enabled", &F::enabled, "Weigh the match against odometry by the scan's curvature (docs/tinyslam.md).")
          .Number("score_temperature", &F::score_temperature, Range::Closed(1e-9, 1e6), "",
                  "Match information = -(score curvature) / this: smaller trusts the match more.")
          .Number("curvature_step_cells", &F::curvature_step_cells, Range::Closed(0.01, 100.0), "cells",
                  "The score's curvature by central differences over this x/y step.")
          .Number("curvature_step_rad", &F::curvature_step_rad, Range::Closed(1e-5, 1.0), "rad",
                  "... and this yaw step.")
          .Number("xy_sigma_min_m", &F::xy_sigma_min_m, Range::OpenClosed(0.0, 100.0), "m",
                  "Odometry step: sigma_xy = this + xy_sigma_per_m * distance + xy_sigma_per_rad * |turn|.")
          .Number("xy_sigma_per_m", &F::xy_sigma_per_m, Range::Closed(0.0, 100.0), "m/m",
                  "Growth of the step's sigma_xy with its distance.")
          .Number("xy_sigma_per_rad", &F::xy_sigma_per_rad, Range::Closed(0.0, 100.0), "m/rad",
                  "Growth of the step's sigma_xy with its turn.")
          .Number("yaw_sigma_min_rad", &F::yaw_sigma_min_rad, Range::OpenClosed(0.0, 100.0), "rad",
                  "Odometry step: sigma_yaw = this + yaw_sigma_per_m * distance + yaw_sigma_per_rad * |turn|.")
          .Number("yaw_sigma_per_m", &F::yaw_sigma_per_m, Range::Closed(0.0, 100.0), "rad/m",
                  "Growth of the step's sigma_yaw with its distance.")
          .Number("yaw_sigma_per_rad", &F::yaw_sigma_per_rad, Range::Closed(0.0, 100.0), "rad/rad",
                  "Growth of the step's sigma_yaw with its turn.")
          .Number("disagreement_scale", &F::disagreement_scale, Range::Closed(1e-3, 1e6), "",
                  "Odometry this many sigmas from the match gets half its weight.")
          .Number("noise_scale_initial", &F::noise_scale_initial, Range::Closed(1e-6, 1e6), "",
                  "Start of the sigmas' scale (on the variances), learned from the disagreements.")
          .Number("judging_information_ratio", &F::judging_information_ratio, Range::Closed(0.0, 1e6), "",
                  "The scale learns in directions where the match has this fraction of odometry's information.")
          .Number("noise_increase_rate", &F::noise_increase_rate, Range::Closed(0.0, 1.0), "",
                  "Learning rate up (odometry worse than assumed).")
          .Number("noise_decrease_rate", &F::noise_decrease_rate, Range::Closed(0.0, 0.5), "",
                  "Learning rate down (both rates 0: a fixed scale).")
          .Number("noise_scale_min", &F::noise_scale_min, Range::OpenClosed(0.0, 1.0), "", "Lower bound of the scale.")
          .Number("noise_scale_max", &F::noise_scale_max, Range::Closed(1.0, 1e6), "", "Upper bound of the scale.")
          .Require("noise_scale_initial", "must lie in [noise_scale_min, noise_scale_max]", [](const F& f) {
            return f.noise_scale_min <= f.noise_scale_initial && f.noise_scale_initial <= f.noise_scale_max;
          });
  return keys;
}

const keys::KeySet<LoopClosureConfig>& LoopClosureKeys() {
  using L = LoopClosureConfig;
  static const auto keys =
      keys::KeySet<L>()
          .Flag("enabled", &L::enabled, "Submaps and a pose graph optimised in a background thread (docs/tinyslam.md).")
          .Flag("local_front_end", &L::local_front_end,
                "Scans are matched against local submaps of the last scans, not the global grid.")
          .Number("local_submap_scans", &L::local_submap_scans, Range::Closed(2, 1000000), "",
                  "A local submap is full after this many scans.")
          .Number("local_submap_travel_m", &L::local_submap_travel_m, Range::Closed(0.01, 100000.0), "m",
                  "... or this much travel (two overlap: the next starts at half).")
          .Number("local_submap_min_scans", &L::local_submap_min_scans, Range::Closed(1, 1000000), "",
                  "A local submap is matched once it holds this many scans (before: the global grid).")
          .Number("node_min_travel_m", &L::node_min_travel_m, Range::Closed(0.0, 1000.0), "m",
                  "A scan becomes a graph node after this much travel since the last node ...")
          .Number("node_min_turn_rad", &L::node_min_turn_rad, Range::Closed(0.0, 6.3), "rad", "... or this much turn.")
          .Number("submap_nodes", &L::submap_nodes, Range::Closed(2, 100000), "",
                  "A submap is frozen after this many nodes ...")
          .Number("submap_max_travel_m", &L::submap_max_travel_m, Range::Closed(0.01, 10000.0), "m",
                  "... or this much travel.")
          .Number("max_range_m", &L::max_range_m, Range::Closed(0.1, 1000.0), "m",
                  "Returns beyond this are left out of submaps and searches.")
          .Number("search_every_nodes", &L::search_every_nodes, Range::Closed(1, 100000), "",
                  "A closure search every this many nodes.")
          .Number("max_submaps_per_search", &L::max_submaps_per_search, Range::Closed(1, 1000), "",
                  "A search tries at most this many frozen submaps, the nearest first.")
          .Number("search_reach_m", &L::search_reach_m, Range::Closed(0.0, 1000.0), "m",
                  "A submap is searched when one of its nodes is within the window plus this of the estimate.")
          .Number("skip_recent_nodes", &L::skip_recent_nodes, Range::Closed(0, 1000000), "",
                  "Submaps holding one of the last this many nodes are not searched.")
          .Number("window_sigmas", &L::window_sigmas, Range::Closed(0.1, 100.0), "",
                  "Search window: this many sigmas of the odometry's drift since the last closure (also the gate).")
          .Number("window_m", &L::window_m, Range::Closed(0.01, 1000.0), "m",
                  "The window is at least +- this in x and y ...")
          .Number("window_max_m", &L::window_max_m, Range::Closed(0.01, 1000.0), "m", "... and at most this.")
          .Number("window_min_rad", &L::window_min_rad, Range::Closed(0.0, 3.2), "rad",
                  "The window is at least +- this in yaw ...")
          .Number("window_rad", &L::window_rad, Range::Closed(0.0, 3.2), "rad", "... and at most this.")
          .Number("search_beams", &L::search_beams, Range::Closed(1, 100000), "",
                  "About this many returns are scored by a search, evenly spread.")
          .Number("min_score", &L::min_score, Range::Closed(0.001, 0.999), "", "A match scoring less is no closure.")
          .Number("pyramid_depth", &L::pyramid_depth, Range::Closed(1, 10), "",
                  "Max-pooled levels of the branch-and-bound search (the coarsest block 2^(depth-1) cells).")
          .Number("pyramid_cache", &L::pyramid_cache, Range::Closed(1, 100000), "",
                  "Pyramids of frozen submaps kept built (the others are rebuilt when searched).")
          .Number("verify_m", &L::verify_m, Range::Closed(0.0, 100.0), "m",
                  "A closure this close to the graph's pose in x and y (and verify_rad in yaw) is taken at once.")
          .Number("verify_rad", &L::verify_rad, Range::Closed(0.0, 3.2), "rad", "... and in yaw.")
          .Number("verify_nodes", &L::verify_nodes, Range::Closed(0, 1000000), "",
                  "Any other closure waits this many nodes for a second one telling the same (docs/tinyslam.md).")
          .Number("step_sigma_xy_m", &L::step_sigma_xy_m, Range::OpenClosed(0.0, 100.0), "m",
                  "Edge between consecutive nodes: sigma_xy = this + step_sigma_xy_per_m * distance.")
          .Number("step_sigma_xy_per_m", &L::step_sigma_xy_per_m, Range::Closed(0.0, 100.0), "m/m",
                  "Growth of the edge's sigma_xy with the distance.")
          .Number("step_sigma_yaw_rad", &L::step_sigma_yaw_rad, Range::OpenClosed(0.0, 100.0), "rad",
                  "Edge between consecutive nodes: sigma_yaw = this + step_sigma_yaw_per_m * distance.")
          .Number("step_sigma_yaw_per_m", &L::step_sigma_yaw_per_m, Range::Closed(0.0, 100.0), "rad/m",
                  "Growth of the edge's sigma_yaw with the distance.")
          .Number("closure_score_temperature", &L::closure_score_temperature, Range::Closed(1e-9, 1e6), "",
                  "A closure's information = the score's curvature / this.")
          .Number("closure_curvature_step_m", &L::closure_curvature_step_m, Range::Closed(1e-4, 10.0), "m",
                  "The closure's curvature by central differences over this x/y step ...")
          .Number("closure_curvature_step_rad", &L::closure_curvature_step_rad, Range::Closed(1e-5, 1.0), "rad",
                  "... and this yaw step.")
          .Number("submap_sigma_xy_m", &L::submap_sigma_xy_m, Range::OpenClosed(0.0, 100.0), "m",
                  "Sigma in x and y of a submap's tie to each of its nodes.")
          .Number("submap_sigma_yaw_rad", &L::submap_sigma_yaw_rad, Range::OpenClosed(0.0, 100.0), "rad",
                  "... and in yaw.")
          .Number("closure_min_information_ratio", &L::closure_min_information_ratio, Range::Closed(0.0, 1.0), "",
                  "A closure's weakest direction keeps at least this fraction of its strongest's information.")
          .Number("closure_sigma_xy_m", &L::closure_sigma_xy_m, Range::OpenClosed(0.0, 100.0), "m",
                  "A closure's information is capped at this sigma in x and y ...")
          .Number("closure_sigma_yaw_rad", &L::closure_sigma_yaw_rad, Range::OpenClosed(0.0, 100.0), "rad",
                  "... and this in yaw.")
          .Number("optimize_every_nodes", &L::optimize_every_nodes, Range::Closed(1, 1000000), "",
                  "At most one optimisation per this many nodes.")
          .Number("optimize_every_fraction", &L::optimize_every_fraction, Range::Closed(0.0, 1.0), "",
                  "Lossless replay: or per this fraction of the graph's nodes, if more (keeps a long run linear).")
          .Number("live_optimisation_duty", &L::live_optimisation_duty, Range::OpenClosed(0.0, 1.0), "",
                  "Live: or when the back end would otherwise spend more than this share of its time optimising.")
          .Number("apply_lag_nodes", &L::apply_lag_nodes, Range::Closed(0, 1000000), "",
                  "Lossless replay: a correction found at node n lands at node n + this.")
          .Choice("map_rebuild", &L::map_rebuild,
                  {{"auto", MapRebuild::kAuto}, {"submaps", MapRebuild::kSubmaps}, {"nodes", MapRebuild::kNodes}},
                  "/map after an optimisation from submaps (frozen cells at their poses), nodes (every scan) or auto.")
          .Require("window_max_m", "must be >= loop_closure.window_m",
                   [](const L& l) { return l.window_max_m >= l.window_m; })
          .Require("window_rad", "must be >= loop_closure.window_min_rad",
                   [](const L& l) { return l.window_rad >= l.window_min_rad; });
  return keys;
}

const keys::KeySet<LocalizationConfig>& LocalizationKeys() {
  using Z = LocalizationConfig;
  static const auto keys =
      keys::KeySet<Z>()
          .Number("map_blur_sigma_cells", &Z::map_blur_sigma_cells, Range::Closed(0.0, 10.0), "cells",
                  "Occupied cells spread over their neighbours with this sigma (a likelihood field); 0: as loaded.")
          .Number("lost_score", &Z::lost_score, Range::ClosedOpen(0.0, 0.999), "",
                  "A match scoring below this is poor ...")
          .Number("lost_score_ratio", &Z::lost_score_ratio, Range::ClosedOpen(0.0, 0.999), "",
                  "... as is one below this fraction of the good matches' running mean.")
          .Number("lost_after_scans", &Z::lost_after_scans, Range::Closed(1, 1000000), "",
                  "Poor matches in a row: lost (no pose), and searched over the whole map.")
          .Number("relocalise_min_score", &Z::relocalise_min_score, Range::Closed(0.001, 0.999), "",
                  "A relocalisation search must score this (branch and bound).")
          .Number("confirm_scans", &Z::confirm_scans, Range::Closed(0, 1000000), "",
                  "Good matches in a row after a search: relocalised, tracking again.")
          .Number("initial_window_m", &Z::initial_window_m, Range::Closed(0.01, 1000.0), "m",
                  "An initial pose is searched within max(this, 3 sigma) in x and y ...")
          .Number("initial_window_rad", &Z::initial_window_rad, Range::Closed(0.0, 3.2), "rad",
                  "... and max(this, 3 sigma) in yaw ...")
          .Number("initial_window_max_m", &Z::initial_window_max_m, Range::Closed(0.01, 1000.0), "m",
                  "... and at most this in x and y.")
          .Number("initial_pose_score_ratio", &Z::initial_pose_score_ratio, Range::Closed(0.0, 1.0), "",
                  "The pose matched from the initial pose wins unless the whole-map search fits better than 1/this.")
          .Flag("poor_match_search", &Z::poor_match_search,
                "A match under lost_score is searched again within the initial window of the odometry's prediction.")
          .Number("hypotheses", &Z::hypotheses, Range::Closed(1, 1000), "",
                  "A whole-map search keeps up to this many poses (1: its best, at once).")
          .Number("hypothesis_separation_m", &Z::hypothesis_separation_m, Range::Closed(0.0, 1000.0), "m",
                  "No two hypotheses within this in x and y ...")
          .Number("hypothesis_separation_rad", &Z::hypothesis_separation_rad, Range::Closed(0.0, 3.2), "rad",
                  "... and this in yaw of each other.")
          .Number("hypothesis_score_ratio", &Z::hypothesis_score_ratio, Range::Closed(0.0, 1.0), "",
                  "A tracked hypothesis is dropped when its mean score is under this fraction of the best's ...")
          .Number("hypothesis_min_scans", &Z::hypothesis_min_scans, Range::Closed(1, 1000000), "",
                  "... from this many scans on (1: at the search); lost until one is left.")
          .Number("search_beams", &Z::search_beams, Range::Closed(1, 100000), "", "Returns scored by a search.")
          .Number("pyramid_depth", &Z::pyramid_depth, Range::Closed(1, 10), "",
                  "Max-pooled levels over the map (depth x cells x 4 bytes).")
          .Number("max_map_cells", &Z::max_map_cells, Range::Closed(1, 1099511627776.0), "cells",
                  "A larger map is refused (match grid and pyramid: 34 bytes per cell).")
          .Require("initial_window_max_m", "must be >= localization.initial_window_m",
                   [](const Z& z) { return z.initial_window_max_m >= z.initial_window_m; });
  return keys;
}

const keys::KeySet<MotionConfig>& MotionKeys() {
  using M = MotionConfig;
  static const auto keys =
      keys::KeySet<M>()
          .Choice("source", &M::source,
                  {{"odometry", MotionSource::kOdometry}, {"scans", MotionSource::kScans}, {"imu", MotionSource::kImu}},
                  "odometry: each scan predicted by the odometry topic; scans: no odometry, the constant velocity "
                  "of the last poses (Eq. 5); imu: no odometry, the constant velocity's translation and the "
                  "gyro's turn on the imu topic (Eq. 5g).")
          .Number("velocity_window_s", &M::velocity_window_s, Range::Closed(0.0, 10.0), "s",
                  "Scans alone: the velocity is measured from the newest pose to the one at least this older.")
          .Number("max_speed_mps", &M::max_speed_mps, Range::Above(0.0), "m/s",
                  "Scans alone: the measured velocity is clamped to this speed.")
          .Number("max_yaw_rate_radps", &M::max_yaw_rate_radps, Range::Above(0.0), "rad/s",
                  "Scans alone: ... and to this turn rate.")
          .Number("max_gap_s", &M::max_gap_s, Range::OpenClosed(0.0, 60.0), "s",
                  "Scans alone: a longer gap between scans leaves the motion unknown (a wide prior).")
          .Number("xy_sigma_min_m", &M::xy_sigma_min_m, Range::OpenClosed(0.0, 10.0), "m",
                  "Scans alone: the prediction's x/y sigma at dt = 0.")
          .Number("accel_sigma_mps2", &M::accel_sigma_mps2, Range::Closed(0.0, 100.0), "m/s^2",
                  "Scans alone: the unmodelled acceleration; x/y sigma grows by it * dt^2 / 2.")
          .Number("yaw_sigma_min_rad", &M::yaw_sigma_min_rad, Range::OpenClosed(0.0, 3.2), "rad",
                  "Scans alone: the prediction's yaw sigma at dt = 0.")
          .Number("angular_accel_sigma_radps2", &M::angular_accel_sigma_radps2, Range::Closed(0.0, 1000.0), "rad/s^2",
                  "Scans alone: the unmodelled angular acceleration; yaw sigma grows by it * dt^2 / 2.")
          .Number("max_search_m", &M::max_search_m, Range::Closed(0.0, 10.0), "m",
                  "Scans alone: the coarse sweep covers 3 sigma of the prediction in x/y, at most this.")
          .Number("max_search_rad", &M::max_search_rad, Range::Closed(0.0, 3.2), "rad",
                  "Scans alone: ... and in yaw, at most this.")
          .Number("imu.yaw_sigma_rad", &M::gyro_yaw_sigma_rad, Range::OpenClosed(0.0, 3.2), "rad",
                  "source imu: the sigma of the gyro's turn from one scan to the next.")
          .Section("imu", &M::gyro, odometry::GyroKeys());
  return keys;
}

const keys::KeySet<TinySlamConfig>& TinySlamKeys() {
  using T = TinySlamConfig;
  static const auto keys = keys::KeySet<T>()
                               .Section("motion", &T::motion, MotionKeys())
                               .Section("map", &T::map, MapKeys())
                               .Section("matcher", &T::matcher, MatcherKeys())
                               .Section("odometry_fusion", &T::odometry_fusion, OdometryFusionKeys())
                               .Section("loop_closure", &T::loop_closure, LoopClosureKeys())
                               .Section("localization", &T::localization, LocalizationKeys());
  return keys;
}

const keys::KeySet<ScanPairingConfig>& ScanPairingKeys() {
  using P = ScanPairingConfig;
  static const auto keys =
      keys::KeySet<P>()
          .Flag("process_every_scan", &P::process_every_scan,
                "true: every scan in order (lossless replay); false: when scans queue up, only the newest (live).")
          .Number("odom_wait_s", &P::odom_wait_s, Range::Closed(0.0, 60.0), "s",
                  "Live: wall-clock seconds a scan waits for odometry covering its stamp.")
          .Number("jump_back_s", &P::jump_back_s, Range::Closed(0.0, 1e9), "s",
                  "A stream (scans, odometry) stepping back more than this, three samples in a row: restarted.")
          .Number("jump_ahead_s", &P::jump_ahead_s, Range::Closed(0.001, 1e9), "s",
                  "A sample this far ahead of both streams is an outlier unless the stream goes on from there.")
          .Flag("deskew", &P::deskew,
                "Scans with a time_increment: beams moved to the stamp by the odometry of the sweep.")
          .Number("odom_max_speed_mps", &P::odom_max_speed_mps, Range::Closed(0.0, 1000.0), "m/s",
                  "An odometry jump faster than this (plus 0.5 m): its source restarted (0: off).");
  return keys;
}

void TinySlamConfig::Validate() const { TinySlamKeys().Validate(*this); }

}  // namespace ddslam::tinyslam
