// Vendor selection and the embedded discovery profiles.
#include <stdexcept>

#include "cyclonedds_backend.hpp"
#include "fastdds_backend.hpp"
#include "transport/backend.hpp"
#include "transport/embedded_files.hpp"

namespace ddslam::transport {
namespace {

std::string EmbeddedProfile(std::string_view file_name) {
  for (const embedded::File& f : embedded::DdsProfiles()) {
    if (f.name == file_name) return std::string(f.text);
  }
  throw std::logic_error("DDS profile " + std::string(file_name) + " is not embedded in this binary");
}

}  // namespace

std::string CycloneConfigXml(Discovery discovery) {
  return EmbeddedProfile(discovery == Discovery::kLocalhost ? "cyclonedds-localhost.xml" : "cyclonedds-lan.xml");
}

std::string FastDdsProfilesXml() { return EmbeddedProfile("fastdds.xml"); }

std::string FastDdsParticipantProfile(Discovery discovery) {
  return discovery == Discovery::kLocalhost ? "ddslam_localhost" : "ddslam_lan";
}

std::unique_ptr<Participant> CreateParticipant(const TransportConfig& config) {
  if (config.domain_id > kMaxDomainId) {
    throw std::invalid_argument("dds.domain_id " + std::to_string(config.domain_id) + " is above " +
                                std::to_string(kMaxDomainId));
  }
  switch (config.vendor) {
    case Vendor::kCycloneDds: return CreateCycloneDdsParticipant(config);
    case Vendor::kFastDds: return CreateFastDdsParticipant(config);
  }
  throw std::logic_error("unknown DDS vendor");
}

}  // namespace ddslam::transport
