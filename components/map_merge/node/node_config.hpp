#pragma once
// Everything the map_merge process reads from configuration (node_config.cpp declares every key).
#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/topics.hpp"
#include "keys/key_set.hpp"
#include "map_merge/grid_merge.hpp"
#include "map_merge/landmark_merge.hpp"
#include "map_merge/robot_sightings.hpp"

namespace ddslam::map_merge {

struct NodeConfig {
  std::vector<std::string> robots;  // the robots' namespaces, e.g. [robot1, robot2]
  // Each robot's landmark map, relative: resolved in the robot's namespace (/robot2/landmark_map).
  std::string robot_landmark_topic = std::string(topics::kLandmarkMap);
  // Each robot's occupancy grid, trajectory and sightings of the others, relative as above.
  std::string robot_grid_topic = std::string(topics::kMap);
  std::string robot_trajectory_topic = std::string(topics::kTrajectory);
  std::string robot_sightings_topic = std::string(topics::kRobotSightings);
  std::string robot_map_frame = "map";  // each robot's map frame, under its namespace (robot2/map)
  std::string output_topic = std::string(topics::kLandmarkMap);  // the merged map (this process's /landmark_map)
  std::string grid_output_topic = std::string(topics::kMap);     // the merged grid (/map)
  std::string status_topic = "map_merge/status";                 // every robot's alignment
  std::string tf_topic = std::string(topics::kTf);               // map -> robotN/map
  std::string map_frame = "map";                                 // the merged map's frame
  AlignmentOptions alignment;
  bool merge_grids = true;       // subscribe to the robots' grids, align the ones landmarks do not, merge them
  bool use_sightings = true;     // the robots' sightings of each other tie their frames (robot_sightings.hpp)
  double update_period_s = 1.0;  // wall time between two merges of the grids and sightings while they arrive
  GridAlignmentOptions grid;
  SightingOptions sightings;
  // At exit: landmarks.csv, alignments.csv and the merged grid (map.pgm, map.yaml) there ("": nothing).
  std::string save_dir;
};

// The process's keys under `map_merge:`, declared once (docs/configuration.md lists them).
const keys::KeySet<NodeConfig>& NodeKeys();
// Reads the `map_merge` section; throws ConfigError naming the key.
NodeConfig LoadNodeConfig(const ConfigTree& tree);
// The process: its executable name (the log tag), its --help line and LoadNodeConfig.
extern const ProcessInfo<NodeConfig> kProcess;

}  // namespace ddslam::map_merge
