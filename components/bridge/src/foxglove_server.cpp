// Foxglove WebSocket protocol, server side (see foxglove_server.hpp).
#include "bridge/foxglove_server.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>

namespace ddslam::bridge {

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out += escaped;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::vector<uint8_t> MessageDataFrame(uint32_t subscription, uint64_t time_ns, const uint8_t* data, size_t size) {
  std::vector<uint8_t> frame;
  frame.reserve(13 + size);
  frame.push_back(1);
  for (int i = 0; i < 4; ++i) frame.push_back(static_cast<uint8_t>(subscription >> (8 * i)));
  for (int i = 0; i < 8; ++i) frame.push_back(static_cast<uint8_t>(time_ns >> (8 * i)));
  frame.insert(frame.end(), data, data + size);
  return frame;
}

FoxgloveServer::FoxgloveServer(const std::string& name, ServerOptions options,
                               std::function<HttpResponse(const std::string&)> page)
    : name_(name),
      server_(std::move(options),
              ServerHandlers{[this](ClientId c, const std::string&) { OnOpen(c); },
                             [this](ClientId c, const std::string& t) { OnText(c, t); },
                             [this](ClientId c, const ClientStats& s) { OnClose(c, s); }, std::move(page)}) {}

std::string FoxgloveServer::AdvertiseJson(const std::vector<ChannelId>& ids) const {
  std::string json = "{\"op\":\"advertise\",\"channels\":[";
  for (size_t i = 0; i < ids.size(); ++i) {
    const ChannelInfo& c = channels_.at(ids[i]);
    json += std::string(i ? "," : "") + "{\"id\":" + std::to_string(ids[i]) + ",\"topic\":" + JsonString(c.topic) +
            ",\"encoding\":\"cdr\",\"schemaName\":" + JsonString(c.schema_name) +
            ",\"schema\":" + JsonString(c.schema) + ",\"schemaEncoding\":\"ros2msg\"}";
  }
  return json + "]}";
}

ChannelId FoxgloveServer::AddChannel(ChannelInfo info) {
  std::string advertise;
  std::vector<ClientId> clients;
  ChannelId id = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    id = next_channel_++;
    channels_[id] = std::move(info);
    advertise = AdvertiseJson({id});
    for (const auto& [client, subs] : subscriptions_) clients.push_back(client);
  }
  for (ClientId c : clients) server_.SendText(c, advertise);
  return id;
}

void FoxgloveServer::OnOpen(ClientId client) {
  std::string advertise;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    subscriptions_[client];
    std::vector<ChannelId> ids;
    for (const auto& [id, c] : channels_) ids.push_back(id);
    advertise = AdvertiseJson(ids);
  }
  server_.SendText(client, "{\"op\":\"serverInfo\",\"name\":" + JsonString(name_) +
                               ",\"capabilities\":[],\"supportedEncodings\":[\"cdr\"],\"metadata\":{\"ROS_DISTRO\":"
                               "\"jazzy\"},\"sessionId\":\"" +
                               std::to_string(client) + "\"}");
  server_.SendText(client, advertise);
}

void FoxgloveServer::OnClose(ClientId client, const ClientStats&) {
  std::lock_guard<std::mutex> lock(mutex_);
  subscriptions_.erase(client);
}

void FoxgloveServer::Status(ClientId client, int level, const std::string& message) {
  server_.SendText(
      client, "{\"op\":\"status\",\"level\":" + std::to_string(level) + ",\"message\":" + JsonString(message) + "}");
}

void FoxgloveServer::OnText(ClientId client, const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);  // JSON is YAML's flow style
  } catch (const YAML::Exception& e) {
    Status(client, 2, "malformed JSON: " + e.msg);
    return;
  }
  try {
    const std::string op = root.IsMap() && root["op"] ? root["op"].as<std::string>() : "";
    if (op == "subscribe") {
      std::vector<std::pair<uint32_t, ChannelId>> latched_now;
      std::vector<std::vector<uint8_t>> frames;
      std::string unknown;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        auto& subs = subscriptions_[client];
        for (const auto& s : root["subscriptions"]) {
          const auto sub = s["id"].as<uint32_t>();
          const auto channel = s["channelId"].as<ChannelId>();
          if (channels_.count(channel) == 0) {
            unknown += (unknown.empty() ? "" : ", ") + std::to_string(channel);
            continue;
          }
          subs[sub] = channel;
          const auto last = latched_.find(channel);
          if (last != latched_.end())
            frames.push_back(
                MessageDataFrame(sub, latched_time_ns_[channel], last->second.data(), last->second.size()));
        }
      }
      for (auto& f : frames) server_.SendBinary(client, std::move(f));
      if (!unknown.empty()) Status(client, 1, "subscribe: no channel " + unknown);
    } else if (op == "unsubscribe") {
      std::lock_guard<std::mutex> lock(mutex_);
      auto& subs = subscriptions_[client];
      for (const auto& s : root["subscriptionIds"]) subs.erase(s.as<uint32_t>());
    } else {
      Status(client, 1, "op '" + op + "' is not supported by this server (subscribe, unsubscribe)");
    }
  } catch (const YAML::Exception& e) {
    Status(client, 2, "malformed " + text.substr(0, 200) + ": " + e.msg);
  }
}

void FoxgloveServer::Publish(ChannelId channel, uint64_t receive_time_ns, const uint8_t* cdr, size_t size) {
  std::vector<std::pair<ClientId, uint32_t>> targets;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto info = channels_.find(channel);
    if (info == channels_.end()) return;
    if (info->second.latched) {
      latched_[channel].assign(cdr, cdr + size);
      latched_time_ns_[channel] = receive_time_ns;
    }
    for (const auto& [client, subs] : subscriptions_)
      for (const auto& [sub, ch] : subs)
        if (ch == channel) targets.emplace_back(client, sub);
  }
  for (const auto& [client, sub] : targets)
    server_.SendBinary(client, MessageDataFrame(sub, receive_time_ns, cdr, size));
}

size_t FoxgloveServer::SubscriberCount(ChannelId channel) const {
  std::lock_guard<std::mutex> lock(mutex_);
  size_t n = 0;
  for (const auto& [client, subs] : subscriptions_)
    for (const auto& [sub, ch] : subs) n += ch == channel;
  return n;
}

}  // namespace ddslam::bridge
