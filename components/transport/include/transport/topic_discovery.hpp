#pragma once
// What discovery shows of each ROS topic's writers, and the reader QoS that matches all of them:
// for tools that subscribe to topics they did not know in advance (recorder, bridge).
#include <cstddef>
#include <map>
#include <string>

#include "transport/backend.hpp"
#include "transport/qos.hpp"

namespace ddslam::transport {

// The writers of one ROS topic.
struct WrittenTopic {
  std::string dds_type;
  bool all_transient_local = true;  // latched (and ddslam's lossless writers)
  bool all_reliable = true;
};

// Every ROS topic (rt/ DDS topics) with at least one writer, by ROS name.
std::map<std::string, WrittenTopic> WrittenTopics(Participant& participant);

// How many other participants discovery has shown an endpoint of (any topic, ROS or not).
size_t OtherParticipantCount(Participant& participant);

}  // namespace ddslam::transport
