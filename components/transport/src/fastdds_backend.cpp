// Fast DDS 2.9 backend: one generic TopicDataType moves CDR bytes for every message type.
#include "fastdds_backend.hpp"

#include <atomic>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "transport/repeat_filter.hpp"

namespace ddslam::transport {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::types::ReturnCode_t;

// What DataWriter::write receives: a view of CDR bytes (header included).
struct OutgoingCdr {
  const uint8_t* data;
  size_t size;
};

// What DataReader::take fills: a copy of the payload.
struct IncomingCdr {
  std::vector<uint8_t> bytes;
};

// The one TopicDataType of the backend: its name is the DDS type name; (de)serialization is a copy,
// because the bytes were produced (or will be checked) by the typed layer above.
class CdrBytesType : public dds::TopicDataType {
 public:
  explicit CdrBytesType(const std::string& dds_type) {
    setName(dds_type.c_str());
    m_typeSize = 1024;  // first allocation only: payloads grow as needed (dynamic memory policy)
    m_isGetKeyDefined = false;
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }

  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto* out = static_cast<const OutgoingCdr*>(data);
    if (out->size < 4 || out->size > payload->max_size) return false;
    std::memcpy(payload->data, out->data, out->size);
    payload->length = static_cast<uint32_t>(out->size);
    payload->encapsulation = out->data[1] == 1 ? CDR_LE : CDR_BE;
    return true;
  }

  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    auto* in = static_cast<IncomingCdr*>(data);
    in->bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }

  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto size = static_cast<uint32_t>(static_cast<const OutgoingCdr*>(data)->size);
    return [size] { return size; };
  }

  void* createData() override { return new IncomingCdr(); }
  void deleteData(void* data) override { delete static_cast<IncomingCdr*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

Duration_t ToDuration(std::chrono::milliseconds ms) {
  return Duration_t(static_cast<int32_t>(ms.count() / 1000), static_cast<uint32_t>((ms.count() % 1000) * 1000000));
}

template <typename EndpointQosT>
void ApplyCommon(const EndpointQos& q, EndpointQosT& out) {
  out.reliability().kind =
      q.reliability == Reliability::kReliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  out.reliability().max_blocking_time = ToDuration(q.max_blocking_time);
  out.durability().kind =
      q.durability == Durability::kTransientLocal ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  out.history().kind = q.history == History::kKeepAll ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
  out.history().depth = q.depth;
  if (q.history == History::kKeepAll) {
    out.resource_limits().max_samples = q.depth;
    out.resource_limits().max_instances = 1;
    out.resource_limits().max_samples_per_instance = q.depth;
    out.resource_limits().allocated_samples = std::min(q.depth, 32);
  }
  // Message sizes vary (a 4000x4000 map is 16 MB): allocate payloads by size, reuse them.
  out.endpoint().history_memory_policy = rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  out.data_sharing().off();
}

std::string GuidPrefixHex(const rtps::GUID_t& guid) {
  std::ostringstream s;
  s << guid.guidPrefix;
  return s.str();
}

// Raised on match changes of one writer.
class WriterListener : public dds::DataWriterListener {
 public:
  explicit WriterListener(std::shared_ptr<WakeSignal> wake) : wake_(std::move(wake)) {}
  void on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& status) override {
    matched_.store(static_cast<size_t>(status.current_count));
    if (wake_) wake_->Notify();
  }
  std::atomic<size_t> matched_{0};

 private:
  std::shared_ptr<WakeSignal> wake_;
};

// Raised on data and match changes of one reader.
class ReaderListener : public dds::DataReaderListener {
 public:
  explicit ReaderListener(std::shared_ptr<WakeSignal> wake) : wake_(std::move(wake)) {}
  void on_data_available(dds::DataReader*) override {
    if (wake_) wake_->Notify();
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& status) override {
    matched_.store(static_cast<size_t>(status.current_count));
    if (wake_) wake_->Notify();
  }
  std::atomic<size_t> matched_{0};

 private:
  std::shared_ptr<WakeSignal> wake_;
};

// Records every endpoint that discovery reports.
class DiscoveryListener : public dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    Record(info.status == rtps::WriterDiscoveryInfo::DISCOVERED_WRITER,
           info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER, true,
           info.info.m_qos.m_durability.kind == dds::TRANSIENT_LOCAL_DURABILITY_QOS,
           info.info.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS, info.info.guid(),
           info.info.topicName().to_string(), info.info.typeName().to_string());
  }
  void on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    Record(info.status == rtps::ReaderDiscoveryInfo::DISCOVERED_READER,
           info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER, false,
           info.info.m_qos.m_durability.kind == dds::TRANSIENT_LOCAL_DURABILITY_QOS,
           info.info.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS, info.info.guid(),
           info.info.topicName().to_string(), info.info.typeName().to_string());
  }

  void SetWake(std::shared_ptr<WakeSignal> wake) {
    std::lock_guard<std::mutex> lock(mutex_);
    wake_ = std::move(wake);
  }

  std::vector<DiscoveredEndpoint> Snapshot() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<DiscoveredEndpoint> all;
    for (const auto& entry : endpoints_) all.push_back(entry.second);
    return all;
  }

 private:
  void Record(bool discovered, bool removed, bool is_writer, bool transient_local, bool reliable,
              const rtps::GUID_t& guid, std::string topic, std::string type) {
    std::ostringstream key;
    key << guid;
    std::shared_ptr<WakeSignal> wake;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (removed) {
        endpoints_.erase(key.str());
      } else if (discovered) {
        endpoints_[key.str()] = DiscoveredEndpoint{std::move(topic), std::move(type),     is_writer,
                                                   transient_local,  GuidPrefixHex(guid), reliable};
      }
      wake = wake_;
    }
    if (wake) wake->Notify();
  }

  std::mutex mutex_;
  std::map<std::string, DiscoveredEndpoint> endpoints_;
  std::shared_ptr<WakeSignal> wake_;
};

// Turns on DDS Security with the enclave's files: Fast DDS's builtin PKI-DH, Access-Permissions and
// AES-GCM-GMAC plugins.
void AddSecurityProperties(const SecurityConfig& security, dds::DomainParticipantQos& qos) {
  if (!security.enabled) return;
  EnclaveFiles files;
  try {
    files = LocateEnclave(security);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("fastdds: dds.security: ") + e.what());
  }
  auto& properties = qos.properties().properties();
  const auto set = [&](const std::string& name, const std::string& value) { properties.emplace_back(name, value); };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", "file://" + files.identity_ca);
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", "file://" + files.certificate);
  set("dds.sec.auth.builtin.PKI-DH.private_key", "file://" + files.private_key);
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", "file://" + files.permissions_ca);
  set("dds.sec.access.builtin.Access-Permissions.governance", "file://" + files.governance);
  set("dds.sec.access.builtin.Access-Permissions.permissions", "file://" + files.permissions);
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

// The participant and everything endpoints share; kept alive by every endpoint.
class FastCore {
 public:
  FastCore(const TransportConfig& config)
      : domain_id_(config.domain_id),
        refusal_hint_(config.security.enabled
                          ? " (not allowed by the permissions of enclave " + config.security.enclave + "?)"
                          : "") {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    static std::once_flag profiles_loaded;
    static bool profiles_ok = false;
    std::call_once(profiles_loaded, [&] {
      const std::string xml = FastDdsProfilesXml();
      profiles_ok = factory->load_XML_profiles_string(xml.c_str(), xml.size()) == ReturnCode_t::RETCODE_OK;
    });
    if (!profiles_ok)
      throw std::runtime_error("fastdds: the embedded XML profiles (config/dds/fastdds.xml) did not load");
    const std::string profile = FastDdsParticipantProfile(config.discovery);
    dds::DomainParticipantQos qos;
    if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("fastdds: no participant profile " + profile + " in config/dds/fastdds.xml");
    }
    AddSecurityProperties(config.security, qos);
    participant_ = factory->create_participant(static_cast<dds::DomainId_t>(config.domain_id), qos, &discovery_,
                                               dds::StatusMask::none());
    if (participant_ == nullptr) {
      throw std::runtime_error("fastdds: cannot create a participant on domain " + std::to_string(config.domain_id) +
                               " with profile " + profile +
                               (config.security.enabled
                                    ? " and the security of enclave " + config.security.enclave +
                                          " (its certificate, permissions or governance was refused)"
                                    : std::string()));
    }
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (publisher_ == nullptr || subscriber_ == nullptr)
      throw std::runtime_error("fastdds: cannot create publisher/subscriber");
  }

  ~FastCore() {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  FastCore(const FastCore&) = delete;
  FastCore& operator=(const FastCore&) = delete;

  // The topic for a name, created once per participant (Fast DDS refuses a second create_topic).
  dds::Topic* TopicFor(const std::string& name, const std::string& type) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (types_.count(type) == 0) {
      dds::TypeSupport support(new CdrBytesType(type));
      if (support.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error("fastdds: cannot register type " + type);
      }
      types_.emplace(type, support);
    }
    auto it = topics_.find(name);
    if (it != topics_.end()) {
      if (it->second->get_type_name() != type) {
        throw std::runtime_error("topic '" + name + "' is already used with type " + it->second->get_type_name() +
                                 ", not " + type);
      }
      return it->second;
    }
    dds::Topic* topic = participant_->create_topic(name, type, dds::TOPIC_QOS_DEFAULT);
    if (topic == nullptr) throw std::runtime_error("fastdds: cannot create topic " + name);
    topics_.emplace(name, topic);
    return topic;
  }

  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  DiscoveryListener discovery_;
  uint32_t domain_id_;
  std::string refusal_hint_;  // why creating an endpoint may fail: security permissions

 private:
  std::mutex mutex_;
  std::map<std::string, dds::TypeSupport> types_;
  std::map<std::string, dds::Topic*> topics_;
};

class FastWriter : public SampleWriter {
 public:
  FastWriter(std::shared_ptr<FastCore> core, const EndpointSpec& spec, std::shared_ptr<WakeSignal> wake)
      : core_(std::move(core)),
        listener_(std::move(wake)),
        keep_all_(spec.qos.history == History::kKeepAll && spec.qos.reliability == Reliability::kReliable),
        max_blocking_(spec.qos.max_blocking_time) {
    dds::Topic* topic = core_->TopicFor(spec.dds_topic, spec.dds_type);
    dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
    ApplyCommon(spec.qos, qos);
    qos.reliable_writer_qos().times.heartbeatPeriod = ToDuration(spec.qos.heartbeat_period);
    writer_ = core_->publisher_->create_datawriter(topic, qos, &listener_, dds::StatusMask::publication_matched());
    if (writer_ == nullptr) {
      throw std::runtime_error("fastdds: cannot create a writer on " + spec.dds_topic + core_->refusal_hint_);
    }
  }
  ~FastWriter() override {
    writer_->set_listener(nullptr);
    core_->publisher_->delete_datawriter(writer_);
  }

  bool Write(const uint8_t* cdr, size_t size) override {
    OutgoingCdr sample{cdr, size};
    if (writer_->write(&sample)) return true;
    if (!keep_all_) return false;
    // Fast DDS 2.9 fails a KEEP_ALL write at once when its history is full instead of blocking
    // (measured: every 33rd write with a 32-sample history). Block here instead, on the writer's
    // acknowledgment condition, up to the QoS max_blocking_time, then write again.
    const auto deadline = std::chrono::steady_clock::now() + max_blocking_;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (writer_->wait_for_acknowledgments(ToDuration(left)) != ReturnCode_t::RETCODE_OK) return false;
      if (writer_->write(&sample)) return true;
    }
    return false;
  }
  size_t MatchedCount() const override { return listener_.matched_.load(); }
  bool WaitForAcknowledgments(std::chrono::milliseconds timeout) override {
    return writer_->wait_for_acknowledgments(ToDuration(timeout)) == ReturnCode_t::RETCODE_OK;
  }

 private:
  std::shared_ptr<FastCore> core_;
  WriterListener listener_;
  bool keep_all_;
  std::chrono::milliseconds max_blocking_;
  dds::DataWriter* writer_ = nullptr;
};

class FastReader : public SampleReader {
 public:
  FastReader(std::shared_ptr<FastCore> core, const EndpointSpec& spec, std::shared_ptr<WakeSignal> wake)
      : core_(std::move(core)), listener_(std::move(wake)) {
    dds::Topic* topic = core_->TopicFor(spec.dds_topic, spec.dds_type);
    dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
    ApplyCommon(spec.qos, qos);
    reader_ = core_->subscriber_->create_datareader(
        topic, qos, &listener_, dds::StatusMask::data_available() << dds::StatusMask::subscription_matched());
    if (reader_ == nullptr) {
      throw std::runtime_error("fastdds: cannot create a reader on " + spec.dds_topic + core_->refusal_hint_);
    }
  }
  ~FastReader() override {
    reader_->set_listener(nullptr);
    core_->subscriber_->delete_datareader(reader_);
  }

  size_t Take(std::vector<ReceivedSample>& out, size_t max) override {
    size_t taken = 0;
    IncomingCdr incoming;
    dds::SampleInfo info;
    while (taken < max && reader_->take_next_sample(&incoming, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ReceivedSample sample;
      sample.cdr = std::move(incoming.bytes);
      sample.source_timestamp_ns = info.source_timestamp.to_ns();
      const rtps::octet* handle = info.publication_handle.value;
      sample.writer_id = HashBytes(handle, 16);  // the writer's GUID
      out.push_back(std::move(sample));
      ++taken;
    }
    return taken;
  }
  size_t MatchedCount() const override { return listener_.matched_.load(); }

 private:
  std::shared_ptr<FastCore> core_;
  ReaderListener listener_;
  dds::DataReader* reader_ = nullptr;
};

class FastParticipant : public Participant {
 public:
  explicit FastParticipant(const TransportConfig& config) : core_(std::make_shared<FastCore>(config)) {}
  Vendor vendor() const override { return Vendor::kFastDds; }
  uint32_t domain_id() const override { return core_->domain_id_; }
  std::string key() const override { return GuidPrefixHex(core_->participant_->guid()); }
  std::unique_ptr<SampleWriter> CreateWriter(const EndpointSpec& spec, std::shared_ptr<WakeSignal> wake) override {
    return std::make_unique<FastWriter>(core_, spec, std::move(wake));
  }
  std::unique_ptr<SampleReader> CreateReader(const EndpointSpec& spec, std::shared_ptr<WakeSignal> wake) override {
    return std::make_unique<FastReader>(core_, spec, std::move(wake));
  }
  std::vector<DiscoveredEndpoint> DiscoveredEndpoints() override { return core_->discovery_.Snapshot(); }
  void NotifyOnDiscovery(std::shared_ptr<WakeSignal> wake) override { core_->discovery_.SetWake(std::move(wake)); }

 private:
  std::shared_ptr<FastCore> core_;
};

}  // namespace

std::unique_ptr<Participant> CreateFastDdsParticipant(const TransportConfig& config) {
  return std::make_unique<FastParticipant>(config);
}

}  // namespace ddslam::transport
