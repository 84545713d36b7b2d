#pragma once
// A reader of /pose with its vendor's stock configuration (no XML, no environment): what an
// unconfigured ROS 2 install or any DDS tool does out of the box. It uses the vendor's own API and
// generated type, and ROS 2's topic name and default reader QoS (reliable, volatile, keep last 10).
#include <cstdint>
#include <set>
#include <string>

namespace stock_reader {

// Receives `count` samples of `dds_topic` (rt/pose, rt/robot2/pose) on `domain` within `timeout_s`;
// returns how many arrived, and adds each one's header frame_id to `frames`.
int ReadPosesWithCyclone(uint32_t domain, const std::string& dds_topic, int count, double timeout_s,
                         std::set<std::string>& frames);
int ReadPosesWithFastDds(uint32_t domain, const std::string& dds_topic, int count, double timeout_s,
                         std::set<std::string>& frames);

}  // namespace stock_reader
