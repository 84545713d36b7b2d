// ROS 2 name rules (design article "Topic and Service name mapping to DDS"): ROS topics live under
// the DDS prefix "rt".
#include "transport/topic_names.hpp"

#include <cctype>
#include <stdexcept>

namespace ddslam::transport {

std::string DdsTopicName(std::string_view ros_name) {
  const auto fail = [&](const char* why) {
    throw std::invalid_argument("topic '" + std::string(ros_name) + "': " + why);
  };
  if (ros_name.empty() || ros_name.front() != '/') fail("must be fully qualified (start with '/')");
  if (ros_name.size() > 1 && ros_name.back() == '/') fail("must not end with '/'");
  bool token_start = true;
  for (size_t i = 1; i < ros_name.size(); ++i) {
    const char c = ros_name[i];
    if (c == '/') {
      if (token_start) fail("has an empty name token ('//')");
      token_start = true;
      continue;
    }
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) fail("may contain only [A-Za-z0-9_/]");
    if (token_start && std::isdigit(static_cast<unsigned char>(c))) fail("has a name token starting with a digit");
    token_start = false;
  }
  return "rt" + std::string(ros_name);
}

std::optional<std::string> RosTopicName(std::string_view dds_name) {
  if (dds_name.rfind("rt/", 0) != 0) return std::nullopt;
  return std::string(dds_name.substr(2));
}

}  // namespace ddslam::transport
