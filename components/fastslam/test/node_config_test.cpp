// The fastslam section's localization keys: the mode, the map, the initial pose, and what a restart does.
#include "node_config.hpp"

#include <gtest/gtest.h>

#include "common/config.hpp"

namespace ddslam::fastslam {
namespace {

NodeConfig Load(const std::string& yaml) {
  ConfigTree tree;
  tree.LoadText(yaml, "fastslam.yaml");
  return LoadNodeConfig(tree);
}

TEST(FastSlamNodeConfig, LocalizationKeepsItsInitialPoseButARespawnLocalizesGlobally) {
  const std::string localize =
      "fastslam:\n  mode: localization\n  localization:\n    landmark_map: l.csv\n    initial_pose: [1, 2, 0.5]\n"
      "  grid:\n    enabled: true\n  checkpoint:\n    dir: /tmp/ckpt\n";
  const NodeConfig first = Load(localize);
  EXPECT_TRUE(first.localization);
  ASSERT_TRUE(first.localize.initial_pose.has_value());
  EXPECT_DOUBLE_EQ(first.localize.initial_pose->y_m, 2.0);
  EXPECT_FALSE(first.localize.restarted);
  // Localization maps nothing and keeps no session.
  EXPECT_FALSE(first.core.grid.enabled);
  EXPECT_TRUE(first.checkpoint.dir.empty());
  // The launcher's respawn_set: a restart is somewhere along the run, not at the initial pose.
  const NodeConfig respawned = Load(localize + "  resume:\n    from: /tmp/ckpt\n    mode: respawn\n");
  EXPECT_TRUE(respawned.localize.restarted);
  EXPECT_FALSE(respawned.localize.initial_pose.has_value());
  EXPECT_TRUE(respawned.checkpoint.resume_from.empty());
  // Mapping is untouched by the localization keys.
  const NodeConfig mapping = Load("fastslam:\n  grid:\n    enabled: true\n  checkpoint:\n    dir: /tmp/ckpt\n");
  EXPECT_FALSE(mapping.localization);
  EXPECT_TRUE(mapping.core.grid.enabled);
  EXPECT_EQ(mapping.checkpoint.dir, "/tmp/ckpt");
}

TEST(FastSlamNodeConfig, LocalizationErrorsNameTheKey) {
  const auto error_of = [](const std::string& yaml) -> std::string {
    try {
      Load(yaml);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("fastslam:\n  mode: localization\n").find("fastslam.localization.landmark_map"),
            std::string::npos);
  EXPECT_NE(error_of("fastslam:\n  localization:\n    initial_pose: [1, 2]\n")
                .find("fastslam.localization.initial_pose: expected [] (unknown)"),
            std::string::npos);
  EXPECT_NE(error_of("fastslam:\n  localization:\n    relocalise_after_sets: 0\n")
                .find("fastslam.localization.relocalise_after_sets"),
            std::string::npos);
  EXPECT_NE(error_of("fastslam:\n  mode: slam\n").find("fastslam.mode: expected one of mapping, localization"),
            std::string::npos);
}

}  // namespace
}  // namespace ddslam::fastslam
