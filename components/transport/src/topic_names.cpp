// ROS 2 name rules (design article "Topic and Service name mapping to DDS"): ROS topics live under
// the DDS prefix "rt".
#include "transport/topic_names.hpp"

#include <cctype>
#include <stdexcept>

namespace ddslam::transport {

namespace {

// Checks the tokens of `name` after its optional leading '/' (what = "topic" or "namespace").
void CheckTokens(std::string_view name, const char* what) {
  const auto fail = [&](const char* why) {
    throw std::invalid_argument(std::string(what) + " '" + std::string(name) + "': " + why);
  };
  if (name.empty()) fail("is empty");
  if (name.front() == '~') fail("private names ('~') are not supported; give the name relative or absolute");
  if (name.size() > 1 && name.back() == '/') fail("must not end with '/'");
  bool token_start = true;
  for (size_t i = name.front() == '/' ? 1 : 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '/') {
      if (token_start) fail("has an empty name token ('//')");
      token_start = true;
      continue;
    }
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) fail("may contain only [A-Za-z0-9_/]");
    if (token_start && std::isdigit(static_cast<unsigned char>(c))) fail("has a name token starting with a digit");
    token_start = false;
  }
}

}  // namespace

std::string DdsTopicName(std::string_view ros_name) { return "rt" + ResolveTopicName("", ros_name); }

std::string NormalizeNamespace(std::string_view ros_namespace) {
  if (ros_namespace.empty() || ros_namespace == "/") return "";
  CheckTokens(ros_namespace, "namespace");
  return ros_namespace.front() == '/' ? std::string(ros_namespace) : "/" + std::string(ros_namespace);
}

std::string ResolveTopicName(std::string_view ros_namespace, std::string_view name) {
  CheckTokens(name, "topic");
  if (name.front() == '/') return std::string(name);
  return std::string(ros_namespace) + "/" + std::string(name);
}

std::string NamespacedFrame(std::string_view ros_namespace, std::string_view frame) {
  if (ros_namespace.empty()) return std::string(frame);
  return std::string(ros_namespace.substr(1)) + "/" + std::string(frame);
}

std::optional<std::string> RosTopicName(std::string_view dds_name) {
  if (dds_name.rfind("rt/", 0) != 0) return std::nullopt;
  return std::string(dds_name.substr(2));
}

}  // namespace ddslam::transport
