#pragma once
// Which DDS vendor the process under test and the test's own drivers use, and on which domain, for
// process tests that run once per vendor pair.
#include <ostream>
#include <string>

#include "transport/transport_config.hpp"

namespace ddslam::testing {

struct Vendors {
  std::string slam;  // the process under test
  std::string test;  // the test's drivers and probes
  int domain;
};
inline void PrintTo(const Vendors& v, std::ostream* os) { *os << v.slam << " process, drivers on " << v.test; }

// The test side's participant: its vendor, the domain, the localhost profile.
inline transport::TransportConfig TestTransport(const Vendors& v) {
  return {v.test == "fastdds" ? transport::Vendor::kFastDds : transport::Vendor::kCycloneDds,
          static_cast<uint32_t>(v.domain), transport::Discovery::kLocalhost};
}

}  // namespace ddslam::testing
