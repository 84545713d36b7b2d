// The MCAP recorder (see recorder.hpp).
#include "recorder.hpp"

#include <algorithm>
#include <chrono>

#include "common/log.hpp"
#include "rosbag/bag_reader.hpp"
#include "transport/cdr_walker.hpp"
#include "transport/ros2msg.hpp"
#include "transport/topic_discovery.hpp"

namespace ddslam::rosbag {

Recorder::Recorder(const std::string& path, RecorderOptions options, transport::Node& node)
    : options_(std::move(options)), node_(node), writer_(path, options_.writer) {
  node_.participant().NotifyOnDiscovery(node_.wake());
  node_.AddTimer(std::chrono::milliseconds(100), [this] { Discover(); });
}

Recorder::~Recorder() {
  try {
    Close();
  } catch (const std::exception& e) {
    LogError("record: ", e.what());
  }
}

void Recorder::Add(const std::string& topic, const std::string& dds_type, transport::QosProfile profile) {
  if (channels_.count(topic) > 0) return;
  const idl::Schema& schema = idl::Schema::Builtin();
  const idl::StructDef* type = schema.Find(dds_type);
  if (type == nullptr) {
    if (unknown_.insert(topic + " (" + idl::RosTypeName(dds_type) + ")").second)
      LogWarn("record: ", topic, " has type ", idl::RosTypeName(dds_type),
              ", which ddslam has no IDL for: not recorded");
    return;
  }
  auto schema_id = schemas_.find(dds_type);
  if (schema_id == schemas_.end()) {
    const std::string text = idl::Ros2MsgSchema(schema, dds_type);
    schema_id = schemas_
                    .emplace(dds_type, writer_.AddSchema(idl::RosTypeName(dds_type), "ros2msg",
                                                         std::vector<uint8_t>(text.begin(), text.end())))
                    .first;
  }
  const transport::EndpointQos writer_qos = transport::WriterQos(profile);
  RecordedQos offered;
  offered.reliable = profile != transport::QosProfile::kSensor;  // sensor readers are best effort
  offered.transient_local = writer_qos.durability == transport::Durability::kTransientLocal;
  const uint16_t channel =
      writer_.AddChannel(schema_id->second, topic, "cdr",
                         {{"offered_qos_profiles", OfferedQosYaml(offered, static_cast<uint32_t>(writer_qos.depth))}});
  channels_[topic] = channel;
  node_.SubscribeRaw(
      topic, dds_type, transport::ReaderQos(profile),
      [this, topic, channel, type](const transport::ReceivedSample& s) { OnSample(topic, channel, *type, s); });
}

void Recorder::Discover() {
  for (const auto& [topic, writers] : transport::WrittenTopics(node_.participant())) {
    if (channels_.count(topic) > 0) continue;
    const bool wanted =
        options_.all || std::find(options_.topics.begin(), options_.topics.end(), topic) != options_.topics.end();
    if (!wanted) continue;
    // Transient-local writers (latched or lossless): a reliable transient-local keep-all reader gets
    // both kinds whole; volatile reliable writers: a reliable volatile reader; best effort: best effort.
    const auto profile = writers.all_transient_local ? transport::QosProfile::kLossless
                         : writers.all_reliable      ? transport::QosProfile::kState
                                                     : transport::QosProfile::kSensor;
    Add(topic, writers.dds_type, profile);
  }
}

void Recorder::OnSample(const std::string& topic, uint16_t channel, const idl::StructDef& type,
                        const transport::ReceivedSample& s) {
  const idl::WalkResult check = idl::ValidateCdr(type, s.cdr.data(), s.cdr.size());
  if (!check.ok) {
    if (++malformed_ == 1 || malformed_ % 1000 == 0)
      LogWarn("record: ", topic, ": not recording a malformed sample (", malformed_, " so far): ", check.Describe());
    return;
  }
  const auto now_ns = static_cast<uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
  const uint64_t published_ns = s.source_timestamp_ns > 0 ? static_cast<uint64_t>(s.source_timestamp_ns) : now_ns;
  writer_.Write(channel, now_ns, published_ns, s.cdr.data(), s.cdr.size());
}

void Recorder::Close() { writer_.Close(); }

}  // namespace ddslam::rosbag
