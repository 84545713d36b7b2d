// The one place the fastslam parameters are read from configuration.
#include "node_config.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/component.hpp"

namespace ddslam::fastslam {

NodeConfig LoadNodeConfig(const ConfigTree& tree) {
  NodeConfig c;
  const ConfigSection s(tree, "fastslam");
  // The key a launch's slam.mode sets for either backend.
  s.GetEnum<bool>("mode", c.localization, {{"mapping", false}, {"localization", true}});
  const ConfigSection z = s.Sub("localization");
  z.Get("landmark_map", c.localize.landmark_map);
  if (c.localization && c.localize.landmark_map.empty())
    z.Fail("landmark_map", "mode: localization needs the landmark map to localize on (a landmarks.csv of ddslam run)");
  z.Get("landmark_sigma_m", c.localize.landmark_sigma_m, 1e-6, 100.0);
  GetOptionalPose2(z, "initial_pose", c.localize.initial_pose);  // []: global localization
  z.Get("initial_sigma_xy_m", c.localize.initial_sigma_xy_m, 0.0, 1000.0);
  z.Get("initial_sigma_yaw_rad", c.localize.initial_sigma_yaw_rad, 0.0, 10.0);
  z.Get("global_margin_m", c.localize.global_margin_m, 0.0, 1000.0);
  z.Get("converged_sigma_m", c.localize.converged_sigma_m, 1e-6, 1000.0);
  GetTopic(z, "initial_pose_topic", c.localize.initial_pose_topic);
  z.Get("relocalise_mahalanobis2", c.localize.relocalise_mahalanobis2, 0.0, 1e6);
  z.GetInt("relocalise_after_sets", c.localize.relocalise_after_sets, 1, 1000000);
  GetTopic(s, "odom_topic", c.odom_topic);
  GetTopic(s, "landmarks_topic", c.landmarks_topic);
  s.Get("map_frame", c.map_frame);
  s.Get("odom_frame", c.odom_frame);
  s.Get("base_frame", c.base_frame);
  s.Get("process_every_message", c.process_every_message);
  s.Get("merge_wait_s", c.merge_wait_s, 0.0, 3600.0);
  s.Get("jump_back_s", c.jump_back_s, 0.0, 1e9);
  s.Get("odom_max_speed_mps", c.odom_max_speed_mps, 0.0, 1000.0);
  s.Get("landmark_map_period_s", c.landmark_map_period_s, 0.0, 3600.0);
  s.Get("particles_period_s", c.particles_period_s, 0.0, 3600.0);
  s.Get("trajectory_period_s", c.trajectory_period_s, 0.0, 3600.0);
  s.GetInt<size_t>("trajectory_publish_max_poses", c.trajectory_publish_max_poses, 0, 100000000);
  s.Get("ellipse_sigmas", c.ellipse_sigmas, 0.1, 10.0);
  s.GetInt("particles", c.core.particles, 1, 1000000);
  std::vector<double> alphas(c.core.alphas.begin(), c.core.alphas.end());
  s.Get("alphas", alphas, 4);
  for (size_t i = 0; i < 4; ++i) {
    if (!(alphas[i] >= 0)) s.Fail("alphas", "must be >= 0");
    c.core.alphas[i] = alphas[i];
  }
  s.Get("range_variance_m2", c.core.range_variance_m2, 1e-12, 1e6);
  s.Get("bearing_variance_rad2", c.core.bearing_variance_rad2, 1e-12, 1e6);
  s.Get("use_observation_covariance", c.core.use_observation_covariance);
  s.Get("observation_variance_floor", c.core.observation_variance_floor, 0.0, 1e6);
  s.Get("initial_landmark_variance_m2", c.core.initial_landmark_variance_m2, 0.0, 1e6);
  s.Get("outlier_gate_mahalanobis2", c.core.outlier_gate_mahalanobis2, 0.0, 1e6);
  s.Get("resample_threshold", c.core.resample_threshold, 0.0, 1.0);
  s.GetInt<uint64_t>("seed", c.core.seed, 0, std::numeric_limits<int64_t>::max());
  GetTopic(s, "scan_topic", c.scan_topic);
  GetPose2(s, "laser_mount", c.laser_mount);
  s.Get("use_tf_static_mount", c.use_tf_static_mount);
  s.Get("map_period_s", c.map_period_s, 0.0, 3600.0);
  GetCheckpointConfig(s, c.checkpoint);
  const ConfigSection g = s.Sub("grid");
  GridConfig& grid = c.core.grid;
  g.Get("enabled", grid.enabled);
  g.Get("resolution_m", grid.resolution_m, 1e-3, 10.0);
  g.Get("size_m", grid.size_m, 1e-3, 2000.0);
  g.Get("log_odds_hit", grid.log_odds_hit, 1e-6, 100.0);
  g.Get("log_odds_miss", grid.log_odds_miss, -100.0, -1e-6);
  g.Get("log_odds_limit", grid.log_odds_limit, 1e-6, 100.0);
  g.Get("occupied_half_life_s", grid.occupied_half_life_s, 0.0, 1e9);
  g.Get("behind_hit_depth_m", grid.behind_hit_depth_m, 0.0, 100.0);
  g.GetInt("behind_hit_reset_count", grid.behind_hit_reset_count, 1, 65535);
  g.GetInt("beams", grid.beams, 1, 100000);
  g.GetInt("update_every_n_scans", grid.update_every_n_scans, 1, 100000);
  if (c.localization) {
    // Localization maps nothing and keeps no session: a respawned process localizes anew, globally.
    c.localize.restarted =
        !c.checkpoint.resume_from.empty() && c.checkpoint.resume_mode == CheckpointConfig::ResumeMode::kRespawn;
    if (c.localize.restarted) c.localize.initial_pose.reset();
    c.core.grid.enabled = false;
    c.checkpoint.dir.clear();
    c.checkpoint.resume_from.clear();
  }
  try {
    c.core.Validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("fastslam.") + e.what());
  }
  return c;
}

}  // namespace ddslam::fastslam
