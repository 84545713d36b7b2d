#pragma once
// The DDS type name of a generated message class. fastddsgen maps IDL modules to C++ namespaces,
// so the class's qualified C++ name is exactly the ROS 2 DDS type name
// (sensor_msgs::msg::dds_::LaserScan_): no per-message table to keep in sync.
#include <string>
#include <typeinfo>

namespace ddslam::transport {

std::string DemangledName(const std::type_info& type);

template <typename Message>
const std::string& DdsTypeName() {
  static const std::string name = DemangledName(typeid(Message));
  return name;
}

}  // namespace ddslam::transport
