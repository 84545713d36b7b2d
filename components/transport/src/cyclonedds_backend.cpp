// Cyclone DDS 0.10 backend: topics of the CDR-bytes sertype, dds_writecdr / dds_takecdr.
#include "cyclonedds_backend.hpp"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <atomic>
#include <cstdio>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string_view>

#include "cyclone_sertype.hpp"

namespace ddslam::transport {
namespace {

// The participant QoS that turns on DDS Security with the enclave's files (the plugins Cyclone ships:
// dds_security_auth, _ac and _crypto); nullptr when security is off. The caller frees it.
dds_qos_t* SecureParticipantQos(const SecurityConfig& security) {
  if (!security.enabled) return nullptr;
  EnclaveFiles files;
  try {
    files = LocateEnclave(security);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("cyclonedds: dds.security: ") + e.what());
  }
  const std::string plugins = DDSLAM_CYCLONE_SECURITY_DIR;
  if (plugins.empty()) {
    throw std::runtime_error(
        "cyclonedds: dds.security: this build found no Cyclone DDS security plugins "
        "(libdds_security_auth.so); rebuild after installing them");
  }
  dds_qos_t* qos = dds_create_qos();
  const auto plugin = [&](const char* kind, const char* library, const char* init, const char* finalize) {
    const std::string prefix = std::string("dds.sec.") + kind + ".library.";
    dds_qset_prop(qos, (prefix + "path").c_str(), (plugins + "/lib" + library + ".so").c_str());
    dds_qset_prop(qos, (prefix + "init").c_str(), init);
    dds_qset_prop(qos, (prefix + "finalize").c_str(), finalize);
  };
  plugin("auth", "dds_security_auth", "init_authentication", "finalize_authentication");
  plugin("crypto", "dds_security_crypto", "init_crypto", "finalize_crypto");
  plugin("access", "dds_security_ac", "init_access_control", "finalize_access_control");
  const auto file = [&](const char* property, const std::string& path) {
    dds_qset_prop(qos, property, ("file:" + path).c_str());
  };
  file("dds.sec.auth.identity_ca", files.identity_ca);
  file("dds.sec.auth.identity_certificate", files.certificate);
  file("dds.sec.auth.private_key", files.private_key);
  file("dds.sec.access.permissions_ca", files.permissions_ca);
  file("dds.sec.access.governance", files.governance);
  file("dds.sec.access.permissions", files.permissions);
  return qos;
}

std::string CycloneError(const std::string& what, dds_return_t rc) {
  return "cyclonedds: " + what + ": " + dds_strretcode(rc);
}

// Process-wide: a Cyclone domain (with its configuration) is created once per domain id.
class DomainRegistry {
 public:
  static DomainRegistry& Instance() {
    static DomainRegistry registry;
    return registry;
  }

  void Acquire(uint32_t domain_id, Discovery discovery) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& entry = domains_[domain_id];
    if (entry.users++ > 0) return;
    const std::string xml = CycloneConfigXml(discovery);
    entry.handle = dds_create_domain(domain_id, xml.c_str());
    if (entry.handle < 0) {
      const dds_return_t rc = entry.handle;
      domains_.erase(domain_id);
      throw std::runtime_error(CycloneError("cannot create domain " + std::to_string(domain_id), rc));
    }
  }

  void Release(uint32_t domain_id) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = domains_.find(domain_id);
    if (it == domains_.end() || --it->second.users > 0) return;
    dds_delete(it->second.handle);
    domains_.erase(it);
  }

 private:
  struct Entry {
    dds_entity_t handle = 0;
    int users = 0;
  };
  std::mutex mutex_;
  std::map<uint32_t, Entry> domains_;
};

// A dds_qos_t built from the project's EndpointQos, freed on scope exit.
class CycloneQos {
 public:
  CycloneQos(const EndpointQos& q, bool is_reader) : qos_(dds_create_qos()) {
    dds_qset_reliability(
        qos_, q.reliability == Reliability::kReliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
        DDS_MSECS(q.max_blocking_time.count()));
    const bool latched = q.durability == Durability::kTransientLocal;
    dds_qset_durability(qos_, latched ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    if (q.history == History::kKeepAll) {
      dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
      // Writers: a bounded history that blocks the writer. Readers stay unbounded: a Cyclone
      // reader whose KEEP_ALL history is full drops the sample yet acknowledges it (measured:
      // Fast DDS -> Cyclone lost 24 of 300), so the bound would break losslessness.
      if (!is_reader) dds_qset_resource_limits(qos_, q.depth, DDS_LENGTH_UNLIMITED, q.depth);
    } else {
      dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, q.depth);
    }
    if (latched) {
      const bool keep_all = q.history == History::kKeepAll;
      dds_qset_durability_service(qos_, 0, keep_all ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST, q.depth,
                                  keep_all ? q.depth : DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                  keep_all ? q.depth : DDS_LENGTH_UNLIMITED);
    }
    // Plain CDR only: Fast DDS 2.9 and ROS 2 readers do not accept XCDR2.
    const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
    dds_qset_data_representation(qos_, 1, &xcdr1);
  }
  ~CycloneQos() { dds_delete_qos(qos_); }
  CycloneQos(const CycloneQos&) = delete;
  CycloneQos& operator=(const CycloneQos&) = delete;
  const dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

// Listener state of one endpoint: the wake signal and the current match count.
struct EndpointEvents {
  std::shared_ptr<WakeSignal> wake;
  std::atomic<size_t> matched{0};
  void Raise() {
    if (wake) wake->Notify();
  }
};

void OnDataAvailable(dds_entity_t, void* arg) { static_cast<EndpointEvents*>(arg)->Raise(); }

void OnPublicationMatched(dds_entity_t, const dds_publication_matched_status_t status, void* arg) {
  auto* events = static_cast<EndpointEvents*>(arg);
  events->matched.store(status.current_count);
  events->Raise();
}

void OnSubscriptionMatched(dds_entity_t, const dds_subscription_matched_status_t status, void* arg) {
  auto* events = static_cast<EndpointEvents*>(arg);
  events->matched.store(status.current_count);
  events->Raise();
}

std::string GuidHex(const dds_guid_t& guid, size_t bytes) {
  std::string hex;
  char buf[3];
  for (size_t i = 0; i < bytes; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", guid.v[i]);
    hex += buf;
    if (i % 4 == 3 && i + 1 < bytes) hex += '.';
  }
  return hex;
}

// The participant, its topics and its builtin-topic readers; kept alive by every endpoint.
class CycloneCore {
 public:
  explicit CycloneCore(const TransportConfig& config) : domain_id_(config.domain_id) {
    dds_qos_t* qos = SecureParticipantQos(config.security);
    DomainRegistry::Instance().Acquire(domain_id_, config.discovery);
    participant_ = dds_create_participant(domain_id_, qos, nullptr);
    if (qos != nullptr) dds_delete_qos(qos);
    if (participant_ < 0) {
      const dds_return_t rc = participant_;
      DomainRegistry::Instance().Release(domain_id_);
      throw std::runtime_error(
          CycloneError("cannot create a participant on domain " + std::to_string(domain_id_) +
                           (config.security.enabled ? " with the security of enclave " + config.security.enclave +
                                                          " (its certificate, permissions or governance was refused)"
                                                    : std::string()),
                       rc));
    }
    // Builtin-topic readers get the current discovery state at creation and every change after.
    dds_listener_t* listener = dds_create_listener(&discovery_events_);
    dds_lset_data_available(listener, OnDiscoveryData);
    publications_ = dds_create_reader(participant_, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, listener);
    subscriptions_ = dds_create_reader(participant_, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, listener);
    dds_delete_listener(listener);
  }

  ~CycloneCore() {
    dds_delete(participant_);
    DomainRegistry::Instance().Release(domain_id_);
  }

  CycloneCore(const CycloneCore&) = delete;
  CycloneCore& operator=(const CycloneCore&) = delete;

  // The topic and its sertype, created once per participant.
  std::pair<dds_entity_t, const ddsi_sertype*> TopicFor(const std::string& name, const std::string& type) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = topics_.find(name);
    if (it != topics_.end()) {
      if (type != it->second.second->type_name) {
        throw std::runtime_error("topic '" + name + "' is already used with type " + it->second.second->type_name +
                                 ", not " + type);
      }
      return it->second;
    }
    ddsi_sertype* sertype = cyclone::NewCdrSertype(type);
    const dds_entity_t topic =
        dds_create_topic_sertype(participant_, name.c_str(), &sertype, nullptr, nullptr, nullptr);
    if (topic < 0) throw std::runtime_error(CycloneError("cannot create topic " + name + " (" + type + ")", topic));
    return topics_[name] = {topic, sertype};
  }

  void SetDiscoveryWake(std::shared_ptr<WakeSignal> wake) {
    std::lock_guard<std::mutex> lock(discovery_events_.mutex);
    discovery_events_.wake = std::move(wake);
  }

  std::vector<DiscoveredEndpoint> Discovered() {
    std::vector<DiscoveredEndpoint> all;
    ReadBuiltin(publications_, true, all);
    ReadBuiltin(subscriptions_, false, all);
    return all;
  }

  dds_entity_t participant_ = 0;
  uint32_t domain_id_;

 private:
  static void ReadBuiltin(dds_entity_t reader, bool is_writer, std::vector<DiscoveredEndpoint>& out) {
    if (reader < 0) return;
    constexpr size_t kMax = 1024;
    std::vector<void*> samples(kMax, nullptr);
    std::vector<dds_sample_info_t> infos(kMax);
    const dds_return_t n = dds_read(reader, samples.data(), infos.data(), kMax, kMax);
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data || infos[i].instance_state != DDS_IST_ALIVE) continue;
      const auto* ep = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
      // This participant's own builtin-topic readers are not application endpoints.
      if (ep->topic_name != nullptr && std::string_view(ep->topic_name).rfind("DCPS", 0) == 0) continue;
      dds_durability_kind_t durability = DDS_DURABILITY_VOLATILE;
      const bool has_durability = ep->qos != nullptr && dds_qget_durability(ep->qos, &durability);
      dds_reliability_kind_t reliability = DDS_RELIABILITY_RELIABLE;
      dds_duration_t blocking = 0;
      const bool has_reliability = ep->qos != nullptr && dds_qget_reliability(ep->qos, &reliability, &blocking);
      out.push_back({ep->topic_name ? ep->topic_name : "", ep->type_name ? ep->type_name : "", is_writer,
                     has_durability && durability == DDS_DURABILITY_TRANSIENT_LOCAL, GuidHex(ep->participant_key, 12),
                     !has_reliability || reliability == DDS_RELIABILITY_RELIABLE});
    }
    if (n > 0) dds_return_loan(reader, samples.data(), n);
  }

  // The wake to raise on discovery changes; set after construction, so guarded.
  struct DiscoveryEvents {
    std::mutex mutex;
    std::shared_ptr<WakeSignal> wake;
  };
  // Discovery data is read (not taken) on demand; this only reports that something changed.
  static void OnDiscoveryData(dds_entity_t reader, void* arg) {
    auto* events = static_cast<DiscoveryEvents*>(arg);
    // Reset the status, or Cyclone would not report the next arrival.
    uint32_t status = 0;
    dds_take_status(reader, &status, DDS_DATA_AVAILABLE_STATUS);
    std::lock_guard<std::mutex> lock(events->mutex);
    if (events->wake) events->wake->Notify();
  }

  DiscoveryEvents discovery_events_;
  dds_entity_t publications_ = 0;
  dds_entity_t subscriptions_ = 0;
  std::mutex mutex_;
  std::map<std::string, std::pair<dds_entity_t, const ddsi_sertype*>> topics_;
};

class CycloneWriter : public SampleWriter {
 public:
  CycloneWriter(std::shared_ptr<CycloneCore> core, const EndpointSpec& spec, std::shared_ptr<WakeSignal> wake)
      : core_(std::move(core)) {
    events_.wake = std::move(wake);
    auto [topic, sertype] = core_->TopicFor(spec.dds_topic, spec.dds_type);
    sertype_ = sertype;
    CycloneQos qos(spec.qos, false);
    dds_listener_t* listener = dds_create_listener(&events_);
    dds_lset_publication_matched(listener, OnPublicationMatched);
    writer_ = dds_create_writer(core_->participant_, topic, qos.get(), listener);
    dds_delete_listener(listener);
    if (writer_ < 0) throw std::runtime_error(CycloneError("cannot create a writer on " + spec.dds_topic, writer_));
  }
  ~CycloneWriter() override { dds_delete(writer_); }

  bool Write(const uint8_t* cdr, size_t size) override {
    return dds_writecdr(writer_, cyclone::NewCdrSerdata(sertype_, cdr, size)) == DDS_RETCODE_OK;
  }
  size_t MatchedCount() const override { return events_.matched.load(); }
  bool WaitForAcknowledgments(std::chrono::milliseconds timeout) override {
    return dds_wait_for_acks(writer_, DDS_MSECS(timeout.count())) == DDS_RETCODE_OK;
  }

 private:
  std::shared_ptr<CycloneCore> core_;
  EndpointEvents events_;
  const ddsi_sertype* sertype_ = nullptr;
  dds_entity_t writer_ = 0;
};

class CycloneReader : public SampleReader {
 public:
  CycloneReader(std::shared_ptr<CycloneCore> core, const EndpointSpec& spec, std::shared_ptr<WakeSignal> wake)
      : core_(std::move(core)) {
    events_.wake = std::move(wake);
    const dds_entity_t topic = core_->TopicFor(spec.dds_topic, spec.dds_type).first;
    CycloneQos qos(spec.qos, true);
    dds_listener_t* listener = dds_create_listener(&events_);
    dds_lset_data_available(listener, OnDataAvailable);
    dds_lset_subscription_matched(listener, OnSubscriptionMatched);
    reader_ = dds_create_reader(core_->participant_, topic, qos.get(), listener);
    dds_delete_listener(listener);
    if (reader_ < 0) throw std::runtime_error(CycloneError("cannot create a reader on " + spec.dds_topic, reader_));
  }
  ~CycloneReader() override { dds_delete(reader_); }

  size_t Take(std::vector<ReceivedSample>& out, size_t max) override {
    constexpr uint32_t kBatch = 64;
    ddsi_serdata* batch[kBatch];
    dds_sample_info_t infos[kBatch];
    size_t taken = 0;
    while (taken < max) {
      const uint32_t want = static_cast<uint32_t>(std::min<size_t>(kBatch, max - taken));
      const dds_return_t n = dds_takecdr(reader_, batch, want, infos, DDS_ANY_STATE);
      if (n <= 0) break;
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) {
          ReceivedSample sample;
          sample.cdr.resize(ddsi_serdata_size(batch[i]));
          ddsi_serdata_to_ser(batch[i], 0, sample.cdr.size(), sample.cdr.data());
          sample.source_timestamp_ns = infos[i].source_timestamp;
          sample.writer_id = infos[i].publication_handle;
          out.push_back(std::move(sample));
          ++taken;
        }
        ddsi_serdata_unref(batch[i]);
      }
      if (static_cast<uint32_t>(n) < want) break;
    }
    return taken;
  }
  size_t MatchedCount() const override { return events_.matched.load(); }

 private:
  std::shared_ptr<CycloneCore> core_;
  EndpointEvents events_;
  dds_entity_t reader_ = 0;
};

class CycloneParticipant : public Participant {
 public:
  explicit CycloneParticipant(const TransportConfig& config) : core_(std::make_shared<CycloneCore>(config)) {}
  Vendor vendor() const override { return Vendor::kCycloneDds; }
  uint32_t domain_id() const override { return core_->domain_id_; }
  std::string key() const override {
    dds_guid_t guid{};
    if (dds_get_guid(core_->participant_, &guid) != DDS_RETCODE_OK) return "";
    return GuidHex(guid, 12);
  }
  std::unique_ptr<SampleWriter> CreateWriter(const EndpointSpec& spec, std::shared_ptr<WakeSignal> wake) override {
    return std::make_unique<CycloneWriter>(core_, spec, std::move(wake));
  }
  std::unique_ptr<SampleReader> CreateReader(const EndpointSpec& spec, std::shared_ptr<WakeSignal> wake) override {
    return std::make_unique<CycloneReader>(core_, spec, std::move(wake));
  }
  std::vector<DiscoveredEndpoint> DiscoveredEndpoints() override { return core_->Discovered(); }
  void NotifyOnDiscovery(std::shared_ptr<WakeSignal> wake) override { core_->SetDiscoveryWake(std::move(wake)); }

 private:
  std::shared_ptr<CycloneCore> core_;
};

}  // namespace

std::unique_ptr<Participant> CreateCycloneDdsParticipant(const TransportConfig& config) {
  return std::make_unique<CycloneParticipant>(config);
}

}  // namespace ddslam::transport
