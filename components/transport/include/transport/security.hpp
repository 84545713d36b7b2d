#pragma once
// DDS Security for a participant: the builtin plugins of the OMG DDS Security spec (PKI-DH
// authentication, Permissions access control, AES-GCM-GMAC cryptography), configured from a keystore
// laid out as SROS2 lays it out, so a ROS 2 user's `ros2 security` keystore works and ours works there:
//   KEYSTORE/enclaves/<enclave path>/{identity_ca.cert.pem, cert.pem, key.pem, permissions_ca.cert.pem,
//                                     governance.p7s, permissions.p7s}
// An enclave path is absolute, e.g. /ddslam/tinyslam; its certificate's subject is CN=/ddslam/tinyslam.
#include <string>

namespace ddslam::transport {

// The `dds.security` section.
struct SecurityConfig {
  bool enabled = false;
  std::string keystore;  // the keystore directory
  std::string enclave;   // e.g. /ddslam/tinyslam
};

// The files one participant presents and checks others against (absolute paths).
struct EnclaveFiles {
  std::string directory;
  std::string identity_ca;     // verifies peers' certificates
  std::string certificate;     // this participant's identity, signed by the identity CA
  std::string private_key;     // its key
  std::string permissions_ca;  // verifies permissions documents
  std::string governance;      // signed: how the domain is protected
  std::string permissions;     // signed: what this participant may publish and subscribe to
};

// The directory of an enclave in a keystore: KEYSTORE/enclaves + ENCLAVE. Throws std::invalid_argument
// for an enclave path that is not absolute or has empty, "." or ".." parts.
std::string EnclaveDirectory(const std::string& keystore, const std::string& enclave);

// The enclave's files; throws std::invalid_argument naming the first one that cannot be read.
EnclaveFiles LocateEnclave(const SecurityConfig& config);

}  // namespace ddslam::transport
