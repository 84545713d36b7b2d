#pragma once
// ROS 2 topic names and their DDS spelling (`/scan` <-> `rt/scan`), (the project's topic table is common/topics.hpp).
#include <optional>
#include <string>
#include <string_view>

namespace ddslam::transport {

// "/scan" -> "rt/scan"; a relative name is taken in the root namespace ("scan" -> "rt/scan").
// Throws std::invalid_argument naming the topic when it is not a valid ROS 2 name ([A-Za-z0-9_/]
// only, no empty or digit-led tokens, no trailing '/').
std::string DdsTopicName(std::string_view ros_name);

// A ROS namespace as written ("", "/", "robot2", "/robot2", "/fleet/robot2") in its normal form: ""
// for the root, else "/robot2". Throws std::invalid_argument naming it when it is not a valid name.
std::string NormalizeNamespace(std::string_view ros_namespace);

// The fully qualified name of `name` in the (normalised) namespace, as ROS 2 resolves it: an
// absolute name stays ("/clock"), a relative one goes under the namespace ("scan" in "/robot2":
// "/robot2/scan"; in the root: "/scan"). Throws std::invalid_argument naming an invalid topic.
std::string ResolveTopicName(std::string_view ros_namespace, std::string_view name);

// The tf frame id a process in the (normalised) namespace gives its frame `frame`: the namespace
// without its leading '/' as a prefix ("/robot2", "map" -> "robot2/map", as robot_state_publisher's
// frame_prefix), so several robots' trees join in one tf without clashing; the root: unchanged.
std::string NamespacedFrame(std::string_view ros_namespace, std::string_view frame);

// "rt/scan" -> "/scan"; nullopt for DDS topics that are not ROS topics (no "rt/" prefix).
std::optional<std::string> RosTopicName(std::string_view dds_name);

}  // namespace ddslam::transport
