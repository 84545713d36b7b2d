// Locating an enclave's files in an SROS2-style keystore (see security.hpp).
#include "transport/security.hpp"

#include <limits.h>
#include <stdlib.h>
#include <unistd.h>

#include <sstream>
#include <stdexcept>

namespace ddslam::transport {

std::string EnclaveDirectory(const std::string& keystore, const std::string& enclave) {
  if (enclave.empty() || enclave.front() != '/') {
    throw std::invalid_argument("enclave '" + enclave + "': expected an absolute path, e.g. /ddslam/tinyslam");
  }
  std::istringstream parts(enclave.substr(1));
  for (std::string part; std::getline(parts, part, '/');) {
    if (part.empty() || part == "." || part == "..") {
      throw std::invalid_argument("enclave '" + enclave + "': empty, '.' or '..' parts are not allowed");
    }
  }
  if (enclave.back() == '/') throw std::invalid_argument("enclave '" + enclave + "': ends with '/'");
  return keystore + "/enclaves" + enclave;
}

EnclaveFiles LocateEnclave(const SecurityConfig& config) {
  if (config.keystore.empty()) throw std::invalid_argument("no keystore given");
  char resolved[PATH_MAX];
  if (realpath(config.keystore.c_str(), resolved) == nullptr) {
    throw std::invalid_argument("keystore " + config.keystore + ": not found");
  }
  EnclaveFiles f;
  f.directory = EnclaveDirectory(resolved, config.enclave);
  f.identity_ca = f.directory + "/identity_ca.cert.pem";
  f.certificate = f.directory + "/cert.pem";
  f.private_key = f.directory + "/key.pem";
  f.permissions_ca = f.directory + "/permissions_ca.cert.pem";
  f.governance = f.directory + "/governance.p7s";
  f.permissions = f.directory + "/permissions.p7s";
  for (const std::string* file :
       {&f.identity_ca, &f.certificate, &f.private_key, &f.permissions_ca, &f.governance, &f.permissions}) {
    if (access(file->c_str(), R_OK) != 0) {
      throw std::invalid_argument(*file + ": cannot be read (enclave " + config.enclave + "; create it with `ddslam " +
                                  "security create-enclave " + config.keystore + " " + config.enclave + "`)");
    }
  }
  return f;
}

}  // namespace ddslam::transport
