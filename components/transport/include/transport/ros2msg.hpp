#pragma once
// ROS 2 .msg definitions of the project's types, made from the same IDL the transport validates
// with (idl/, embedded at build time), so a recording's schema can never drift from its bytes: the
// `ros2msg` schema encoding of MCAP and the Foxglove WebSocket protocol (the type's .msg text, then
// each dependency after a line of 80 '=' and "MSG: pkg/Type"), which Foxglove and rosbag2 read.
#include <string>

#include "transport/idl_schema.hpp"

namespace ddslam::idl {

// The .msg text of one type: its constants and fields (ROS 2 spelling: float64, string[], int8[9],
// geometry_msgs/Pose). Throws IdlError for a type the schema does not have.
std::string MsgDefinition(const Schema& schema, const std::string& dds_type_name);

// The type with every type it uses, depth first, each once (the ros2msg schema data).
std::string Ros2MsgSchema(const Schema& schema, const std::string& dds_type_name);

}  // namespace ddslam::idl
