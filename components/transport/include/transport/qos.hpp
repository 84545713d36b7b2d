#pragma once
// The project's one QoS table (DESIGN.md section 4): named profiles with every policy explicit,
// applied the same way by both vendor backends.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string_view>

namespace ddslam::transport {

// The named QoS profiles a topic can use.
enum class QosProfile {
  kSensor,    // 40 Hz streams: RELIABLE writer, BEST_EFFORT reader, KEEP_LAST 5, VOLATILE
  kLossless,  // replay and evaluation: RELIABLE, KEEP_ALL (writer blocks), VOLATILE
  kLatched,   // maps and static transforms: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1
  kState,     // tf, poses, status: RELIABLE, VOLATILE, KEEP_LAST 100
};

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };
enum class History { kKeepLast, kKeepAll };

// Every policy one endpoint is created with.
struct EndpointQos {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  History history = History::kKeepLast;
  int32_t depth = 1;                                 // KEEP_LAST depth, or the KEEP_ALL sample limit
  std::chrono::milliseconds max_blocking_time{100};  // how long a write may block on a full history
  std::chrono::milliseconds heartbeat_period{100};   // reliable writers (Fast DDS's default is 3 s)
};

EndpointQos WriterQos(QosProfile profile);
EndpointQos ReaderQos(QosProfile profile);

std::string_view ToString(QosProfile profile);
std::optional<QosProfile> ParseQosProfile(std::string_view text);

}  // namespace ddslam::transport
