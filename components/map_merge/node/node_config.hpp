#pragma once
// Everything the map_merge process reads from configuration (node_config.cpp declares every key).
#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/topics.hpp"
#include "keys/key_set.hpp"
#include "map_merge/landmark_merge.hpp"

namespace ddslam::map_merge {

struct NodeConfig {
  std::vector<std::string> robots;  // the robots' namespaces, e.g. [robot1, robot2]
  // Each robot's landmark map, relative: resolved in the robot's namespace (/robot2/landmark_map).
  std::string robot_landmark_topic = std::string(topics::kLandmarkMap);
  std::string robot_map_frame = "map";  // each robot's map frame, under its namespace (robot2/map)
  std::string output_topic = std::string(topics::kLandmarkMap);  // the merged map (this process's /landmark_map)
  std::string tf_topic = std::string(topics::kTf);               // map -> robotN/map
  std::string map_frame = "map";                                 // the merged map's frame
  AlignmentOptions alignment;
  std::string save_dir;  // at exit: landmarks.csv and alignments.csv there ("": nothing saved)
};

// The process's keys under `map_merge:`, declared once (docs/configuration.md lists them).
const keys::KeySet<NodeConfig>& NodeKeys();
// Reads the `map_merge` section; throws ConfigError naming the key.
NodeConfig LoadNodeConfig(const ConfigTree& tree);
// The process: its executable name (the log tag), its --help line and LoadNodeConfig.
extern const ProcessInfo<NodeConfig> kProcess;

}  // namespace ddslam::map_merge
