#pragma once
// Everything the bridge process reads from configuration (config/bridge.yaml lists every key).
#include <cstdint>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "keys/key_set.hpp"

namespace ddslam::bridge {

struct NodeConfig {
  std::string address = "0.0.0.0";
  int64_t port = 8765;
  std::string name = "ddslam";
  std::vector<std::string> topics;  // empty: every ROS topic of a type ddslam knows
  int64_t max_clients = 16;
  int64_t queue_messages = 256;   // per client: the oldest are dropped beyond this
  double queue_megabytes = 64.0;  // per client
  bool web_page = true;           // serve the built-in view at http://HOST:PORT/
  double discovery_period_s = 0.5;
};

// The process's keys under `bridge:`, declared once (docs/configuration.md lists them).
const keys::KeySet<NodeConfig>& NodeKeys();
// Reads the `bridge` section; throws ConfigError naming the key.
NodeConfig LoadNodeConfig(const ConfigTree& tree);
// The process: its executable name (the log tag), its --help line and LoadNodeConfig.
extern const ProcessInfo<NodeConfig> kProcess;

}  // namespace ddslam::bridge
