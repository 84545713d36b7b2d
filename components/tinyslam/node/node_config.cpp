// The one place the tinyslam parameters are read from configuration.
#include "node_config.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "common/component.hpp"

namespace ddslam::tinyslam {

NodeConfig LoadNodeConfig(const ConfigTree& tree) {
  NodeConfig c;
  const ConfigSection s(tree, "tinyslam");
  const ConfigSection map = s.Sub("map");
  map.Get("resolution_m", c.core.map.resolution_m, 0.01, 1.0);
  map.Get("growable", c.core.map.growable);
  map.Get("initial_size_m", c.core.map.initial_size_m, 0.1, 10000.0);
  map.GetEnum<grid::CellModel>("cell_model", c.core.map.cell_model,
                               {{"base", grid::CellModel::kBase}, {"modified", grid::CellModel::kModified}});
  map.GetFloat("occupied_value", c.core.map.occupied_value, 0.5, 1.0);
  map.GetFloat("free_value", c.core.map.free_value, 0.0, 0.5);
  map.Get("hole_width_m", c.core.map.hole_width_m, 0.0, 5.0);
  map.Get("occupancy_estimator", c.core.map.occupancy_estimator);
  map.GetFloat("insert_quality", c.core.map.insert_quality, 0.0, 1.0);
  map.GetFloat("refined_insert_quality", c.core.map.refined_insert_quality, 0.0, 1.0);
  map.GetFloat("unknown_match_value", c.core.map.unknown_match_value, 0.0, 1.0);
  map.Get("no_return_free_range_m", c.core.map.no_return_free_range_m, 0.0, 1000.0);

  const ConfigSection m = s.Sub("matcher");
  m.Get("sigma_xy_m", c.core.matcher.sigma_xy_m, 1e-6, 10.0);
  m.Get("sigma_yaw_rad", c.core.matcher.sigma_yaw_rad, 1e-6, 3.2);
  m.GetInt("max_iterations", c.core.matcher.max_iterations, 0, 1000000);
  m.GetInt("max_failed_attempts", c.core.matcher.max_failed_attempts, 1, 1000000);
  m.GetInt("max_narrowings", c.core.matcher.max_narrowings, 0, 100);
  m.Get("narrowing_factor", c.core.matcher.narrowing_factor, 0.01, 0.99);
  m.GetInt("match_beams", c.core.matcher.match_beams, 1, 100000);
  m.GetInt("coarse_match_beams", c.core.matcher.coarse_match_beams, 1, 100000);
  m.Get("coarse_yaw_window_rad", c.core.matcher.coarse_yaw_window_rad, 0.0, 3.2);
  m.Get("coarse_yaw_step_rad", c.core.matcher.coarse_yaw_step_rad, 1e-4, 1.0);
  m.Get("coarse_xy_window_m", c.core.matcher.coarse_xy_window_m, 0.0, 5.0);
  m.Get("coarse_xy_step_m", c.core.matcher.coarse_xy_step_m, 1e-3, 1.0);
  m.GetInt("coarse_sweep_beams", c.core.matcher.coarse_sweep_beams, 1, 100000);
  m.Get("odometry_prior_xy_per_m2", c.core.matcher.odometry_prior_xy_per_m2, 0.0, 1e6);
  m.Get("odometry_prior_yaw_per_rad2", c.core.matcher.odometry_prior_yaw_per_rad2, 0.0, 1e6);
  m.GetInt<uint64_t>("seed", c.core.matcher.seed, 0, std::numeric_limits<int64_t>::max());

  const ConfigSection f = s.Sub("odometry_fusion");
  OdometryFusionConfig& fusion = c.core.odometry_fusion;
  f.Get("enabled", fusion.enabled);
  f.Get("score_temperature", fusion.score_temperature, 1e-9, 1e6);
  f.Get("curvature_step_cells", fusion.curvature_step_cells, 0.01, 100.0);
  f.Get("curvature_step_rad", fusion.curvature_step_rad, 1e-5, 1.0);
  f.Get("disagreement_scale", fusion.disagreement_scale, 1e-3, 1e6);
  f.Get("noise_scale_initial", fusion.noise_scale_initial, 1e-6, 1e6);
  f.Get("judging_information_ratio", fusion.judging_information_ratio, 0.0, 1e6);
  f.Get("noise_increase_rate", fusion.noise_increase_rate, 0.0, 1.0);
  f.Get("noise_decrease_rate", fusion.noise_decrease_rate, 0.0, 0.5);
  f.Get("noise_scale_min", fusion.noise_scale_min, 1e-6, 1.0);
  f.Get("noise_scale_max", fusion.noise_scale_max, 1.0, 1e6);
  f.Get("xy_sigma_min_m", fusion.xy_sigma_min_m, 1e-6, 100.0);
  f.Get("xy_sigma_per_m", fusion.xy_sigma_per_m, 0.0, 100.0);
  f.Get("xy_sigma_per_rad", fusion.xy_sigma_per_rad, 0.0, 100.0);
  f.Get("yaw_sigma_min_rad", fusion.yaw_sigma_min_rad, 1e-6, 100.0);
  f.Get("yaw_sigma_per_m", fusion.yaw_sigma_per_m, 0.0, 100.0);
  f.Get("yaw_sigma_per_rad", fusion.yaw_sigma_per_rad, 0.0, 100.0);

  const ConfigSection l = s.Sub("loop_closure");
  LoopClosureConfig& loop = c.core.loop_closure;
  l.Get("enabled", loop.enabled);
  l.Get("local_front_end", loop.local_front_end);
  l.GetInt("local_submap_scans", loop.local_submap_scans, 2, 1000000);
  l.Get("local_submap_travel_m", loop.local_submap_travel_m, 0.01, 100000.0);
  l.GetInt("local_submap_min_scans", loop.local_submap_min_scans, 1, 1000000);
  l.Get("node_min_travel_m", loop.node_min_travel_m, 0.0, 1000.0);
  l.Get("node_min_turn_rad", loop.node_min_turn_rad, 0.0, 6.3);
  l.GetInt("submap_nodes", loop.submap_nodes, 2, 100000);
  l.Get("submap_max_travel_m", loop.submap_max_travel_m, 0.01, 10000.0);
  l.Get("max_range_m", loop.max_range_m, 0.1, 1000.0);
  l.GetInt("search_every_nodes", loop.search_every_nodes, 1, 100000);
  l.GetInt("max_submaps_per_search", loop.max_submaps_per_search, 1, 1000);
  l.Get("search_reach_m", loop.search_reach_m, 0.0, 1000.0);
  l.GetInt("skip_recent_nodes", loop.skip_recent_nodes, 0, 1000000);
  l.Get("window_m", loop.window_m, 0.01, 1000.0);
  l.Get("window_sigmas", loop.window_sigmas, 0.1, 100.0);
  l.Get("window_min_rad", loop.window_min_rad, 0.0, 3.2);
  l.Get("window_max_m", loop.window_max_m, 0.01, 1000.0);
  l.Get("window_rad", loop.window_rad, 0.0, 3.2);
  l.GetInt("search_beams", loop.search_beams, 1, 100000);
  l.Get("min_score", loop.min_score, 0.001, 0.999);
  l.GetInt("pyramid_depth", loop.pyramid_depth, 1, 10);
  l.GetInt("pyramid_cache", loop.pyramid_cache, 1, 100000);
  l.Get("verify_m", loop.verify_m, 0.0, 100.0);
  l.Get("verify_rad", loop.verify_rad, 0.0, 3.2);
  l.GetInt("verify_nodes", loop.verify_nodes, 0, 1000000);
  l.Get("step_sigma_xy_m", loop.step_sigma_xy_m, 1e-6, 100.0);
  l.Get("step_sigma_xy_per_m", loop.step_sigma_xy_per_m, 0.0, 100.0);
  l.Get("step_sigma_yaw_rad", loop.step_sigma_yaw_rad, 1e-6, 100.0);
  l.Get("step_sigma_yaw_per_m", loop.step_sigma_yaw_per_m, 0.0, 100.0);
  l.Get("closure_score_temperature", loop.closure_score_temperature, 1e-9, 1e6);
  l.Get("closure_curvature_step_m", loop.closure_curvature_step_m, 1e-4, 10.0);
  l.Get("closure_curvature_step_rad", loop.closure_curvature_step_rad, 1e-5, 1.0);
  l.Get("submap_sigma_xy_m", loop.submap_sigma_xy_m, 1e-6, 100.0);
  l.Get("submap_sigma_yaw_rad", loop.submap_sigma_yaw_rad, 1e-6, 100.0);
  l.Get("closure_min_information_ratio", loop.closure_min_information_ratio, 0.0, 1.0);
  l.Get("closure_sigma_xy_m", loop.closure_sigma_xy_m, 1e-6, 100.0);
  l.Get("closure_sigma_yaw_rad", loop.closure_sigma_yaw_rad, 1e-6, 100.0);
  l.GetInt("optimize_every_nodes", loop.optimize_every_nodes, 1, 1000000);
  l.Get("optimize_every_fraction", loop.optimize_every_fraction, 0.0, 1.0);
  l.Get("live_optimisation_duty", loop.live_optimisation_duty, 0.01, 1.0);
  l.GetInt("apply_lag_nodes", loop.apply_lag_nodes, 0, 1000000);
  l.GetEnum<MapRebuild>(
      "map_rebuild", loop.map_rebuild,
      {{"auto", MapRebuild::kAuto}, {"submaps", MapRebuild::kSubmaps}, {"nodes", MapRebuild::kNodes}});

  s.GetEnum<NodeConfig::Mode>(
      "mode", c.mode, {{"mapping", NodeConfig::Mode::kMapping}, {"localization", NodeConfig::Mode::kLocalization}});
  const ConfigSection z = s.Sub("localization");
  LocalizationConfig& localization = c.core.localization;
  z.Get("map_yaml", c.localization_map_yaml);
  GetTopic(z, "map_topic", c.localization_map_topic);
  GetOptionalPose2(z, "initial_pose", c.localization_initial_pose);
  GetTopic(z, "initial_pose_topic", c.initial_pose_topic);
  z.Get("map_blur_sigma_cells", localization.map_blur_sigma_cells, 0.0, 10.0);
  z.Get("lost_score", localization.lost_score, 0.0, 0.999);
  z.Get("lost_score_ratio", localization.lost_score_ratio, 0.0, 0.999);
  z.GetInt("lost_after_scans", localization.lost_after_scans, 1, 1000000);
  z.Get("relocalise_min_score", localization.relocalise_min_score, 0.001, 0.999);
  z.GetInt("confirm_scans", localization.confirm_scans, 0, 1000000);
  z.Get("initial_window_m", localization.initial_window_m, 0.01, 1000.0);
  z.Get("initial_window_rad", localization.initial_window_rad, 0.0, 3.2);
  z.Get("initial_window_max_m", localization.initial_window_max_m, 0.01, 1000.0);
  z.Get("initial_pose_score_ratio", localization.initial_pose_score_ratio, 0.0, 1.0);
  z.Get("poor_match_search", localization.poor_match_search);
  z.GetInt("hypotheses", localization.hypotheses, 1, 1000);
  z.Get("hypothesis_separation_m", localization.hypothesis_separation_m, 0.0, 1000.0);
  z.Get("hypothesis_separation_rad", localization.hypothesis_separation_rad, 0.0, 3.2);
  z.Get("hypothesis_score_ratio", localization.hypothesis_score_ratio, 0.0, 1.0);
  z.GetInt("hypothesis_min_scans", localization.hypothesis_min_scans, 1, 1000000);
  z.GetInt("search_beams", localization.search_beams, 1, 100000);
  z.GetInt("pyramid_depth", localization.pyramid_depth, 1, 10);
  z.GetInt<int64_t>("max_map_cells", localization.max_map_cells, 1, int64_t{1} << 40);

  GetTopic(s, "scan_topic", c.scan_topic);
  GetTopic(s, "odom_topic", c.odom_topic);
  s.Get("map_frame", c.map_frame);
  s.Get("odom_frame", c.odom_frame);
  s.Get("base_frame", c.base_frame);
  GetPose2(s, "laser_mount", c.laser_mount);
  s.Get("use_tf_static_mount", c.use_tf_static_mount);
  s.Get("mount_wait_s", c.mount_wait_s, 0.0, 600.0);
  s.Get("map_publish_period_s", c.map_publish_period_s, 0.0, 3600.0);
  s.GetInt<size_t>("trajectory_publish_max_poses", c.trajectory_publish_max_poses, 0, 100000000);
  s.Get("process_every_scan", c.pairing.process_every_scan);
  // A lossless replay gives the same trajectory every run: corrections land at fixed nodes.
  loop.deterministic = c.pairing.process_every_scan;
  s.Get("odom_wait_s", c.pairing.odom_wait_s, 0.0, 60.0);
  s.Get("jump_back_s", c.pairing.jump_back_s, 0.0, 1e9);
  s.Get("jump_ahead_s", c.pairing.jump_ahead_s, 0.001, 1e9);
  s.Get("deskew", c.pairing.deskew);
  s.Get("odom_max_speed_mps", c.pairing.odom_max_speed_mps, 0.0, 1000.0);
  GetCheckpointConfig(s, c.checkpoint);

  try {
    c.core.Validate();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::string key = what.substr(0, what.find(':'));
    s.Fail(key, what.substr(what.find(':') + 2));
  }
  return c;
}

}  // namespace ddslam::tinyslam
