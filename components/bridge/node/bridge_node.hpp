#pragma once
// The bridge process: the graph's topics to Foxglove, Lichtblick and any browser. Every ROS topic
// discovery shows (or the configured ones) whose type ddslam has an IDL for is advertised with its
// ros2msg schema on a Foxglove WebSocket server (ws://HOST:8765); samples go to the subscribed
// clients with their CDR bytes unchanged, after the IDL check. Latched topics (/map, /tf_static)
// reach a new subscriber at once. A slow client loses its oldest messages (counted), never slows
// the graph. http://HOST:8765/ serves the built-in view (components/bridge/web).
#include <map>
#include <memory>
#include <string>

#include "bridge/foxglove_server.hpp"
#include "common/log.hpp"
#include "node_config.hpp"
#include "transport/node.hpp"

namespace ddslam::bridge {

class BridgeNode {
 public:
  // Throws InputError when the port cannot be bound.
  BridgeNode(const NodeConfig& config, transport::Node& node);
  void Finish();

 private:
  void Discover();
  HttpResponse Page(const std::string& path) const;

  const NodeConfig& config_;
  transport::Node& node_;
  std::unique_ptr<FoxgloveServer> server_;
  std::map<std::string, ChannelId> channels_;  // ROS topic -> channel
  uint64_t forwarded_ = 0, malformed_ = 0;
  RateLimitedLog bad_input_;
};

}  // namespace ddslam::bridge
