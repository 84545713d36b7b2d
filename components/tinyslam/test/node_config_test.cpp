// The tinyslam section: where each scan's motion comes from, and what scans alone rule out.
#include "node_config.hpp"

#include <gtest/gtest.h>

#include "common/config.hpp"

namespace ddslam::tinyslam {
namespace {

NodeConfig Load(const std::string& yaml) {
  ConfigTree tree;
  tree.LoadText(yaml, "tinyslam.yaml");
  NodeConfig config = LoadNodeConfig(tree);
  tree.RejectUnknown();
  return config;
}

TEST(TinySlamNodeConfig, OdometryIsTheDefaultAndScansAloneNeedNoOdometryToPairWith) {
  const NodeConfig odometry = Load("tinyslam:\n  map:\n    resolution_m: 0.05\n");
  EXPECT_EQ(odometry.core.motion.source, MotionSource::kOdometry);
  EXPECT_FALSE(odometry.pairing.scans_alone);
  const NodeConfig alone = Load("tinyslam:\n  motion:\n    source: scans\n    velocity_window_s: 0.5\n");
  EXPECT_EQ(alone.core.motion.source, MotionSource::kScans);
  EXPECT_TRUE(alone.pairing.scans_alone);
  EXPECT_DOUBLE_EQ(alone.core.motion.velocity_window_s, 0.5);
}

TEST(TinySlamNodeConfig, ScansAloneAreForMappingAndBadMotionKeysAreNamed) {
  try {
    Load("tinyslam:\n  mode: localization\n  motion:\n    source: scans\n");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("motion.source"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("localization predicts from odometry"), std::string::npos) << e.what();
  }
  for (const char* bad : {"    source: gyro\n", "    max_speed_mps: 0\n", "    velocity_window_s: -1\n"}) {
    try {
      Load(std::string("tinyslam:\n  motion:\n") + bad);
      ADD_FAILURE() << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("tinyslam.motion."), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ddslam::tinyslam
