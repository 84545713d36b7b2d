// Two hosts on a lossy link: network namespaces the test creates (a "robot" and a "workstation"),
// joined by a veth pair, nothing else; iptables drops 10 % of the packets each way, and tc netem adds
// 50 ms delay and reordering where the kernel has it. The
// peers use the lan profile (multicast discovery on the link), as a robot and a laptop on Wi-Fi do.
// What must hold: every sample of a lossless topic arrives, in order; a latched sample reaches a
// late joiner; sensor-QoS scans degrade (some are lost, none is corrupt, the writer never blocks);
// after a 10 s partition discovery recovers and the late side gets the latched sample; the whole
// replay graph on the robot processes every scan while a workstation watches over the link.
// Skipped (exit 77) where namespaces cannot be created; CI runs as root, where they can.
#include <gtest/gtest.h>
#include <unistd.h>

#include <regex>

#include "child_process.hpp"

namespace ddslam::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

std::string IpPath() {
  for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (access(p, X_OK) == 0) return p;
  }
  return "";
}

// Runs a command to completion; its exit code, and its output in `output`.
int RunCommand(const std::vector<std::string>& argv, std::string* output = nullptr) {
  ChildProcess p(argv);
  const int code = p.WaitForExit(seconds(30));
  if (output != nullptr) *output = p.output();
  return code;
}

double Field(const std::string& output, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex(key + " (-?[0-9.e+-]+)"))) return -1;
  return std::stod(m[1]);
}

// The two namespaces and the link between them, removed when the test ends.
class TwoHosts : public ::testing::TestWithParam<std::string> {
 protected:
  static constexpr const char* kRobotAddress = "10.231.0.1";
  static constexpr const char* kWorkstationAddress = "10.231.0.2";
  void SetUp() override {
    ip_ = IpPath();
    if (ip_.empty()) GTEST_SKIP() << "iproute2 (ip) is not installed";
    const std::string id = std::to_string(getpid() % 100000);
    robot_ = "ddslam_robot_" + id;
    workstation_ = "ddslam_ws_" + id;
    robot_link_ = "dsr" + id;
    workstation_link_ = "dsw" + id;
    std::string out;
    if (RunCommand({ip_, "netns", "add", robot_}, &out) != 0)
      GTEST_SKIP() << "cannot create network namespaces: " << out;
    created_ = true;
    ASSERT_EQ(RunCommand({ip_, "netns", "add", workstation_}, &out), 0) << out;
    ASSERT_EQ(RunCommand({ip_, "link", "add", robot_link_, "type", "veth", "peer", "name", workstation_link_}, &out), 0)
        << out;
    ASSERT_EQ(RunCommand({ip_, "link", "set", robot_link_, "netns", robot_}, &out), 0) << out;
    ASSERT_EQ(RunCommand({ip_, "link", "set", workstation_link_, "netns", workstation_}, &out), 0) << out;
    for (const auto& [ns, link, address] : {std::make_tuple(robot_, robot_link_, kRobotAddress),
                                            std::make_tuple(workstation_, workstation_link_, kWorkstationAddress)}) {
      ASSERT_EQ(RunCommand({ip_, "-n", ns, "addr", "add", std::string(address) + "/24", "dev", link}, &out), 0) << out;
      ASSERT_EQ(RunCommand({ip_, "-n", ns, "link", "set", "lo", "up"}, &out), 0) << out;
      ASSERT_EQ(RunCommand({ip_, "-n", ns, "link", "set", link, "up"}, &out), 0) << out;
      ASSERT_EQ(RunCommand({ip_, "-n", ns, "route", "add", "224.0.0.0/4", "dev", link}, &out), 0) << out;
    }
  }
  void TearDown() override {
    if (!created_) return;
    RunCommand({ip_, "netns", "del", robot_});  // deleting a namespace removes its end of the veth pair, and the pair
    RunCommand({ip_, "netns", "del", workstation_});
  }

  // Packet loss on both ends of the link: iptables' statistic match drops that fraction of what
  // arrives (each direction), which every kernel with x_tables has. Delay and reordering need tc
  // netem: applied when the kernel has it, else said so (these VMs' kernels have no sch_netem).
  void Impair(double loss_fraction, const std::vector<std::string>& netem) {
    const std::string iptables = Iptables();
    // Only what comes from the other host: a host's own multicast, looped back to it on the same
    // interface, never crosses the air and is never lost there.
    for (const auto& [ns, link, other_host] : {std::make_tuple(robot_, robot_link_, kWorkstationAddress),
                                               std::make_tuple(workstation_, workstation_link_, kRobotAddress)}) {
      std::string out;
      if (loss_fraction > 0) {
        ASSERT_EQ(
            RunCommand({ip_, "netns", "exec", ns, iptables, "-A", "INPUT", "-i", link, "-s", other_host, "-m",
                        "statistic", "--mode", "random", "--probability", std::to_string(loss_fraction), "-j", "DROP"},
                       &out),
            0)
            << out;
      }
      if (netem.empty()) continue;
      std::vector<std::string> argv{ip_,   "netns", "exec", ns,     "/usr/sbin/tc", "qdisc",
                                    "add", "dev",   link,   "root", "netem"};
      argv.insert(argv.end(), netem.begin(), netem.end());
      if (RunCommand(argv, &out) != 0) {
        std::cout << "tc netem is not available on this kernel (" << out.substr(0, out.find('\n'))
                  << "): delay and reordering not applied, loss only\n";
      } else {
        netem_applied_ = true;
      }
    }
  }
  // A partition as a robot out of Wi-Fi range sees it: the link stays up, nothing gets through.
  void Partition(bool on) {
    for (const auto& [ns, link, other_host] : {std::make_tuple(robot_, robot_link_, kWorkstationAddress),
                                               std::make_tuple(workstation_, workstation_link_, kRobotAddress)}) {
      std::string out;
      ASSERT_EQ(RunCommand({ip_, "netns", "exec", ns, Iptables(), on ? "-I" : "-D", "INPUT", "-i", link, "-s",
                            other_host, "-j", "DROP"},
                           &out),
                0)
          << out;
    }
  }
  static std::string Iptables() {
    return access("/usr/sbin/iptables-legacy", X_OK) == 0 ? "/usr/sbin/iptables-legacy" : "/usr/sbin/iptables";
  }

  // A scan peer on one host, on this test's vendor, with the lan profile.
  std::unique_ptr<ChildProcess> Peer(const std::string& ns, int domain, const std::vector<std::string>& sets) {
    std::vector<std::string> argv = {ip_,
                                     "netns",
                                     "exec",
                                     ns,
                                     BinPath("ddslam_scan_peer"),
                                     "--set",
                                     "dds.vendor=" + GetParam(),
                                     "--set",
                                     "dds.domain_id=" + std::to_string(domain),
                                     "--set",
                                     "dds.discovery=lan"};
    for (const auto& s : sets) {
      argv.push_back("--set");
      argv.push_back("peer." + s);
    }
    return std::make_unique<ChildProcess>(argv);
  }

  std::string ip_, robot_, workstation_, robot_link_, workstation_link_;
  bool created_ = false;
  bool netem_applied_ = false;
};

TEST_P(TwoHosts, OnALossyLinkLosslessTopicsLoseNothingLatchedReachesLateJoinersAndSensorScansDegrade) {
  Impair(0.10, {"delay", "50ms", "10ms", "reorder", "25%", "50%"});
  const int domain = 10;
  // Lossless odometry-sized stream, full-size sensor scans (1081 beams: three IP fragments each), a latched map.
  // Discovery and the peers' ready handshake cross the lossy link too (reliable, but retried at the
  // vendors' heartbeat pace): every peer waits up to 90 s for its match.
  auto lossless_reader =
      Peer(workstation_, domain, {"mode=subscribe", "topic=/odom", "qos=lossless", "count=200", "timeout_s=120"});
  auto sensor_reader = Peer(workstation_, domain,
                            {"mode=subscribe", "topic=/scan", "qos=sensor", "count=200", "beams=1081", "timeout_s=90"});
  auto lossless_writer =
      Peer(robot_, domain,
           {"topic=/odom", "qos=lossless", "count=200", "rate_hz=40", "beams=30", "subscribers=1", "timeout_s=90"});
  auto sensor_writer =
      Peer(robot_, domain,
           {"topic=/scan", "qos=sensor", "count=200", "rate_hz=40", "beams=1081", "subscribers=1", "timeout_s=90"});
  auto latched_writer = Peer(robot_, domain, {"topic=/map", "qos=latched", "count=1", "subscribers=0", "linger_for=1"});
  ASSERT_FALSE(latched_writer->WaitForLine("published", seconds(30)).empty()) << latched_writer->output();
  auto late_reader =
      Peer(workstation_, domain, {"mode=subscribe", "topic=/map", "qos=latched", "count=1", "timeout_s=30"});

  EXPECT_EQ(lossless_reader->WaitForExit(seconds(150)), 0) << lossless_reader->output();
  EXPECT_EQ(Field(lossless_reader->output(), "received"), 200) << lossless_reader->output();
  EXPECT_EQ(Field(lossless_reader->output(), "gaps"), 0) << lossless_reader->output();
  EXPECT_EQ(late_reader->WaitForExit(seconds(40)), 0) << late_reader->output();
  EXPECT_EQ(latched_writer->WaitForExit(seconds(30)), 0) << latched_writer->output();

  sensor_reader->WaitForExit(seconds(120));
  const double received = Field(sensor_reader->output(), "received");
  std::cout << "sensor QoS over 10 % loss" << (netem_applied_ ? " with 50 ms delay and reordering" : "") << ": "
            << received << " of 200 full scans arrived\n";
  EXPECT_GT(received, 40) << sensor_reader->output();   // degraded, not cut off
  EXPECT_LT(received, 200) << sensor_reader->output();  // the loss is real: best effort does not repair it
  EXPECT_EQ(Field(sensor_reader->output(), "corrupt"), 0) << sensor_reader->output();
  EXPECT_EQ(sensor_writer->WaitForExit(seconds(120)), 0) << sensor_writer->output();
  EXPECT_NE(sensor_writer->output().find("failed 0"), std::string::npos) << sensor_writer->output();  // never blocked
  EXPECT_EQ(lossless_writer->WaitForExit(seconds(120)), 0) << lossless_writer->output();
}

TEST_P(TwoHosts, AfterATenSecondPartitionDiscoveryRecoversAndTheLateSideGetsTheLatchedMap) {
  const int domain = 11;
  auto latched_writer = Peer(robot_, domain, {"topic=/map", "qos=latched", "count=1", "subscribers=0", "linger_for=1"});
  ASSERT_FALSE(latched_writer->WaitForLine("published", seconds(30)).empty()) << latched_writer->output();
  Partition(true);
  auto late_reader =
      Peer(workstation_, domain, {"mode=subscribe", "topic=/map", "qos=latched", "count=1", "timeout_s=60"});
  // The partition: for 10 s the workstation finds no publisher.
  EXPECT_TRUE(late_reader->WaitForLine("subscribed", seconds(10)).empty()) << late_reader->output();
  Partition(false);
  EXPECT_EQ(late_reader->WaitForExit(seconds(60)), 0) << late_reader->output();
  EXPECT_EQ(Field(late_reader->output(), "received"), 1) << late_reader->output();
  EXPECT_EQ(latched_writer->WaitForExit(seconds(30)), 0) << latched_writer->output();
}

// The whole replay graph on the robot (the same processes a robot runs, with the replay for the
// drivers), a workstation watching over the lossy link: the graph processes every scan it was sent,
// as it does alone, and the workstation, joining after the data ended, gets the served map.
TEST_P(TwoHosts, TheRobotGraphProcessesEveryScanWhileAWorkstationWatchesOverALossyLink) {
  Impair(0.10, {"delay", "50ms", "10ms", "reorder", "25%", "50%"});
  const int domain = 12;
  // The simulated room for 20 s (100 scans at 5 Hz), replayed in real time.
  std::string world_dir = ::testing::TempDir() + "ddslam_two_hosts_XXXXXX";
  ASSERT_NE(mkdtemp(world_dir.data()), nullptr);
  const std::string world = world_dir + "/room.yaml";
  ASSERT_EQ(RunCommand({"/bin/sh", "-c",
                        "sed 's/duration_s: 150.0/duration_s: 20.0/' '" + SourcePath("config/sim/room.yaml") + "' > '" +
                            world + "' && grep -q 'duration_s: 20.0' '" + world + "'"}),
            0);
  const auto on = [&](const std::string& ns, std::vector<std::string> argv) {
    argv.insert(argv.begin(), {ip_, "netns", "exec", ns, "/usr/bin/env", "DDSLAM_DDS_DISCOVERY=lan"});
    return std::make_unique<ChildProcess>(argv);
  };
  auto graph = on(robot_, {BinPath("ddslam"), "launch", SourcePath("bringup/replay.yaml"), "--set", "dataset=" + world,
                           "--set", "domain_id=" + std::to_string(domain), "--set", "vendor=" + GetParam(),
                           // the replay starts once the graph's front ends subscribe, as drivers start
                           // into a running graph: no scan goes out before its reader matched
                           "--set", "replay.wait_subscribers=1", "--set", "replay.wait_for=/scan_raw,/odom_raw"});
  const std::string sent_line = graph->WaitForLine("sent /scan_raw", seconds(120));
  ASSERT_FALSE(sent_line.empty()) << graph->output();
  const double sent = Field(sent_line, "sent /scan_raw");
  EXPECT_GE(sent, 100) << sent_line;

  // The workstation joins now, after the data: the latched map crosses the lossy link.
  auto map_echo =
      on(workstation_, {BinPath("ddslam"), "topic", "echo", "/map", "--once", "--wait-s", "60", "--array-limit", "4",
                        "--set", "dds.vendor=" + GetParam(), "--set", "dds.domain_id=" + std::to_string(domain)});
  EXPECT_EQ(map_echo->WaitForExit(seconds(120)), 0) << map_echo->output();
  EXPECT_NE(map_echo->output().find("resolution:"), std::string::npos) << map_echo->output();
  EXPECT_NE(map_echo->output().find("frame_id: map"), std::string::npos) << map_echo->output();

  graph->Signal(SIGINT);
  EXPECT_EQ(graph->WaitForExit(seconds(150)), 0) << graph->output();
  const std::string& log = graph->output();
  std::smatch processed;
  ASSERT_TRUE(std::regex_search(log, processed, std::regex(R"(\[slam\].*processed ([0-9]+) scans, skipped ([0-9]+))")))
      << log;
  // Unaffected by the link: at most the first scan of each robot-side hop is lost, none skipped.
  // Both hops (replay -> lidar_ingest, lidar_ingest -> slam) are sensor QoS, volatile, on
  // loopback: a writer that matched its reader a moment before the reader matched it sends the
  // first sample to a reader that drops it (seen in CI on either hop, 100 of 101), so each hop is
  // allowed one scan.
  std::smatch forwarded;
  ASSERT_TRUE(std::regex_search(log, forwarded, std::regex(R"(\[lidar_ingest\].*forwarded ([0-9]+) scans)"))) << log;
  EXPECT_GE(std::stod(forwarded[1]), sent - 1) << log;
  EXPECT_GE(std::stod(processed[1]), std::stod(forwarded[1]) - 1) << log;
  EXPECT_LE(std::stod(processed[1]), std::stod(forwarded[1])) << log;
  EXPECT_EQ(std::stoi(processed[2]), 0) << log;
  std::system(("rm -rf '" + world_dir + "'").c_str());
}

INSTANTIATE_TEST_SUITE_P(Vendors, TwoHosts, ::testing::Values("cyclonedds", "fastdds"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) { return param_info.param; });

}  // namespace
}  // namespace ddslam::testing
