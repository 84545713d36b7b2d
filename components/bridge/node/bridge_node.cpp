// The bridge process (see bridge_node.hpp).
#include "bridge_node.hpp"

#include <algorithm>
#include <chrono>

#include "runtime/node_runner.hpp"
#include "transport/cdr_walker.hpp"
#include "transport/embedded_files.hpp"
#include "transport/idl_schema.hpp"
#include "transport/ros2msg.hpp"
#include "transport/topic_discovery.hpp"

namespace ddslam::bridge {

BridgeNode::BridgeNode(const NodeConfig& config, transport::Node& node)
    : config_(config), node_(node), bad_input_(std::chrono::seconds(5)) {
  ServerOptions options;
  options.address = config.address;
  options.port = static_cast<uint16_t>(config.port);
  options.subprotocols = {"foxglove.websocket.v1", "foxglove.sdk.v1"};
  options.max_clients = static_cast<size_t>(config.max_clients);
  options.queue_frames = static_cast<size_t>(config.queue_messages);
  options.queue_bytes = static_cast<size_t>(config.queue_megabytes * 1024 * 1024);
  try {
    server_ =
        std::make_unique<FoxgloveServer>(config.name, options, [this](const std::string& path) { return Page(path); });
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("bridge: ") + e.what());
  }
  LogInfo("bridge: Foxglove WebSocket on ws://", config.address, ":", server_->port(),
          config.web_page
              ? " and the web view on http://" + config.address + ":" + std::to_string(server_->port()) + "/"
              : std::string());
  node_.participant().NotifyOnDiscovery(node_.wake());
  Discover();
  node_.AddTimer(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(config.discovery_period_s)),
      [this] { Discover(); });
}

void BridgeNode::Discover() {
  const idl::Schema& schema = idl::Schema::Builtin();
  for (const auto& [topic, writers] : transport::WrittenTopics(node_.participant())) {
    if (channels_.count(topic) > 0) continue;
    if (!config_.topics.empty() &&
        std::find(config_.topics.begin(), config_.topics.end(), topic) == config_.topics.end())
      continue;
    const idl::StructDef* type = schema.Find(writers.dds_type);
    if (type == nullptr) {
      channels_[topic] = 0;  // not again
      LogWarn("bridge: ", topic, " has type ", idl::RosTypeName(writers.dds_type), ", which ddslam has no IDL for");
      continue;
    }
    ChannelInfo info{topic, idl::RosTypeName(writers.dds_type), idl::Ros2MsgSchema(schema, writers.dds_type),
                     writers.all_transient_local};
    const ChannelId channel = server_->AddChannel(std::move(info));
    channels_[topic] = channel;
    // A viewer: latched (and lossless) writers with a reliable keep-last reader, which never holds
    // a writer back; everything else best effort.
    const auto profile = writers.all_transient_local ? transport::QosProfile::kLatched : transport::QosProfile::kSensor;
    node_.SubscribeRaw(topic, writers.dds_type, transport::ReaderQos(profile),
                       [this, topic = topic, channel, type](const transport::ReceivedSample& s) {
                         const idl::WalkResult check = idl::ValidateCdr(*type, s.cdr.data(), s.cdr.size());
                         if (!check.ok) {
                           ++malformed_;
                           bad_input_.Warn("bridge: ", topic, ": dropped a malformed sample: ", check.Describe());
                           return;
                         }
                         const auto now = std::chrono::system_clock::now().time_since_epoch();
                         server_->Publish(
                             channel,
                             static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(now).count()),
                             s.cdr.data(), s.cdr.size());
                         ++forwarded_;
                       });
    LogInfo("bridge: advertising ", topic, " [", idl::RosTypeName(writers.dds_type), "]");
  }
}

HttpResponse BridgeNode::Page(const std::string& path) const {
  if (!config_.web_page) return {404, "text/plain", "the web view is off (bridge.web_page)\n"};
  const std::string file = path == "/" || path.rfind("/?", 0) == 0 ? "index.html" : path.substr(1);
  for (const embedded::File& f : embedded::WebFiles()) {
    if (f.name != file) continue;
    const bool js = file.size() > 3 && file.compare(file.size() - 3, 3, ".js") == 0;
    return {200, js ? "text/javascript; charset=utf-8" : "text/html; charset=utf-8", std::string(f.text)};
  }
  return {404, "text/plain", "not found: " + path + "\n"};
}

void BridgeNode::Finish() {
  LogInfo("bridge: forwarded ", forwarded_, " messages; dropped ", server_->dropped_total(),
          " for slow clients; malformed ", malformed_);
}

}  // namespace ddslam::bridge
