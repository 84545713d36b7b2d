// Names of the run-time transport choices, as written in config files and environment variables.
#include "transport/transport_config.hpp"

#include "transport/topic_names.hpp"

namespace ddslam::transport {

std::string_view ToString(Vendor vendor) { return vendor == Vendor::kCycloneDds ? "cyclonedds" : "fastdds"; }

std::string_view ToString(Discovery discovery) { return discovery == Discovery::kLocalhost ? "localhost" : "lan"; }

std::optional<Vendor> ParseVendor(std::string_view text) {
  if (text == "cyclonedds") return Vendor::kCycloneDds;
  if (text == "fastdds") return Vendor::kFastDds;
  return std::nullopt;
}

std::optional<Discovery> ParseDiscovery(std::string_view text) {
  if (text == "localhost") return Discovery::kLocalhost;
  if (text == "lan") return Discovery::kLan;
  return std::nullopt;
}

QosProfile TransportConfig::ProfileFor(std::string_view topic, QosProfile fallback) const {
  for (const auto& [name, profile] : topic_qos) {
    if (ResolveTopicName(ros_namespace, name) == topic) return profile;
  }
  return fallback;
}

}  // namespace ddslam::transport
