#pragma once
// Entry point of the Cyclone DDS backend (internal to the transport library).
#include <memory>

#include "transport/backend.hpp"

namespace ddslam::transport {
std::unique_ptr<Participant> CreateCycloneDdsParticipant(const TransportConfig& config);
}  // namespace ddslam::transport
