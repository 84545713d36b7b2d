#pragma once
// ROS 2 topic names and their DDS spelling (`/scan` <-> `rt/scan`), (the project's topic table is common/topics.hpp).
#include <optional>
#include <string>
#include <string_view>

namespace ddslam::transport {

// "/scan" -> "rt/scan". Throws std::invalid_argument naming the topic when it is not a valid
// fully qualified ROS 2 name (leading '/', [A-Za-z0-9_/] only, no empty or digit-led tokens).
std::string DdsTopicName(std::string_view ros_name);

// "rt/scan" -> "/scan"; nullopt for DDS topics that are not ROS topics (no "rt/" prefix).
std::optional<std::string> RosTopicName(std::string_view dds_name);

}  // namespace ddslam::transport
