// The QoS table of DESIGN.md section 4.
#include "transport/qos.hpp"

#include <array>
#include <utility>

namespace ddslam::transport {
namespace {

using std::chrono::milliseconds;

constexpr int32_t kSensorDepth = 5;
constexpr int32_t kLosslessSampleLimit = 32;  // KEEP_ALL bound: a full history blocks the writer
constexpr int32_t kStateDepth = 100;
constexpr milliseconds kLosslessMaxBlocking{30000};

}  // namespace

EndpointQos WriterQos(QosProfile profile) {
  EndpointQos q;
  switch (profile) {
    case QosProfile::kSensor:
      // RELIABLE so that a reliable reader (rviz2's default) matches; a best-effort reader never
      // makes this writer wait.
      q.reliability = Reliability::kReliable;
      q.depth = kSensorDepth;
      break;
    case QosProfile::kLossless:
      // TRANSIENT_LOCAL although the design table says VOLATILE: matching is not symmetric in time,
      // and a volatile reader whose side of discovery completes after the writer's treats what the
      // writer already sent as history and never receives it (measured: 32 of 40 scans lost from a
      // Fast DDS writer). Transient-local readers fetch those samples; volatile readers still match.
      q.durability = Durability::kTransientLocal;
      q.history = History::kKeepAll;
      q.depth = kLosslessSampleLimit;
      q.max_blocking_time = kLosslessMaxBlocking;
      break;
    case QosProfile::kLatched:
      q.durability = Durability::kTransientLocal;
      q.depth = 1;
      break;
    case QosProfile::kState: q.depth = kStateDepth; break;
  }
  return q;
}

EndpointQos ReaderQos(QosProfile profile) {
  EndpointQos q = WriterQos(profile);
  if (profile == QosProfile::kSensor) q.reliability = Reliability::kBestEffort;
  return q;
}

namespace {
constexpr std::array<std::pair<QosProfile, std::string_view>, 4> kProfileNames{{
    {QosProfile::kSensor, "sensor"},
    {QosProfile::kLossless, "lossless"},
    {QosProfile::kLatched, "latched"},
    {QosProfile::kState, "state"},
}};
}  // namespace

std::string_view ToString(QosProfile profile) {
  for (const auto& [p, name] : kProfileNames) {
    if (p == profile) return name;
  }
  return "?";
}

std::optional<QosProfile> ParseQosProfile(std::string_view text) {
  for (const auto& [p, name] : kProfileNames) {
    if (name == text) return p;
  }
  return std::nullopt;
}

}  // namespace ddslam::transport
