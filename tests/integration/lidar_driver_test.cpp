// lidar_ingest reading an LDS-01 (and a Hokuyo URG over SCIP 2.0) directly on a serial port: the device is a
// pseudo-terminal driven by an emulator that speaks the protocol (the host's 'b' starts it), sending noise, a corrupted
// turn and good turns; then the device is unplugged (its node disappears) and plugged back in.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>

#include "child_process.hpp"
#include "lidar_ingest/lds01_protocol.hpp"
#include "lidar_ingest/scip2_protocol.hpp"
#include "process_vendors.hpp"
#include "runtime/msg_conversions.hpp"
#include "sensor_msgs.h"
#include "transport/node.hpp"

namespace ddslam::testing {
namespace {

using namespace std::chrono;
using transport::QosProfile;

// An LDS-01 on a pseudo-terminal, reachable through a symlink (like a udev /dev/ttyUSB0 name).
class EmulatedLds01 {
 public:
  explicit EmulatedLds01(std::string link) : link_(std::move(link)) {}
  ~EmulatedLds01() { Unplug(); }

  void Plug() {
    char name[256];
    // The emulator holds the slave end open too (a pseudo-terminal whose every slave closed hangs
    // up); the driver opens it by name.
    ASSERT_EQ(openpty(&master_, &slave_, name, nullptr, nullptr), 0);
    // Not inherited by the processes the test starts: closing them here must unplug the device.
    ::fcntl(master_, F_SETFD, FD_CLOEXEC);
    ::fcntl(slave_, F_SETFD, FD_CLOEXEC);
    ::unlink(link_.c_str());
    ASSERT_EQ(::symlink(name, link_.c_str()), 0);
  }
  void Unplug() {
    if (master_ >= 0) ::close(master_);
    if (slave_ >= 0) ::close(slave_);
    master_ = slave_ = -1;
    ::unlink(link_.c_str());
  }
  // Waits until the host has sent `command` (the LDS-01's 'b', SCIP's MD line).
  bool WaitForStart(milliseconds timeout, const std::string& command = "b") {
    const auto deadline = steady_clock::now() + timeout;
    std::string received;
    while (steady_clock::now() < deadline) {
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0 || (p.revents & POLLIN) == 0) continue;
      char c = 0;
      if (::read(master_, &c, 1) != 1) continue;
      received.push_back(c);
      if (received.find(command) != std::string::npos) return true;
    }
    return false;
  }
  void Send(const std::string& text) { Send(std::vector<uint8_t>(text.begin(), text.end())); }
  void Send(const std::vector<uint8_t>& bytes) {
    size_t at = 0;
    while (at < bytes.size()) {
      const ssize_t n = ::write(master_, bytes.data() + at, bytes.size() - at);
      ASSERT_GT(n, 0);
      at += static_cast<size_t>(n);
    }
  }

 private:
  std::string link_;
  int master_ = -1, slave_ = -1;
};

std::vector<uint16_t> RoomRanges() {
  std::vector<uint16_t> r(360);
  for (size_t i = 0; i < r.size(); ++i) r[i] = static_cast<uint16_t>(i % 30 == 0 ? 0 : 800 + 5 * i);
  return r;
}

class Lds01Driver : public ::testing::TestWithParam<Vendors> {};

TEST_P(Lds01Driver, TurnsBecomeScansThroughNoiseCorruptionAndAnUnplug) {
  const Vendors v = GetParam();
  std::string dir = ::testing::TempDir() + "ddslam_lds01_XXXXXX";
  ASSERT_NE(mkdtemp(dir.data()), nullptr);
  const std::string link = dir + "/ttyLDS";
  ChildProcess ingest({BinPath("lidar_ingest"), "--config", SourcePath("config/lidar_ingest.yaml"), "--set",
                       "lidar_ingest.source=lds01:" + link, "--set", "lidar_ingest.frame_id=base_scan", "--set",
                       "lidar_ingest.reconnect_period_s=0.2", "--set", "dds.vendor=" + v.slam, "--set",
                       "dds.domain_id=" + std::to_string(v.domain)});
  // Absent at start: retried.
  ASSERT_NE(ingest.WaitForLine("cannot open", seconds(20)), "") << ingest.output();

  transport::Node node(TestTransport(v));
  std::vector<sensor_msgs::msg::dds_::LaserScan_> scans;
  auto& reader = node.Subscribe<sensor_msgs::msg::dds_::LaserScan_>(
      "/scan", QosProfile::kState, [&](const auto& m, const auto&) { scans.push_back(m); });  // reliable, as the writer
  ASSERT_TRUE(node.SpinUntil([&] { return reader.MatchedCount() > 0; }, seconds(20))) << ingest.output();
  EmulatedLds01 lds(link);
  lds.Plug();
  ASSERT_TRUE(lds.WaitForStart(seconds(20))) << ingest.output();
  const std::vector<uint8_t> turn = lidar_ingest::EncodeLds01Turn(RoomRanges(), {}, 3000);
  std::vector<uint8_t> corrupt = turn;
  for (int p = 0; p < 12; ++p) corrupt[static_cast<size_t>(42 * p + 9)] ^= 0x21;
  lds.Send(std::vector<uint8_t>{0x13, 0xFA, 0x00, 0xFA, 0x37});  // noise and false starts
  lds.Send(corrupt);
  // Turns go on (as from a real LDS-01) until five scans arrived: a writer may learn of the test's
  // reader a moment after the reader learned of it.
  int sent = 0;
  while (scans.size() < 5 && sent < 400) {
    lds.Send(turn);
    ++sent;
    node.SpinUntil([&] { return scans.size() >= 5; }, milliseconds(50));
  }
  ASSERT_GE(scans.size(), 5u) << ingest.output();
  const auto& s = scans.back();
  EXPECT_EQ(s.header().frame_id(), "base_scan");
  ASSERT_EQ(s.ranges().size(), 360u);
  EXPECT_NEAR(s.angle_min(), 359.0 * M_PI / 180, 1e-5);
  EXPECT_NEAR(s.angle_increment(), -M_PI / 180, 1e-6);
  EXPECT_NEAR(s.time_increment(), 1.0 / 1800, 1e-7);
  EXPECT_NEAR(s.ranges()[1], 0.805f, 1e-6);
  EXPECT_TRUE(std::isinf(s.ranges()[30]) && s.ranges()[30] < 0) << "a 0 reading is -Inf (REP 117)";

  // Unplugged: the node disappears; plugged back: the driver reopens it and scans flow again.
  lds.Unplug();
  ASSERT_NE(ingest.WaitForLine("disconnected", seconds(20)), "") << ingest.output();
  lds.Plug();
  ASSERT_TRUE(lds.WaitForStart(seconds(20))) << ingest.output();
  const size_t before_unplug = scans.size();  // (after the replug, the reader is long matched)
  for (int k = 0; k < 3; ++k, ++sent) lds.Send(turn);
  EXPECT_TRUE(node.SpinUntil([&] { return scans.size() >= before_unplug + 3; }, seconds(20)))
      << scans.size() << ingest.output();

  ingest.Signal(SIGINT);
  ASSERT_EQ(ingest.WaitForExit(seconds(20)), 0) << ingest.output();
  // Every good turn sent became a scan; the corrupted one (48 of 60 packets) was dropped.
  EXPECT_NE(ingest.output().find(std::to_string(sent) + " turns"), std::string::npos) << ingest.output();
  EXPECT_NE(ingest.output().find("12 checksum errors"), std::string::npos) << ingest.output();
  EXPECT_NE(ingest.output().find("1 incomplete turns dropped, 2 connects, 1 disconnects"), std::string::npos)
      << ingest.output();
  std::system(("rm -rf '" + dir + "'").c_str());
}

class Scip2Driver : public ::testing::TestWithParam<Vendors> {};

// A Hokuyo URG-04LX over SCIP 2.0 the same way: the host's MD command starts it; noise, a reply
// with a damaged line and good replies; unplugged and plugged back.
TEST_P(Scip2Driver, RepliesBecomeScansThroughNoiseCorruptionAndAnUnplug) {
  const Vendors v = GetParam();
  std::string dir = ::testing::TempDir() + "ddslam_scip2_XXXXXX";
  ASSERT_NE(mkdtemp(dir.data()), nullptr);
  const std::string link = dir + "/ttyACM0";
  EmulatedLds01 urg(link);  // any pseudo-terminal device will do
  urg.Plug();
  ChildProcess ingest({BinPath("lidar_ingest"), "--config", SourcePath("config/lidar_ingest.yaml"), "--set",
                       "lidar_ingest.source=scip2:" + link, "--set", "lidar_ingest.reconnect_period_s=0.2", "--set",
                       "dds.vendor=" + v.slam, "--set", "dds.domain_id=" + std::to_string(v.domain)});
  transport::Node node(TestTransport(v));
  std::vector<sensor_msgs::msg::dds_::LaserScan_> scans;
  auto& reader = node.Subscribe<sensor_msgs::msg::dds_::LaserScan_>(
      "/scan", QosProfile::kState, [&](const auto& m, const auto&) { scans.push_back(m); });
  // Scans published before the reader matched would not reach it (volatile): the device sends after.
  ASSERT_TRUE(node.SpinUntil([&] { return reader.MatchedCount() > 0; }, seconds(20))) << ingest.output();
  const lidar_ingest::Scip2Config c;
  const std::string md = lidar_ingest::Scip2Parser::MdCommand(c);
  ASSERT_TRUE(urg.WaitForStart(seconds(20), md)) << ingest.output();
  std::vector<uint32_t> ranges(682);
  for (size_t i = 0; i < ranges.size(); ++i) ranges[i] = static_cast<uint32_t>(1000 + i);
  std::string damaged = lidar_ingest::EncodeScip2Scan(c, ranges, 5);
  damaged[30] = damaged[30] == '0' ? '1' : '0';
  urg.Send("SCIP2.0\n0Ee\n\n" + md + "00P\n\n" + "garbage line\n" + damaged);
  // Replies go on (as from a real URG) until four scans arrived: a writer may learn of the test's
  // reader a moment after the reader learned of it.
  int sent = 0;
  while (scans.size() < 4 && sent < 400) {
    urg.Send(lidar_ingest::EncodeScip2Scan(c, ranges, static_cast<uint32_t>(100 + sent++)));
    node.SpinUntil([&] { return scans.size() >= 4; }, milliseconds(50));
  }
  ASSERT_GE(scans.size(), 4u) << ingest.output();
  EXPECT_EQ(scans.back().ranges().size(), 682u);
  EXPECT_NEAR(scans.back().ranges()[10], 1.010f, 1e-6);
  EXPECT_NEAR(scans.back().time_increment(), 0.1 / 1024, 1e-8);

  urg.Unplug();
  ASSERT_NE(ingest.WaitForLine("disconnected", seconds(20)), "") << ingest.output();
  urg.Plug();
  ASSERT_TRUE(urg.WaitForStart(seconds(20), md)) << ingest.output();
  const size_t before_unplug = scans.size();
  for (int k = 0; k < 2; ++k, ++sent) urg.Send(lidar_ingest::EncodeScip2Scan(c, ranges, 200 + k));
  EXPECT_TRUE(node.SpinUntil([&] { return scans.size() >= before_unplug + 2; }, seconds(20)))
      << scans.size() << ingest.output();
  ingest.Signal(SIGINT);
  ASSERT_EQ(ingest.WaitForExit(seconds(20)), 0) << ingest.output();
  EXPECT_NE(ingest.output().find(std::to_string(sent) + " scans, 1 checksum errors, 0 bad scans"), std::string::npos)
      << ingest.output();
  EXPECT_NE(ingest.output().find("2 connects, 1 disconnects"), std::string::npos) << ingest.output();
  std::system(("rm -rf '" + dir + "'").c_str());
}

INSTANTIATE_TEST_SUITE_P(Vendors, Scip2Driver,
                         ::testing::Values(Vendors{"cyclonedds", "cyclonedds", 226},
                                           Vendors{"fastdds", "fastdds", 227}),
                         [](const auto& param_info) { return param_info.param.slam; });

INSTANTIATE_TEST_SUITE_P(Vendors, Lds01Driver,
                         ::testing::Values(Vendors{"cyclonedds", "cyclonedds", 223},
                                           Vendors{"fastdds", "fastdds", 224}),
                         [](const auto& param_info) { return param_info.param.slam; });

}  // namespace
}  // namespace ddslam::testing
