// SROS2-style keystore creation (see keystore.hpp).
#include "keystore.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>

#include "transport/security.hpp"
#include "transport/topic_names.hpp"

extern char** environ;

namespace ddslam::cli {
namespace {

bool Exists(const std::string& path) {
  struct stat st {};
  return lstat(path.c_str(), &st) == 0;
}

void MakeDirectories(const std::string& path) {
  std::string partial;
  std::istringstream parts(path);
  if (!path.empty() && path.front() == '/') partial = "/";
  for (std::string part; std::getline(parts, part, '/');) {
    if (part.empty()) continue;
    partial += part + "/";
    if (mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST) {
      throw KeystoreError(partial + ": cannot create: " + std::strerror(errno));
    }
  }
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out) throw KeystoreError(path + ": cannot write");
}

// Runs openssl with `args`; its stderr goes to a file whose text a failure quotes.
void OpenSsl(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"openssl"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> raw;
  for (auto& a : argv) raw.push_back(a.data());
  raw.push_back(nullptr);
  char log_path[] = "/tmp/ddslam_openssl_XXXXXX";
  const int log = mkstemp(log_path);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  if (log >= 0) {
    posix_spawn_file_actions_adddup2(&actions, log, 1);
    posix_spawn_file_actions_adddup2(&actions, log, 2);
  }
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "openssl", &actions, nullptr, raw.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  std::string command;
  for (const auto& a : argv) command += (command.empty() ? "" : " ") + a;
  if (spawned != 0) {
    if (log >= 0) close(log), unlink(log_path);
    throw KeystoreError("cannot run openssl (Debian: apt install openssl): " + std::string(std::strerror(spawned)));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::string output;
  if (log >= 0) {
    std::ifstream in(log_path);
    std::stringstream text;
    text << in.rdbuf();
    output = text.str();
    close(log);
    unlink(log_path);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw KeystoreError("`" + command + "` failed:\n" + output);
  }
}

void Link(const std::string& target, const std::string& link) {
  unlink(link.c_str());
  if (symlink(target.c_str(), link.c_str()) != 0) {
    throw KeystoreError(link + ": cannot link to " + target + ": " + std::strerror(errno));
  }
}

void NewKey(const std::string& path) {
  OpenSsl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-out", path});
  chmod(path.c_str(), 0600);
}

// A subject for `openssl -subj`: "/" inside a value is escaped.
std::string Subject(const std::string& common_name) {
  std::string escaped;
  for (char c : common_name) {
    if (c == '/' || c == '\\' || c == '+' || c == ',') escaped.push_back('\\');
    escaped.push_back(c);
  }
  return "/CN=" + escaped;
}

void Sign(const std::string& keystore, const std::string& in, const std::string& out) {
  OpenSsl({"smime", "-sign", "-text", "-in", in, "-out", out, "-signer", keystore + "/public/permissions_ca.cert.pem",
           "-inkey", keystore + "/private/permissions_ca.key.pem"});
}

std::string IsoTime(std::time_t t) {
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", std::gmtime(&t));
  return text;
}

// The DDS topic name of a ROS topic or pattern: "/scan" -> "rt/scan", "/ns/*" -> "rt/ns/*", "*" -> "*"
// (patterns are fnmatch expressions, as the permissions document has them).
std::string DdsTopicPattern(const std::string& topic) {
  if (topic == "*") return topic;
  if (topic.find_first_of("*?[") == std::string::npos) return transport::DdsTopicName(topic);
  if (topic.front() != '/') throw std::invalid_argument("topic pattern '" + topic + "': expected it to start with /");
  return "rt" + topic;
}

std::string TopicList(const std::vector<std::string>& topics) {
  std::string xml;
  for (const std::string& topic : topics.empty() ? std::vector<std::string>{"*"} : topics) {
    xml += "            <topic>" + DdsTopicPattern(topic) + "</topic>\n";
  }
  return xml;
}

}  // namespace

std::string GovernanceXml() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>230</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string PermissionsXml(const std::string& name, const EnclavePermissions& permissions,
                           const std::string& not_before, const std::string& not_after) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")" +
         name + R"(">
      <subject_name>CN=)" +
         name + R"(</subject_name>
      <validity>
        <not_before>)" +
         not_before + R"(</not_before>
        <not_after>)" +
         not_after + R"(</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>230</max></id_range>
        </domains>
        <publish>
          <topics>
)" + TopicList(permissions.publish) +
         R"(          </topics>
        </publish>
        <subscribe>
          <topics>
)" + TopicList(permissions.subscribe) +
         R"(          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

void CreateKeystore(const std::string& dir) {
  for (const char* sub : {"/public", "/private", "/enclaves"}) MakeDirectories(dir + sub);
  const std::string key = dir + "/private/ca.key.pem";
  const std::string cert = dir + "/public/ca.cert.pem";
  if (!Exists(key) || !Exists(cert)) {
    NewKey(key);
    OpenSsl({"req", "-new", "-x509", "-sha256", "-key", key, "-out", cert, "-days", "3650", "-subj",
             Subject("ddslam CA"), "-addext", "basicConstraints=critical,CA:TRUE", "-addext",
             "keyUsage=critical,keyCertSign,cRLSign,digitalSignature"});
  }
  for (const char* role : {"identity_ca", "permissions_ca"}) {
    Link("ca.cert.pem", dir + "/public/" + role + ".cert.pem");
    Link("ca.key.pem", dir + "/private/" + role + ".key.pem");
  }
  WriteText(dir + "/enclaves/governance.xml", GovernanceXml());
  Sign(dir, dir + "/enclaves/governance.xml", dir + "/enclaves/governance.p7s");
}

std::string EnclaveNamespace(const std::string& name) {
  const size_t at = name.rfind("/ddslam/");
  if (at == std::string::npos || at == 0 || name.find('/', at + 8) != std::string::npos) return "";
  return name.substr(0, at);
}

void CreateEnclave(const std::string& dir, const std::string& name, const EnclavePermissions& given) {
  EnclavePermissions permissions = given;
  if (const std::string ns = EnclaveNamespace(name); !ns.empty()) {
    for (auto* topics : {&permissions.publish, &permissions.subscribe}) {
      if (topics->empty()) *topics = {ns + "/*"};
    }
  }
  if (!Exists(dir + "/public/identity_ca.cert.pem") || !Exists(dir + "/enclaves/governance.p7s")) {
    throw KeystoreError(dir + ": not a keystore (create it first: ddslam security create-keystore " + dir + ")");
  }
  std::string enclave_dir;
  try {
    enclave_dir = transport::EnclaveDirectory(dir, name);
    for (const auto& topic : permissions.publish) (void)DdsTopicPattern(topic);
    for (const auto& topic : permissions.subscribe) (void)DdsTopicPattern(topic);
  } catch (const std::invalid_argument& e) {
    throw KeystoreError(e.what());
  }
  MakeDirectories(enclave_dir);
  // Links back to the keystore's public files, relative so the keystore can move.
  std::string up = "../";
  for (char c : name.substr(1)) up += c == '/' ? "../" : "";
  Link(up + "../public/identity_ca.cert.pem", enclave_dir + "/identity_ca.cert.pem");
  Link(up + "../public/permissions_ca.cert.pem", enclave_dir + "/permissions_ca.cert.pem");
  Link(up + "governance.p7s", enclave_dir + "/governance.p7s");

  const std::string key = enclave_dir + "/key.pem";
  const std::string request = enclave_dir + "/cert.csr";
  NewKey(key);
  OpenSsl({"req", "-new", "-sha256", "-key", key, "-out", request, "-subj", Subject(name)});
  OpenSsl({"x509", "-req", "-sha256", "-in", request, "-CA", dir + "/public/identity_ca.cert.pem", "-CAkey",
           dir + "/private/identity_ca.key.pem", "-set_serial", std::to_string(std::time(nullptr)), "-days",
           std::to_string(permissions.validity_days), "-out", enclave_dir + "/cert.pem"});
  unlink(request.c_str());

  const std::time_t now = std::time(nullptr);
  const std::string xml = enclave_dir + "/permissions.xml";
  WriteText(xml, PermissionsXml(name, permissions, IsoTime(now - 3600),
                                IsoTime(now + static_cast<std::time_t>(permissions.validity_days) * 86400)));
  Sign(dir, xml, enclave_dir + "/permissions.p7s");
}

}  // namespace ddslam::cli
