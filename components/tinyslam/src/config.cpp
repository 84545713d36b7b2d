// Cross-field rules of the tinySLAM parameters.
#include "tinyslam/config.hpp"

#include <stdexcept>

namespace ddslam::tinyslam {

void TinySlamConfig::Validate() const {
  const auto fail = [](const std::string& key, const std::string& why) {
    throw std::invalid_argument(key + ": " + why);
  };
  if (!(map.resolution_m >= 0.01 && map.resolution_m <= 1.0)) fail("map.resolution_m", "must be in [0.01, 1.0]");
  if (!(map.initial_size_m >= 10 * map.resolution_m)) fail("map.initial_size_m", "must span at least 10 cells");
  if (!(map.occupied_value > 0.5f && map.occupied_value <= 1.0f)) fail("map.occupied_value", "must be in (0.5, 1]");
  if (!(map.free_value >= 0.0f && map.free_value < 0.5f)) fail("map.free_value", "must be in [0, 0.5)");
  if (!(map.insert_quality > 0.0f && map.insert_quality <= 1.0f)) fail("map.insert_quality", "must be in (0, 1]");
  if (!(map.refined_insert_quality > 0.0f && map.refined_insert_quality <= map.insert_quality)) {
    fail("map.refined_insert_quality", "must be in (0, map.insert_quality]");
  }
  if (!(map.unknown_match_value >= 0.0f && map.unknown_match_value <= 1.0f)) {
    fail("map.unknown_match_value", "must be in [0, 1]");
  }
  if (map.hole_width_m < 0) fail("map.hole_width_m", "must be >= 0");
  if (map.no_return_free_range_m < 0) fail("map.no_return_free_range_m", "must be >= 0");
  if (!(matcher.sigma_xy_m > 0 && matcher.sigma_yaw_rad > 0)) fail("matcher.sigma_xy_m", "sigmas must be > 0");
  if (matcher.max_iterations < 0) fail("matcher.max_iterations", "must be >= 0");
  if (matcher.max_failed_attempts < 1) fail("matcher.max_failed_attempts", "must be >= 1");
  if (matcher.max_narrowings < 0) fail("matcher.max_narrowings", "must be >= 0");
  if (!(matcher.narrowing_factor > 0 && matcher.narrowing_factor < 1))
    fail("matcher.narrowing_factor", "must be in (0, 1)");
  if (!(matcher.odometry_prior_xy_per_m2 >= 0 && matcher.odometry_prior_yaw_per_rad2 >= 0)) {
    fail("matcher.odometry_prior_xy_per_m2", "odometry prior weights must be >= 0");
  }
  if (matcher.match_beams < 1) fail("matcher.match_beams", "must be >= 1");
  if (matcher.coarse_sweep_beams < 1) fail("matcher.coarse_sweep_beams", "must be >= 1");
  if (matcher.coarse_match_beams < 1) fail("matcher.coarse_match_beams", "must be >= 1");
  const OdometryFusionConfig& f = odometry_fusion;
  if (!(f.score_temperature > 0)) fail("odometry_fusion.score_temperature", "must be > 0");
  if (!(f.curvature_step_cells > 0 && f.curvature_step_rad > 0)) {
    fail("odometry_fusion.curvature_step_cells", "curvature steps must be > 0");
  }
  if (!(f.xy_sigma_min_m > 0 && f.yaw_sigma_min_rad > 0)) {
    fail("odometry_fusion.xy_sigma_min_m", "the minimum sigmas must be > 0 (the odometry covariance is inverted)");
  }
  if (!(f.xy_sigma_per_m >= 0 && f.xy_sigma_per_rad >= 0 && f.yaw_sigma_per_m >= 0 && f.yaw_sigma_per_rad >= 0)) {
    fail("odometry_fusion.xy_sigma_per_m", "sigma growth rates must be >= 0");
  }
  if (!(f.disagreement_scale > 0)) fail("odometry_fusion.disagreement_scale", "must be > 0");
  if (!(f.noise_increase_rate >= 0 && f.noise_decrease_rate >= 0 && f.noise_decrease_rate < 1)) {
    fail("odometry_fusion.noise_decrease_rate", "learning rates must be >= 0 (the decrease rate < 1)");
  }
  if (!(f.noise_scale_min > 0 && f.noise_scale_min <= f.noise_scale_initial &&
        f.noise_scale_initial <= f.noise_scale_max)) {
    fail("odometry_fusion.noise_scale_initial", "must lie in [noise_scale_min, noise_scale_max], noise_scale_min > 0");
  }
  const LoopClosureConfig& l = loop_closure;
  if (!(l.node_min_travel_m >= 0 && l.node_min_turn_rad >= 0)) fail("loop_closure.node_min_travel_m", "must be >= 0");
  if (l.local_submap_scans < 2) fail("loop_closure.local_submap_scans", "must be >= 2");
  if (!(l.local_submap_travel_m > 0)) fail("loop_closure.local_submap_travel_m", "must be > 0");
  if (l.local_submap_min_scans < 1) fail("loop_closure.local_submap_min_scans", "must be >= 1");
  if (l.submap_nodes < 2) fail("loop_closure.submap_nodes", "must be >= 2");
  if (!(l.submap_max_travel_m > 0)) fail("loop_closure.submap_max_travel_m", "must be > 0");
  if (!(l.max_range_m > 0)) fail("loop_closure.max_range_m", "must be > 0");
  if (l.search_every_nodes < 1) fail("loop_closure.search_every_nodes", "must be >= 1");
  if (l.max_submaps_per_search < 1) fail("loop_closure.max_submaps_per_search", "must be >= 1");
  if (!(l.window_m > 0 && l.window_max_m >= l.window_m)) {
    fail("loop_closure.window_max_m", "must be >= loop_closure.window_m > 0");
  }
  if (!(l.window_min_rad >= 0 && l.window_rad >= l.window_min_rad)) {
    fail("loop_closure.window_rad", "must be >= loop_closure.window_min_rad >= 0");
  }
  if (!(l.window_sigmas > 0)) fail("loop_closure.window_sigmas", "must be > 0");
  if (l.search_beams < 1) fail("loop_closure.search_beams", "must be >= 1");
  if (!(l.min_score > 0 && l.min_score < 1)) fail("loop_closure.min_score", "must be in (0, 1)");
  if (l.pyramid_depth < 1 || l.pyramid_depth > 10) fail("loop_closure.pyramid_depth", "must be in [1, 10]");
  if (l.pyramid_cache < 1) fail("loop_closure.pyramid_cache", "must be >= 1");
  if (!(l.step_sigma_xy_m > 0 && l.step_sigma_yaw_rad > 0 && l.closure_sigma_xy_m > 0 && l.closure_sigma_yaw_rad > 0 &&
        l.submap_sigma_xy_m > 0 && l.submap_sigma_yaw_rad > 0 && l.step_sigma_xy_per_m >= 0 &&
        l.step_sigma_yaw_per_m >= 0)) {
    fail("loop_closure.step_sigma_xy_m", "edge sigmas must be > 0 (growth rates >= 0)");
  }
  if (!(l.closure_score_temperature > 0 && l.closure_curvature_step_m > 0 && l.closure_curvature_step_rad > 0)) {
    fail("loop_closure.closure_score_temperature", "the temperature and curvature steps must be > 0");
  }
  if (l.optimize_every_nodes < 1) fail("loop_closure.optimize_every_nodes", "must be >= 1");
  if (!(l.optimize_every_fraction >= 0 && l.optimize_every_fraction <= 1)) {
    fail("loop_closure.optimize_every_fraction", "must be in [0, 1]");
  }
  if (!(l.live_optimisation_duty > 0 && l.live_optimisation_duty <= 1)) {
    fail("loop_closure.live_optimisation_duty", "must be in (0, 1]");
  }
  if (l.apply_lag_nodes < 0) fail("loop_closure.apply_lag_nodes", "must be >= 0");
  const LocalizationConfig& z = localization;
  if (!(z.lost_score >= 0 && z.lost_score < 1)) fail("localization.lost_score", "must be in [0, 1)");
  if (!(z.lost_score_ratio >= 0 && z.lost_score_ratio < 1)) fail("localization.lost_score_ratio", "must be in [0, 1)");
  if (z.lost_after_scans < 1) fail("localization.lost_after_scans", "must be >= 1");
  if (!(z.relocalise_min_score > 0 && z.relocalise_min_score < 1)) {
    fail("localization.relocalise_min_score", "must be in (0, 1)");
  }
  if (z.confirm_scans < 0) fail("localization.confirm_scans", "must be >= 0");
  if (!(z.initial_window_m > 0 && z.initial_window_max_m >= z.initial_window_m && z.initial_window_rad >= 0)) {
    fail("localization.initial_window_max_m", "must be >= localization.initial_window_m > 0");
  }
  if (!(z.map_blur_sigma_cells >= 0)) fail("localization.map_blur_sigma_cells", "must be >= 0");
  if (z.max_map_cells < 1) fail("localization.max_map_cells", "must be >= 1");
  if (!(z.initial_pose_score_ratio >= 0 && z.initial_pose_score_ratio <= 1)) {
    fail("localization.initial_pose_score_ratio", "must be in [0, 1]");
  }
  if (z.hypotheses < 1) fail("localization.hypotheses", "must be >= 1");
  if (!(z.hypothesis_separation_m >= 0 && z.hypothesis_separation_rad >= 0)) {
    fail("localization.hypothesis_separation_m", "the separations must be >= 0");
  }
  if (!(z.hypothesis_score_ratio >= 0 && z.hypothesis_score_ratio <= 1)) {
    fail("localization.hypothesis_score_ratio", "must be in [0, 1]");
  }
  if (z.hypothesis_min_scans < 1) fail("localization.hypothesis_min_scans", "must be >= 1");
  if (z.search_beams < 1) fail("localization.search_beams", "must be >= 1");
  if (z.pyramid_depth < 1 || z.pyramid_depth > 10) fail("localization.pyramid_depth", "must be in [1, 10]");
}

}  // namespace ddslam::tinyslam
