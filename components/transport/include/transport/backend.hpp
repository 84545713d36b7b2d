#pragma once
// The vendor-neutral DDS layer: participants and endpoints that move serialized CDR bytes. The
// Cyclone DDS and Fast DDS backends implement it; nothing above it knows which one runs, and no
// code here is written per message type.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "transport/qos.hpp"
#include "transport/transport_config.hpp"
#include "transport/wake_signal.hpp"

namespace ddslam::transport {

// What an endpoint is created for: DDS topic name, DDS type name and policies.
struct EndpointSpec {
  std::string dds_topic;
  std::string dds_type;
  EndpointQos qos;
};

// One received sample: the CDR bytes including the 4-byte encapsulation header.
struct ReceivedSample {
  std::vector<uint8_t> cdr;
  int64_t source_timestamp_ns = 0;
  uint64_t writer_id = 0;  // the writer that sent it, unique within the reader's participant
};

// A remote or local endpoint seen through discovery.
struct DiscoveredEndpoint {
  std::string dds_topic;
  std::string dds_type;
  bool is_writer = false;
  bool transient_local = false;  // durability the endpoint offers (writers) or requests (readers)
  std::string participant_key;   // identifies the participant (GUID prefix as hex)
  bool reliable = true;          // reliability the endpoint offers (writers) or requests (readers)
};

// Writes CDR bytes to one topic.
class SampleWriter {
 public:
  virtual ~SampleWriter() = default;
  // Writes one sample (bytes start with the encapsulation header). Returns false when the
  // middleware refused it or blocked longer than the QoS max_blocking_time.
  virtual bool Write(const uint8_t* cdr, size_t size) = 0;
  virtual size_t MatchedCount() const = 0;
  // Blocks until every matched reliable reader acknowledged everything written, or the timeout.
  virtual bool WaitForAcknowledgments(std::chrono::milliseconds timeout) = 0;
};

// Takes CDR bytes from one topic. The WakeSignal given at creation is raised when data arrives
// or the match count changes.
class SampleReader {
 public:
  virtual ~SampleReader() = default;
  // Moves up to `max` samples into `out` (appended); returns how many.
  virtual size_t Take(std::vector<ReceivedSample>& out, size_t max) = 0;
  virtual size_t MatchedCount() const = 0;
};

// A DDS domain participant of one vendor. Endpoints keep it alive as long as they exist.
class Participant {
 public:
  virtual ~Participant() = default;
  virtual Vendor vendor() const = 0;
  virtual uint32_t domain_id() const = 0;
  // This participant's key, as DiscoveredEndpoint::participant_key spells it for its endpoints.
  virtual std::string key() const = 0;
  // `wake` is raised on matches (writers) and on data and matches (readers); may be null.
  virtual std::unique_ptr<SampleWriter> CreateWriter(const EndpointSpec& spec, std::shared_ptr<WakeSignal> wake) = 0;
  virtual std::unique_ptr<SampleReader> CreateReader(const EndpointSpec& spec, std::shared_ptr<WakeSignal> wake) = 0;
  // Every endpoint discovery has reported so far, local ones included.
  virtual std::vector<DiscoveredEndpoint> DiscoveredEndpoints() = 0;
  // `wake` is raised whenever discovery learns or forgets an endpoint.
  virtual void NotifyOnDiscovery(std::shared_ptr<WakeSignal> wake) = 0;
};

// Creates a participant of the configured vendor on the configured domain with the configured
// discovery profile. Throws std::runtime_error with the vendor's reason on failure.
std::unique_ptr<Participant> CreateParticipant(const TransportConfig& config);

// The embedded vendor profile for a discovery mode (config/dds/*.xml): Cyclone's XML document or
// Fast DDS's XML profiles file, and for Fast DDS the participant profile name.
std::string CycloneConfigXml(Discovery discovery);
std::string FastDdsProfilesXml();
std::string FastDdsParticipantProfile(Discovery discovery);

}  // namespace ddslam::transport
