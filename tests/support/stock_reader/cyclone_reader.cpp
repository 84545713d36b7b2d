// The stock Cyclone DDS reader (see stock_reader.hpp): dds_create_participant with no configuration.
#include <dds/dds.h>

#include <chrono>

#include "cyclonedds_c/geometry_msgs.h"
#include "stock_reader.hpp"

namespace stock_reader {

int ReadPosesWithCyclone(uint32_t domain, const std::string& dds_topic, int count, double timeout_s,
                         std::set<std::string>& frames) {
  const dds_entity_t participant = dds_create_participant(domain, nullptr, nullptr);
  if (participant < 0) return 0;
  const dds_entity_t topic = dds_create_topic(participant, &geometry_msgs_msg_dds__PoseWithCovarianceStamped__desc,
                                              dds_topic.c_str(), nullptr, nullptr);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  const dds_entity_t waitset = dds_create_waitset(participant);
  const dds_entity_t readable = dds_create_readcondition(reader, DDS_ANY_STATE);
  dds_waitset_attach(waitset, readable, 0);
  int received = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (received < count && std::chrono::steady_clock::now() < deadline) {
    dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(100));
    void* samples[8] = {nullptr};
    dds_sample_info_t infos[8];
    const dds_return_t n = dds_take(reader, samples, infos, 8, 8);
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      ++received;
      const auto* pose = static_cast<const geometry_msgs_msg_dds__PoseWithCovarianceStamped_*>(samples[i]);
      frames.insert(pose->header.frame_id != nullptr ? pose->header.frame_id : "");
    }
    if (n > 0) dds_return_loan(reader, samples, n);
  }
  dds_delete(participant);
  return received;
}

}  // namespace stock_reader
