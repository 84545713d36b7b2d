#pragma once
// The server side of the Foxglove WebSocket protocol (foxglove.websocket.v1, as foxglove_bridge
// speaks it): serverInfo and the advertised channels when a client connects, subscribe and
// unsubscribe, and message data frames (opcode 1, subscription id, receive time, the CDR bytes
// unchanged). Latched channels keep their last message, which a new subscriber gets at once.
// Client mistakes (bad JSON, unknown channels or ops) get a status message, never a crash.
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "bridge/websocket_server.hpp"

namespace ddslam::bridge {

using ChannelId = uint32_t;

// One advertised topic.
struct ChannelInfo {
  std::string topic;
  std::string schema_name;  // e.g. nav_msgs/msg/OccupancyGrid
  std::string schema;       // ros2msg text
  bool latched = false;
};

class FoxgloveServer {
 public:
  // `page` answers plain GETs (the built-in web view).
  FoxgloveServer(const std::string& name, ServerOptions options, std::function<HttpResponse(const std::string&)> page);

  // Advertises a channel to every client (and to each new one).
  ChannelId AddChannel(ChannelInfo info);
  // Sends to every subscriber of the channel; thread-safe.
  void Publish(ChannelId channel, uint64_t receive_time_ns, const uint8_t* cdr, size_t size);

  uint16_t port() const { return server_.port(); }
  size_t client_count() const { return server_.Clients().size(); }
  uint64_t dropped_total() const { return server_.dropped_total(); }
  // Subscribers of a channel now (for tests and the node's status log).
  size_t SubscriberCount(ChannelId channel) const;

 private:
  void OnOpen(ClientId client);
  void OnText(ClientId client, const std::string& text);
  void OnClose(ClientId client, const ClientStats& stats);
  void Status(ClientId client, int level, const std::string& message);
  std::string AdvertiseJson(const std::vector<ChannelId>& channels) const;  // callers hold mutex_

  std::string name_;
  mutable std::mutex mutex_;
  std::map<ChannelId, ChannelInfo> channels_;
  std::map<ChannelId, std::vector<uint8_t>> latched_;  // last message data payload (CDR) and its time
  std::map<ChannelId, uint64_t> latched_time_ns_;
  // Per client: subscription id -> channel.
  std::map<ClientId, std::map<uint32_t, ChannelId>> subscriptions_;
  ChannelId next_channel_ = 1;
  WebSocketServer server_;  // last: its thread calls back into the members above
};

// JSON string literal of `s` (quotes, backslashes and control characters escaped).
std::string JsonString(const std::string& s);
// The message data frame payload: opcode 1, subscription id (LE u32), time (LE u64), data.
std::vector<uint8_t> MessageDataFrame(uint32_t subscription, uint64_t time_ns, const uint8_t* data, size_t size);

}  // namespace ddslam::bridge
