#pragma once
// Creating an SROS2-style DDS Security keystore with the openssl command (Debian's openssl):
//   KEYSTORE/public/{ca,identity_ca,permissions_ca}.cert.pem     the CA (one, as SROS2 makes it)
//   KEYSTORE/private/{ca,identity_ca,permissions_ca}.key.pem     its key (keep it off the robot)
//   KEYSTORE/enclaves/governance.{xml,p7s}                      the domain's protection, signed
//   KEYSTORE/enclaves/<enclave>/                                one participant identity: cert.pem,
//       key.pem, permissions.{xml,p7s}, and links to the CA certificates and governance.p7s
// Keys are ECDSA P-256 and signatures S/MIME (PKCS#7), what both vendors' builtin plugins read.
#include <stdexcept>
#include <string>
#include <vector>

namespace ddslam::cli {

// A keystore step that failed: names the file or the openssl command and its message.
class KeystoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What an enclave may do, as ROS topic names ("/scan"); "*" matches every topic. Empty lists: all
// topics, or for a namespaced process's enclave (/robot2/ddslam/tinyslam) its namespace's (/robot2/*).
struct EnclavePermissions {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
  int validity_days = 3650;
};

// Creates the CA and the signed governance in `dir` (created if needed; an existing CA is kept).
void CreateKeystore(const std::string& dir);

// The namespace of a namespaced process's enclave, "/robot2" for /robot2/ddslam/tinyslam; "" for
// the root's (/ddslam/tinyslam) and for enclaves not named after a ddslam process.
std::string EnclaveNamespace(const std::string& name);

// Creates (or replaces) the enclave `name` (an absolute path, e.g. /ddslam/tinyslam) in the keystore.
void CreateEnclave(const std::string& dir, const std::string& name, const EnclavePermissions& permissions);

// The permissions document of an enclave (DDS Security 1.1 section 9.4.1.3), unsigned.
std::string PermissionsXml(const std::string& name, const EnclavePermissions& permissions,
                           const std::string& not_before, const std::string& not_after);

// The governance document: authenticated participants only, discovery, liveliness and data encrypted.
std::string GovernanceXml();

}  // namespace ddslam::cli
