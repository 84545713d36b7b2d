// DDS Security through real processes: a keystore made by `ddslam security`, then ddslam_scan_peer
// processes with their enclaves on each vendor. Secured peers exchange scans; a participant without
// security (any unconfigured DDS tool) neither sees the secured scans nor gets its own scans to the
// secured reader; an enclave whose permissions do not grant a topic is refused it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "child_process.hpp"

namespace ddslam::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int RunDdslamSecurity(const std::vector<std::string>& args, std::string& output) {
  std::vector<std::string> argv{BinPath("ddslam"), "security"};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv);
  const int code = p.WaitForExit(seconds(60));
  output = p.output();
  return code;
}

// One keystore for the suite: the CA and governance, and three enclaves.
class Secured : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    std::string dir = ::testing::TempDir() + "ddslam_keystore_XXXXXX";
    ASSERT_NE(mkdtemp(dir.data()), nullptr);
    keystore_ = new std::string(dir + "/keystore");
    std::string out;
    ASSERT_EQ(RunDdslamSecurity({"create-keystore", *keystore_}, out), 0) << out;
    // The last two: a namespaced robot's processes, granted their namespace's topics by default.
    for (const char* name :
         {"/ddslam/talker", "/ddslam/listener", "/robot2/ddslam/talker", "/robot2/ddslam/listener"}) {
      ASSERT_EQ(RunDdslamSecurity({"create-enclave", *keystore_, name}, out), 0) << out;
    }
    // Granted /other and the peer's own handshake topics, not /scan.
    ASSERT_EQ(RunDdslamSecurity({"create-enclave", *keystore_, "/ddslam/restricted", "--publish",
                                 "/other,/ddslam_scan_peer/*", "--subscribe", "/other,/ddslam_scan_peer/*"},
                                out),
              0)
        << out;
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(std::filesystem::path(*keystore_).parent_path());
    delete keystore_;
  }

  int Domain(int test_number) const { return 138 + 2 * test_number + (GetParam() == "fastdds" ? 1 : 0); }

  // A scan peer on this test's vendor and domain, in `ros_namespace`; with `enclave` non-empty,
  // secured with it.
  std::unique_ptr<ChildProcess> Peer(int domain, const std::string& enclave, const std::vector<std::string>& sets,
                                     const std::string& ros_namespace = "") {
    std::vector<std::string> argv = {BinPath("ddslam_scan_peer"),
                                     "--set",
                                     "dds.vendor=" + GetParam(),
                                     "--set",
                                     "dds.domain_id=" + std::to_string(domain),
                                     "--set",
                                     "dds.namespace=" + ros_namespace};
    if (!enclave.empty()) {
      for (const std::string& s : {std::string("dds.security.enabled=true"), "dds.security.keystore=" + *keystore_,
                                   "dds.security.enclave=" + enclave}) {
        argv.push_back("--set");
        argv.push_back(s);
      }
    }
    for (const auto& s : sets) {
      argv.push_back("--set");
      argv.push_back("peer." + s);
    }
    return std::make_unique<ChildProcess>(argv);
  }

  static std::string* keystore_;
};
std::string* Secured::keystore_ = nullptr;

double Field(const std::string& output, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex(key + " (-?[0-9.e+-]+)"))) return -1;
  return std::stod(m[1]);
}

// The keystore is SROS2's layout, and openssl itself verifies what `ddslam security` signed.
TEST(Keystore, HasSros2sLayoutAndOpensslVerifiesItsCertificatesAndSignedDocuments) {
  std::string dir = ::testing::TempDir() + "ddslam_keystore_XXXXXX";
  ASSERT_NE(mkdtemp(dir.data()), nullptr);
  const std::string ks = dir + "/ks";
  std::string out;
  ASSERT_EQ(RunDdslamSecurity({"create-keystore", ks}, out), 0) << out;
  ASSERT_EQ(RunDdslamSecurity({"create-enclave", ks, "/ddslam/tinyslam", "--publish", "/map,/pose"}, out), 0) << out;
  const std::string enclave = ks + "/enclaves/ddslam/tinyslam";
  for (const std::string& f :
       {ks + "/public/ca.cert.pem", ks + "/public/identity_ca.cert.pem", ks + "/public/permissions_ca.cert.pem",
        ks + "/private/ca.key.pem", ks + "/enclaves/governance.xml", ks + "/enclaves/governance.p7s",
        enclave + "/cert.pem", enclave + "/key.pem", enclave + "/identity_ca.cert.pem",
        enclave + "/permissions_ca.cert.pem", enclave + "/governance.p7s", enclave + "/permissions.xml",
        enclave + "/permissions.p7s"}) {
    EXPECT_EQ(access(f.c_str(), R_OK), 0) << f;
  }
  const std::string permissions = ReadText(enclave + "/permissions.xml");
  EXPECT_NE(permissions.find("<subject_name>CN=/ddslam/tinyslam</subject_name>"), std::string::npos) << permissions;
  EXPECT_NE(permissions.find("<topic>rt/map</topic>"), std::string::npos) << permissions;
  EXPECT_NE(permissions.find("<topic>rt/pose</topic>"), std::string::npos) << permissions;
  const auto openssl = [](const std::vector<std::string>& args) {
    std::vector<std::string> argv{"/usr/bin/openssl"};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildProcess p(argv);
    const int code = p.WaitForExit(seconds(30));
    return std::make_pair(code, p.output());
  };
  const auto cert = openssl({"x509", "-in", enclave + "/cert.pem", "-noout", "-subject"});
  EXPECT_NE(cert.second.find("CN = /ddslam/tinyslam"), std::string::npos) << cert.second;
  const auto chain = openssl({"verify", "-CAfile", ks + "/public/ca.cert.pem", enclave + "/cert.pem"});
  EXPECT_EQ(chain.first, 0) << chain.second;
  for (const std::string& signed_file : {enclave + "/permissions.p7s", enclave + "/governance.p7s"}) {
    const auto verified =
        openssl({"smime", "-verify", "-in", signed_file, "-CAfile", ks + "/public/ca.cert.pem", "-out", "/dev/null"});
    EXPECT_EQ(verified.first, 0) << signed_file << ": " << verified.second;
  }
  // A bad enclave name is refused with the reason.
  EXPECT_NE(RunDdslamSecurity({"create-enclave", ks, "ddslam/relative"}, out), 0);
  EXPECT_NE(out.find("expected an absolute path"), std::string::npos) << out;
  std::filesystem::remove_all(dir);
}

TEST_P(Secured, PeersWithTheirEnclavesExchangeEveryScan) {
  const int domain = Domain(0);
  auto listener = Peer(domain, "/ddslam/listener", {"mode=subscribe", "count=50", "qos=lossless", "timeout_s=30"});
  auto talker = Peer(domain, "/ddslam/talker", {"count=50", "rate_hz=100", "qos=lossless"});
  ASSERT_EQ(listener->WaitForExit(seconds(40)), 0) << listener->output();
  EXPECT_EQ(talker->WaitForExit(seconds(20)), 0) << talker->output();
  EXPECT_EQ(Field(listener->output(), "received"), 50) << listener->output();
  EXPECT_EQ(Field(listener->output(), "corrupt"), 0) << listener->output();
}

// Strangers, one at a time (two strangers would talk to each other): an unsecured reader listens for
// the whole time the secured talker streams to the secured listener and gets nothing; then an
// unsecured writer streams the same sequence numbers on the same topic all through a second secured
// exchange, and the secured listener gets none of them (they would be duplicates or out of order).
TEST_P(Secured, AParticipantWithoutACertificateCanNeitherReadNorPublishTheProtectedTopic) {
  const int domain = Domain(1);
  const auto secured_exchange = [&] {
    auto listener = Peer(domain, "/ddslam/listener", {"mode=subscribe", "count=100", "qos=lossless", "timeout_s=30"});
    auto talker = Peer(domain, "/ddslam/talker", {"count=100", "rate_hz=50", "qos=lossless"});
    EXPECT_EQ(listener->WaitForExit(seconds(40)), 0) << listener->output();
    EXPECT_EQ(talker->WaitForExit(seconds(20)), 0) << talker->output();
    EXPECT_EQ(Field(listener->output(), "received"), 100) << listener->output();
    EXPECT_EQ(Field(listener->output(), "duplicates"), 0) << listener->output();
    EXPECT_EQ(Field(listener->output(), "gaps"), 0) << listener->output();
    EXPECT_EQ(Field(listener->output(), "rejected"), 0) << listener->output();
  };
  {
    auto stranger_reader = Peer(domain, "", {"mode=subscribe", "count=1", "qos=sensor", "timeout_s=10"});
    secured_exchange();
    // Still running when the secured exchange ended, so it was there throughout.
    EXPECT_EQ(stranger_reader->WaitForExit(milliseconds(0)), -1) << stranger_reader->output();
    EXPECT_NE(stranger_reader->WaitForExit(seconds(30)), 0) << stranger_reader->output();
    EXPECT_NE(stranger_reader->output().find("no publisher matched"), std::string::npos) << stranger_reader->output();
    EXPECT_EQ(Field(stranger_reader->output(), "received"), -1) << stranger_reader->output();
  }
  {
    auto stranger_writer = Peer(domain, "", {"count=400", "rate_hz=40", "subscribers=0", "qos=sensor"});
    ASSERT_FALSE(stranger_writer->WaitForLine("matched", seconds(20)).empty()) << stranger_writer->output();
    secured_exchange();
    EXPECT_EQ(stranger_writer->WaitForExit(milliseconds(0)), -1) << stranger_writer->output();
  }
}

TEST_P(Secured, AnEnclaveWithoutPermissionForATopicIsRefusedItAndKeepsTheTopicsItIsGranted) {
  const int domain = Domain(2);
  auto writer = Peer(domain, "/ddslam/restricted", {"count=5", "subscribers=0", "qos=sensor"});
  EXPECT_NE(writer->WaitForExit(seconds(20)), 0) << writer->output();
  auto reader = Peer(domain, "/ddslam/restricted", {"mode=subscribe", "count=5", "timeout_s=5"});
  EXPECT_NE(reader->WaitForExit(seconds(20)), 0) << reader->output();
  const std::string refusal = GetParam() == "fastdds" ? "not allowed by the permissions of enclave /ddslam/restricted"
                                                      : "Not Allowed By Security";
  for (const auto* p : {writer.get(), reader.get()}) {
    EXPECT_NE(p->output().find("rt/scan"), std::string::npos) << p->output();
    EXPECT_NE(p->output().find(refusal), std::string::npos) << p->output();
  }
  // The same enclave publishes what it is granted, to a secured reader.
  auto listener =
      Peer(domain, "/ddslam/listener", {"mode=subscribe", "topic=/other", "count=5", "qos=lossless", "timeout_s=20"});
  auto granted = Peer(domain, "/ddslam/restricted", {"topic=/other", "count=5", "qos=lossless"});
  EXPECT_EQ(listener->WaitForExit(seconds(30)), 0) << listener->output();
  EXPECT_EQ(granted->WaitForExit(seconds(20)), 0) << granted->output();
}

// A namespaced robot's enclaves (/robot2/ddslam/<process>, created with no topic list) hold its
// namespace's topics only: its processes, in namespace robot2, exchange scans on /robot2/scan, and
// the same enclave is refused the root's /scan.
TEST_P(Secured, ANamespacedEnclaveIsGrantedItsNamespaceAndRefusedTheRest) {
  const std::string permissions = ReadText(*keystore_ + "/enclaves/robot2/ddslam/talker/permissions.xml");
  EXPECT_NE(permissions.find("<topic>rt/robot2/*</topic>"), std::string::npos) << permissions;
  EXPECT_EQ(permissions.find("<topic>*</topic>"), std::string::npos) << permissions;
  const int domain = GetParam() == "fastdds" ? 216 : 92;
  const auto in_robot2 = [&](const std::string& enclave, const std::vector<std::string>& sets) {
    return Peer(domain, enclave, sets, "robot2");
  };
  auto listener =
      in_robot2("/robot2/ddslam/listener", {"mode=subscribe", "topic=scan", "count=5", "qos=lossless", "timeout_s=20"});
  auto talker = in_robot2("/robot2/ddslam/talker", {"topic=scan", "count=5", "qos=lossless"});
  EXPECT_EQ(listener->WaitForExit(seconds(30)), 0) << listener->output();
  EXPECT_EQ(talker->WaitForExit(seconds(20)), 0) << talker->output();
  EXPECT_NE(listener->output().find("received 5 missing 0 "), std::string::npos) << listener->output();
  auto outside = in_robot2("/robot2/ddslam/talker", {"topic=/scan", "count=5", "subscribers=0", "qos=sensor"});
  EXPECT_NE(outside->WaitForExit(seconds(20)), 0) << outside->output();
  const std::string refusal = GetParam() == "fastdds"
                                  ? "not allowed by the permissions of enclave /robot2/ddslam/talker"
                                  : "Not Allowed By Security";
  EXPECT_NE(outside->output().find(refusal), std::string::npos) << outside->output();
}

// Security on with a keystore that lacks the enclave: the process stops before any DDS entity
// exists, naming the missing file.
TEST_P(Secured, AMissingEnclaveIsAConfigurationErrorNamingTheFile) {
  auto p = Peer(Domain(3), "/ddslam/nobody", {"count=1", "subscribers=0"});
  EXPECT_EQ(p->WaitForExit(seconds(20)), 2) << p->output();
  EXPECT_NE(p->output().find("enclaves/ddslam/nobody/"), std::string::npos) << p->output();
  EXPECT_NE(p->output().find("ddslam security create-enclave"), std::string::npos) << p->output();
}

// docs/security.md as a user follows it: a keystore with exactly the enclaves its loop creates (one
// per executable, /ddslam/ddslam for the CLI), security switched on for everything by ROS 2's
// environment variables. The replay graph runs (its replay process under /ddslam/replay), and
// `ddslam topic echo` prints its /pose under the CLI's enclave.
TEST_P(Secured, TheReplayGraphAndTheCliRunWithTheEnclavesTheDocsCreate) {
  std::string dir = ::testing::TempDir() + "ddslam_keystore_docs_XXXXXX";
  ASSERT_NE(mkdtemp(dir.data()), nullptr);
  const std::string keystore = dir + "/robot_keys";
  std::string out;
  ASSERT_EQ(RunDdslamSecurity({"create-keystore", keystore}, out), 0) << out;
  for (const char* p : {"replay", "lidar_ingest", "odometry", "tinyslam", "fastslam", "map_server", "aruco", "camera",
                        "bridge", "ddslam"}) {
    ASSERT_EQ(RunDdslamSecurity({"create-enclave", keystore, std::string("/ddslam/") + p}, out), 0) << out;
  }
  const std::map<std::string, std::string> secured{{"ROS_SECURITY_ENABLE", "true"},
                                                   {"ROS_SECURITY_KEYSTORE", keystore}};
  const std::string domain = std::to_string(Domain(4));
  ChildProcess launch({BinPath("ddslam"), "launch", SourcePath("bringup/replay.yaml"), "--set",
                       "dataset=" + SourcePath("config/sim/room.yaml"), "--set", "replay.rate=2", "--set",
                       "vendor=" + GetParam(), "--set", "domain_id=" + domain},
                      secured);
  ChildProcess echo({BinPath("ddslam"), "topic", "echo", "/pose", "--once", "--wait-s", "60", "--set",
                     "dds.vendor=" + GetParam(), "--set", "dds.domain_id=" + domain},
                    secured);
  EXPECT_EQ(echo.WaitForExit(seconds(90)), 0) << echo.output() << launch.output();
  EXPECT_NE(echo.output().find("position:"), std::string::npos) << echo.output();
  launch.Signal(SIGINT);
  EXPECT_EQ(launch.WaitForExit(seconds(150)), 0) << launch.output();
  EXPECT_EQ(launch.output().find("cannot be read"), std::string::npos) << launch.output();
  EXPECT_NE(launch.output().find("[tinyslam] [info] processed"), std::string::npos) << launch.output();
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Vendors, Secured, ::testing::Values("cyclonedds", "fastdds"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) { return param_info.param; });

}  // namespace
}  // namespace ddslam::testing
