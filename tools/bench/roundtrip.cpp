// ddslam_bench_roundtrip: round-trip latency of a 1081-beam LaserScan between two processes.
//
//   ddslam_bench_roundtrip pong|ping IMPL VENDOR DOMAIN [SAMPLES]
//     IMPL   ddslam (the project's transport) or raw (the vendor API with its own generated type:
//            fastddsgen's PubSubType for Fast DDS, idlc's C type for Cyclone DDS)
//     VENDOR cyclonedds or fastdds
// The pong side echoes /bench/ping to /bench/pong; the ping side sends one scan, waits for its
// echo, and prints the median and p99 round trip over SAMPLES (default 2000) after 100 warm-ups.
// Both sides use the project's localhost discovery profile and the "state" QoS row (reliable,
// volatile, keep last), so only the data path differs between IMPL values.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "bench_endpoint.hpp"
#include "sensor_msgs.h"
#include "sensor_msgsPubSubTypes.h"
#include "transport/backend.hpp"
#include "transport/node.hpp"

namespace {

using namespace bench;
using ScanCpp = sensor_msgs::msg::dds_::LaserScan_;
constexpr int kWarmup = 100;

// --- the project's transport ---------------------------------------------------------------------
class DdslamEndpoint : public Endpoint {
 public:
  DdslamEndpoint(ddslam::transport::Vendor vendor, uint32_t domain, const std::string& out, const std::string& in) {
    participant_ = ddslam::transport::CreateParticipant({vendor, domain, ddslam::transport::Discovery::kLocalhost});
    wake_ = std::make_shared<ddslam::transport::WakeSignal>();
    pub_ = std::make_unique<ddslam::transport::Publisher<ScanCpp>>(*participant_, out,
                                                                   ddslam::transport::QosProfile::kState);
    sub_ = std::make_unique<ddslam::transport::Subscriber<ScanCpp>>(*participant_, in,
                                                                    ddslam::transport::QosProfile::kState, wake_);
    scan_.header().frame_id("laser");
    scan_.ranges().assign(kBeams, 1.0f);
  }
  // The transport's own wake signal: no relay thread between the middleware and the waiter.
  uint64_t Events() override { return wake_->Generation(); }
  bool WaitBeyond(uint64_t seen, milliseconds timeout) override {
    return wake_->WaitUntil(seen, steady_clock::now() + timeout) != seen;
  }
  void Send(int32_t seq) override {
    scan_.header().stamp().sec(seq);
    pub_->Publish(scan_);
  }
  int32_t Take() override {
    int32_t last = -1;
    sub_->TakeAll([&](const ScanCpp& s, const auto&) { last = s.header().stamp().sec(); });
    return last;
  }
  bool Matched() override { return pub_->MatchedCount() > 0 && sub_->MatchedCount() > 0; }

 private:
  std::unique_ptr<ddslam::transport::Participant> participant_;
  std::shared_ptr<ddslam::transport::WakeSignal> wake_;
  std::unique_ptr<ddslam::transport::Publisher<ScanCpp>> pub_;
  std::unique_ptr<ddslam::transport::Subscriber<ScanCpp>> sub_;
  ScanCpp scan_;
};

// --- raw Fast DDS with fastddsgen's own type support ---------------------------------------------
namespace fdds = eprosima::fastdds::dds;

class RawFastEndpoint : public Endpoint, public fdds::DataReaderListener {
 public:
  RawFastEndpoint(uint32_t domain, const std::string& out, const std::string& in) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    const std::string xml = ddslam::transport::FastDdsProfilesXml();
    factory->load_XML_profiles_string(xml.c_str(), xml.size());
    participant_ = factory->create_participant_with_profile(static_cast<fdds::DomainId_t>(domain), "ddslam_localhost");
    fdds::TypeSupport type(new sensor_msgs::msg::dds_::LaserScan_PubSubType());
    type.register_type(participant_);
    auto* pub_topic = participant_->create_topic("rt" + out, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    auto* sub_topic = participant_->create_topic("rt" + in, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
    wq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    wq.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    wq.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    wq.history().depth = 100;
    wq.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
    wq.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100000000);
    fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
    rq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    rq.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    rq.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    rq.history().depth = 100;
    rq.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
    writer_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)->create_datawriter(pub_topic, wq);
    reader_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(sub_topic, rq, this);
    scan_.header().frame_id("laser");
    scan_.ranges().assign(kBeams, 1.0f);
  }
  ~RawFastEndpoint() override {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  void on_data_available(fdds::DataReader*) override { mailbox.Post(); }
  void Send(int32_t seq) override {
    scan_.header().stamp().sec(seq);
    writer_->write(&scan_);
  }
  int32_t Take() override {
    int32_t last = -1;
    fdds::SampleInfo info;
    while (reader_->take_next_sample(&received_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) last = received_.header().stamp().sec();
    }
    return last;
  }
  bool Matched() override {
    fdds::PublicationMatchedStatus ps;
    fdds::SubscriptionMatchedStatus ss;
    writer_->get_publication_matched_status(ps);
    reader_->get_subscription_matched_status(ss);
    return ps.current_count > 0 && ss.current_count > 0;
  }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
  ScanCpp scan_;
  ScanCpp received_;
};

std::unique_ptr<Endpoint> Make(const std::string& impl, const std::string& vendor, uint32_t domain, bool ping) {
  const std::string out = ping ? "/bench/ping" : "/bench/pong";
  const std::string in = ping ? "/bench/pong" : "/bench/ping";
  const bool fast = vendor == "fastdds";
  if (impl == "ddslam") {
    return std::make_unique<DdslamEndpoint>(
        fast ? ddslam::transport::Vendor::kFastDds : ddslam::transport::Vendor::kCycloneDds, domain, out, in);
  }
  if (fast) return std::make_unique<RawFastEndpoint>(domain, out, in);
  return MakeRawCycloneEndpoint(domain, out, in);
}

// Waits until `ep` received sequence number `seq` (or later); false on a 5 s timeout.
bool AwaitSeq(Endpoint& ep, int32_t seq) {
  while (true) {
    const uint64_t seen = ep.Events();
    if (ep.Take() >= seq) return true;
    if (!ep.WaitBeyond(seen, milliseconds(5000))) return ep.Take() >= seq;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: ddslam_bench_roundtrip ping|pong ddslam|raw cyclonedds|fastdds DOMAIN [SAMPLES]\n";
    return 2;
  }
  const std::string role = argv[1], impl = argv[2], vendor = argv[3];
  const uint32_t domain = static_cast<uint32_t>(std::stoul(argv[4]));
  const int samples = argc > 5 ? std::stoi(argv[5]) : 2000;
  auto ep = Make(impl, vendor, domain, role == "ping");
  const auto deadline = steady_clock::now() + seconds(20);
  while (!ep->Matched()) {  // discovery, bounded
    if (steady_clock::now() > deadline) {
      std::cerr << role << ": no match\n";
      return 1;
    }
    ep->WaitBeyond(ep->Events(), milliseconds(10));
  }
  if (role == "pong") {
    for (int32_t seq = 0; seq < kWarmup + samples; ++seq) {
      if (!AwaitSeq(*ep, seq)) return 1;
      ep->Send(seq);
    }
    // Stay until the ping side has received the last echo and left.
    const auto end = steady_clock::now() + seconds(10);
    while (ep->Matched() && steady_clock::now() < end) ep->WaitBeyond(ep->Events(), milliseconds(100));
    return 0;
  }
  // Matching is not symmetric in time: the peer's reader may match this writer later than this side
  // saw its match, and a volatile writer does not resend. So the first ping repeats until echoed.
  bool echoed = false;
  for (int attempt = 0; attempt < 100 && !echoed; ++attempt) {
    ep->Send(0);
    const uint64_t seen = ep->Events();
    echoed = ep->Take() >= 0 || (ep->WaitBeyond(seen, milliseconds(100)) && ep->Take() >= 0);
  }
  if (!echoed) {
    std::cerr << "ping: the first echo never came back\n";
    return 1;
  }
  std::vector<double> rtt_us;
  for (int32_t seq = 1; seq < kWarmup + samples; ++seq) {
    const auto start = steady_clock::now();
    ep->Send(seq);
    if (!AwaitSeq(*ep, seq)) {
      std::cerr << "ping: echo " << seq << " lost\n";
      return 1;
    }
    if (seq >= kWarmup) rtt_us.push_back(duration<double, std::micro>(steady_clock::now() - start).count());
  }
  std::sort(rtt_us.begin(), rtt_us.end());
  std::printf("median_us %.1f p99_us %.1f samples %zu\n", rtt_us[rtt_us.size() / 2],
              rtt_us[static_cast<size_t>(static_cast<double>(rtt_us.size()) * 0.99)], rtt_us.size());
  return 0;
}
