// Raw Cyclone DDS side of the round-trip benchmark: the vendor's own C API and idlc's type.
#include <dds/dds.h>

#include <cstring>
#include <vector>

#include "bench_endpoint.hpp"
#include "cyclonedds_c/sensor_msgs.h"  // idlc C types (a path of its own: fastddsgen also writes sensor_msgs.h)
#include "transport/backend.hpp"

namespace bench {
namespace {

// --- raw Cyclone DDS with idlc's C type ----------------------------------------------------------
class RawCycloneEndpoint : public Endpoint {
 public:
  RawCycloneEndpoint(uint32_t domain, const std::string& out, const std::string& in) {
    const std::string xml = ddslam::transport::CycloneConfigXml(ddslam::transport::Discovery::kLocalhost);
    domain_ = dds_create_domain(domain, xml.c_str());
    participant_ = dds_create_participant(domain, nullptr, nullptr);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 100);
    const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
    dds_qset_data_representation(qos, 1, &xcdr1);
    const auto* desc = &sensor_msgs_msg_dds__LaserScan__desc;
    const dds_entity_t pub_topic = dds_create_topic(participant_, desc, ("rt" + out).c_str(), nullptr, nullptr);
    const dds_entity_t sub_topic = dds_create_topic(participant_, desc, ("rt" + in).c_str(), nullptr, nullptr);
    writer_ = dds_create_writer(participant_, pub_topic, qos, nullptr);
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener,
                            [](dds_entity_t, void* arg) { static_cast<RawCycloneEndpoint*>(arg)->mailbox.Post(); });
    reader_ = dds_create_reader(participant_, sub_topic, qos, listener);
    dds_delete_listener(listener);
    dds_delete_qos(qos);
    ranges_.assign(kBeams, 1.0f);
    std::memset(&scan_, 0, sizeof scan_);
    scan_.header.frame_id = const_cast<char*>("laser");
    scan_.ranges._buffer = ranges_.data();
    scan_.ranges._length = kBeams;
    scan_.ranges._maximum = kBeams;
  }
  ~RawCycloneEndpoint() override { dds_delete(domain_); }
  void Send(int32_t seq) override {
    scan_.header.stamp.sec = seq;
    dds_write(writer_, &scan_);
  }
  int32_t Take() override {
    void* samples[16] = {nullptr};
    dds_sample_info_t infos[16];
    int32_t last = -1;
    const dds_return_t n = dds_take(reader_, samples, infos, 16, 16);
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data) last = static_cast<sensor_msgs_msg_dds__LaserScan_*>(samples[i])->header.stamp.sec;
    }
    if (n > 0) dds_return_loan(reader_, samples, n);
    return last;
  }
  bool Matched() override {
    dds_publication_matched_status_t ps;
    dds_subscription_matched_status_t ss;
    dds_get_publication_matched_status(writer_, &ps);
    dds_get_subscription_matched_status(reader_, &ss);
    return ps.current_count > 0 && ss.current_count > 0;
  }

 private:
  dds_entity_t domain_ = 0, participant_ = 0, writer_ = 0, reader_ = 0;
  sensor_msgs_msg_dds__LaserScan_ scan_;
  std::vector<float> ranges_;
};

}  // namespace

std::unique_ptr<Endpoint> MakeRawCycloneEndpoint(uint32_t domain, const std::string& out, const std::string& in) {
  return std::make_unique<RawCycloneEndpoint>(domain, out, in);
}

}  // namespace bench
