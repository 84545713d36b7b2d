// offered_qos_profiles YAML in and out (see bag_reader.hpp).
#include <yaml-cpp/yaml.h>

#include "rosbag/bag_reader.hpp"

namespace ddslam::rosbag {

RecordedQos ParseOfferedQos(const std::string& yaml) {
  RecordedQos qos;
  if (yaml.empty()) return qos;
  try {
    const YAML::Node root = YAML::Load(yaml);
    const YAML::Node first = root.IsSequence() && root.size() > 0 ? root[0] : root;
    if (!first.IsMap()) return qos;
    // Humble: reliability 1 reliable, 2 best effort; durability 1 transient local, 2 volatile.
    if (const YAML::Node r = first["reliability"]) {
      const std::string v = r.as<std::string>();
      qos.reliable = !(v == "best_effort" || v == "2");
    }
    if (const YAML::Node d = first["durability"]) {
      const std::string v = d.as<std::string>();
      qos.transient_local = v == "transient_local" || v == "1";
    }
  } catch (const YAML::Exception&) {
    return RecordedQos{};
  }
  return qos;
}

std::string OfferedQosYaml(const RecordedQos& qos, uint32_t depth) {
  const std::string infinite = "\n    sec: 9223372036\n    nsec: 854775807";
  return "- history: keep_last\n  depth: " + std::to_string(depth) +
         "\n  reliability: " + (qos.reliable ? "reliable" : "best_effort") +
         "\n  durability: " + (qos.transient_local ? "transient_local" : "volatile") + "\n  deadline:" + infinite +
         "\n  lifespan:" + infinite + "\n  liveliness: automatic\n  liveliness_lease_duration:" + infinite +
         "\n  avoid_ros_namespace_conventions: false\n";
}

}  // namespace ddslam::rosbag
