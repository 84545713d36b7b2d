// The aruco section: per-id marker sizes, dictionaries, mounts and noise floors, each error naming its key.
#include "node_config.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "common/config.hpp"

namespace ddslam::aruco {
namespace {

std::string ErrorOf(const std::string& yaml) {
  ConfigTree tree;
  tree.LoadText(yaml, "aruco.yaml");
  try {
    LoadNodeConfig(tree);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ArucoConfig, PerIdSizesOverrideTheDefaultSide) {
  ConfigTree tree;
  tree.LoadText("aruco:\n  marker_size_m: 0.2\n  marker_sizes_m:\n    \"23\": 0.1\n    \"40\": 0.05\n", "aruco.yaml");
  const NodeConfig c = LoadNodeConfig(tree);
  EXPECT_DOUBLE_EQ(c.marker_size_m, 0.2);
  ASSERT_EQ(c.marker_sizes_m.size(), 2u);
  EXPECT_DOUBLE_EQ(c.marker_sizes_m.at(23), 0.1);
  EXPECT_DOUBLE_EQ(c.marker_sizes_m.at(40), 0.05);
  tree.RejectUnknown();
}

TEST(ArucoConfig, ErrorsNameTheKey) {
  EXPECT_NE(ErrorOf("aruco:\n  dictionary: DICT_6X6_251\n").find("aruco.dictionary: unknown dictionary"),
            std::string::npos);
  EXPECT_NE(ErrorOf("aruco:\n  dictionary: DICT_4X4_50\n  marker_sizes_m:\n    \"60\": 0.1\n")
                .find("aruco.marker_sizes_m.60: marker ids of DICT_4X4_50 are integers 0..49"),
            std::string::npos);
  EXPECT_NE(ErrorOf("aruco:\n  marker_sizes_m:\n    seven: 0.1\n").find("aruco.marker_sizes_m.seven"),
            std::string::npos);
  EXPECT_NE(ErrorOf("aruco:\n  marker_sizes_m: 0.1\n").find("aruco.marker_sizes_m"), std::string::npos);
  EXPECT_NE(ErrorOf("aruco:\n  camera_mount: [0, 0, 0.2]\n").find("aruco.camera_mount"), std::string::npos);
  EXPECT_NE(ErrorOf("aruco:\n  marker_size_m: 0\n").find("aruco.marker_size_m"), std::string::npos);
  EXPECT_NE(ErrorOf("aruco:\n  input: bayer\n").find("aruco.input"), std::string::npos);
  EXPECT_NE(ErrorOf("aruco:\n  noise:\n    corner_sigma_px: 0\n    min_range_sigma_m: 0\n")
                .find("aruco.noise.min_range_sigma_m"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("aruco:\n  marker_sizes_m: {}\n"), "");
  // A dictionary file: the tutorial's custom one is read; anything else is named.
  const char* root = std::getenv("DDSLAM_SOURCE_DIR");
  const std::string dir = std::string(root != nullptr ? root : ".") + "/tests/data/aruco/";
  EXPECT_EQ(ErrorOf("aruco:\n  dictionary: " + dir + "tutorial_dict.yml\n  marker_sizes_m:\n    \"34\": 0.04\n"), "");
  EXPECT_NE(ErrorOf("aruco:\n  dictionary: " + dir + "tutorial_dict.yml\n  marker_sizes_m:\n    \"35\": 0.04\n")
                .find("integers 0..34"),
            std::string::npos);
  const std::string bad = ErrorOf("aruco:\n  dictionary: " + dir + "tutorial_camera_params.yml\n");
  EXPECT_NE(bad.find("aruco.dictionary"), std::string::npos) << bad;
  EXPECT_NE(bad.find("tutorial_camera_params.yml"), std::string::npos) << bad;
}

}  // namespace
}  // namespace ddslam::aruco
