#pragma once
// Which DDS implementation and domain a process uses, chosen at run time.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "transport/qos.hpp"
#include "transport/security.hpp"

namespace ddslam::transport {

// The DDS implementation behind every endpoint of a process.
enum class Vendor { kCycloneDds, kFastDds };

// How participants find each other: this host only, or the local network (multicast).
enum class Discovery { kLocalhost, kLan };

// The `dds:` section of every component's configuration.
struct TransportConfig {
  Vendor vendor = Vendor::kCycloneDds;
  uint32_t domain_id = 0;                 // 0..232 (RTPS port formula limit)
  Discovery discovery = Discovery::kLan;  // ROS 2's out-of-the-box discovery, for nodes and CLI alike
  // The ROS namespace the process's relative topic names resolve in ("" or "/": the root; "/robot2":
  // `scan` is /robot2/scan) and its tf frames carry (robot2/map); absolute names (/clock) stay.
  std::string ros_namespace;
  // Per-topic QoS profile overrides (`dds.topic_qos./scan: lossless`), e.g. for a lossless replay
  // graph; topics not listed keep the profile their component chose. A relative name (`scan`)
  // resolves in the namespace like the component's own.
  std::map<std::string, QosProfile> topic_qos;
  // DDS Security (`dds.security`): off unless enabled with a keystore and this process's enclave.
  SecurityConfig security;

  // The profile of the resolved topic `topic` (/robot2/scan).
  QosProfile ProfileFor(std::string_view topic, QosProfile fallback) const;
};

std::string_view ToString(Vendor vendor);
std::string_view ToString(Discovery discovery);
std::optional<Vendor> ParseVendor(std::string_view text);
std::optional<Discovery> ParseDiscovery(std::string_view text);

constexpr uint32_t kMaxDomainId = 232;

}  // namespace ddslam::transport
