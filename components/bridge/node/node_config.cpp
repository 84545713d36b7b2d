// The bridge process's keys: where it listens and what it offers (docs/ros2.md).
#include "node_config.hpp"

#include <arpa/inet.h>

#include "common/key_loader.hpp"
#include "runtime/component.hpp"

namespace ddslam::bridge {

const ProcessInfo<NodeConfig> kProcess{
    "bridge", "Foxglove WebSocket bridge (ws://HOST:8765) and the built-in web view (http://HOST:8765/).",
    &LoadNodeConfig, &NodeKeys};

namespace {

std::optional<std::string> NotAnIpv4Address(const std::string& address) {
  in_addr parsed{};
  if (inet_pton(AF_INET, address.c_str(), &parsed) != 1) return std::string("expected an IPv4 address such as 0.0.0.0");
  return std::nullopt;
}

std::optional<std::string> NotAnAbsoluteTopic(const std::string& topic) {
  if (topic.empty() || topic.front() != '/') return std::string("not an absolute topic name");
  return std::nullopt;
}

}  // namespace

const keys::KeySet<NodeConfig>& NodeKeys() {
  using N = NodeConfig;
  using keys::Range;
  static const auto keys =
      keys::KeySet<N>()
          .Text("address", &N::address, "IPv4 address to listen on (127.0.0.1: this machine only).",
                {"address", NotAnIpv4Address})
          .Number("port", &N::port, Range::Closed(0, 65535), "",
                  "The Foxglove WebSocket and the web view (0: any free port, logged).")
          .Text("name", &N::name, "The serverInfo name Foxglove shows.")
          .Words("topics", &N::topics, "Topics to offer ([]: every ROS topic of a type ddslam has an IDL for).",
                 {"topic", NotAnAbsoluteTopic})
          .Number("max_clients", &N::max_clients, Range::Closed(1, 1024), "", "Clients served at once.")
          .Number("queue_messages", &N::queue_messages, Range::Closed(1, 1000000), "",
                  "Per client: beyond this the oldest messages are dropped (counted).")
          .Number("queue_megabytes", &N::queue_megabytes, Range::Closed(0.01, 4096.0), "MB", "Per client, likewise.")
          .Flag("web_page", &N::web_page, "Serve the built-in view at http://HOST:PORT/.")
          .Number("discovery_period_s", &N::discovery_period_s, Range::Closed(0.01, 60.0), "s",
                  "How often new topics are looked for.");
  return keys;
}

NodeConfig LoadNodeConfig(const ConfigTree& tree) { return LoadKeys(NodeKeys(), tree, "bridge"); }

}  // namespace ddslam::bridge
