#pragma once
// Everything the map_server process reads from configuration (node_config.cpp declares every key).
#include <string>

#include "common/config.hpp"
#include "common/topics.hpp"
#include "grid/map_io.hpp"
#include "keys/key_set.hpp"
#include "map_server/map_store.hpp"

namespace ddslam::map_server {

struct NodeConfig {
  std::string input_topic = std::string(topics::kMap);
  std::string output_topic = std::string(topics::kMap);
  std::string frame_id = "map";
  std::string load_map_yaml;
  bool save_on_shutdown = true;
  double save_period_s = 0.0;
  StorePolicy store;  // save_prefix, mode, thresholds, on_new_session
  std::string request_topic = std::string(topics::kSaveMapRequest);
  std::string response_topic = std::string(topics::kSaveMapResponse);
};

// The process's keys under `map_server:`, declared once (docs/configuration.md lists them).
const keys::KeySet<NodeConfig>& NodeKeys();
// Reads the `map_server` section; throws ConfigError naming the key.
NodeConfig LoadNodeConfig(const ConfigTree& tree);
// The process: its executable name (the log tag), its --help line and LoadNodeConfig.
extern const ProcessInfo<NodeConfig> kProcess;

}  // namespace ddslam::map_server
