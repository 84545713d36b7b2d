// The stock Fast DDS reader (see stock_reader.hpp): the default participant QoS, no XML profile.
#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <thread>

#include "geometry_msgsPubSubTypes.h"
#include "stock_reader.hpp"

namespace stock_reader {

namespace fdds = eprosima::fastdds::dds;

int ReadPosesWithFastDds(uint32_t domain, const std::string& dds_topic, int count, double timeout_s,
                         std::set<std::string>& frames) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* participant =
      factory->create_participant(static_cast<fdds::DomainId_t>(domain), fdds::PARTICIPANT_QOS_DEFAULT);
  if (participant == nullptr) return 0;
  fdds::TypeSupport type(new geometry_msgs::msg::dds_::PoseWithCovarianceStamped_PubSubType());
  type.register_type(participant);
  fdds::Topic* topic = participant->create_topic(dds_topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 10;
  fdds::DataReader* reader =
      participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(topic, qos);
  int received = 0;
  geometry_msgs::msg::dds_::PoseWithCovarianceStamped_ sample;
  fdds::SampleInfo info;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (received < count && std::chrono::steady_clock::now() < deadline) {
    if (!reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100000000))) continue;
    while (reader->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++received;
      frames.insert(sample.header().frame_id());
    }
  }
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return received;
}

}  // namespace stock_reader
