#pragma once
// The client side of the map server's save request/response topic pair.
#include <chrono>
#include <optional>
#include <string>

#include "ddslam_msgs.h"
#include "transport/node.hpp"

namespace ddslam::run {

// Asks the map server on `node`'s domain to save PREFIX.yaml + PREFIX.pgm (mode "" = its default)
// and waits up to `timeout` for the answer. Returns the response, or nullopt with `why` set when no
// map server subscribes or none answers in time.
std::optional<ddslam_msgs::msg::dds_::SaveMapResponse_> RequestMapSave(transport::Node& node, const std::string& prefix,
                                                                       const std::string& mode,
                                                                       std::chrono::nanoseconds timeout,
                                                                       std::string& why);

}  // namespace ddslam::run
