#pragma once
// Entry point of the Fast DDS backend (internal to the transport library).
#include <memory>

#include "transport/backend.hpp"

namespace ddslam::transport {
std::unique_ptr<Participant> CreateFastDdsParticipant(const TransportConfig& config);
}  // namespace ddslam::transport
