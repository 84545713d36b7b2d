// Writers per ROS topic from discovery (see topic_discovery.hpp).
#include "transport/topic_discovery.hpp"

#include <set>

#include "transport/topic_names.hpp"

namespace ddslam::transport {

std::map<std::string, WrittenTopic> WrittenTopics(Participant& participant) {
  std::map<std::string, WrittenTopic> out;
  for (const auto& e : participant.DiscoveredEndpoints()) {
    if (!e.is_writer) continue;
    const auto topic = RosTopicName(e.dds_topic);
    if (!topic) continue;
    WrittenTopic& t = out[*topic];
    t.dds_type = e.dds_type;
    t.all_transient_local = t.all_transient_local && e.transient_local;
    t.all_reliable = t.all_reliable && e.reliable;
  }
  return out;
}

size_t OtherParticipantCount(Participant& participant) {
  const std::string own = participant.key();
  std::set<std::string> others;
  for (const auto& e : participant.DiscoveredEndpoints()) {
    if (e.participant_key != own) others.insert(e.participant_key);
  }
  return others.size();
}

}  // namespace ddslam::transport
