// Clean shutdown of a real process: SIGINT/SIGTERM wake a blocked wait at once, the process exits 0,
// and nothing is left behind in /dev/shm.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <set>

#include "child_process.hpp"

namespace ddslam::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

std::set<std::string> ShmEntries() {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm", ec)) names.insert(e.path().filename());
  return names;
}

struct Case {
  std::string vendor;
  int signal_number;
  int domain;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.vendor << " signal " << c.signal_number; }

class Shutdown : public ::testing::TestWithParam<Case> {};

TEST_P(Shutdown, SignalWakesABlockedWaitAndLeavesNoSharedMemory) {
  const auto before = ShmEntries();
  // A subscriber with nobody to talk to: it blocks waiting for a publisher for up to 300 s.
  ChildProcess peer({BinPath("ddslam_scan_peer"), "--set", "dds.vendor=" + GetParam().vendor, "--set",
                     "dds.domain_id=" + std::to_string(GetParam().domain), "--set", "peer.mode=subscribe", "--set",
                     "peer.timeout_s=300"});
  ASSERT_NE(peer.WaitForLine("waiting for a publisher", seconds(20)), "") << peer.output();
  const auto start = std::chrono::steady_clock::now();
  peer.Signal(GetParam().signal_number);
  // A stop must not wait out the 300 s; 60 s is far beyond participant teardown on a loaded machine
  // and far below the wait a missed wake-up would give.
  const int code = peer.WaitForExit(seconds(60));
  const auto took = std::chrono::duration_cast<milliseconds>(std::chrono::steady_clock::now() - start);
  EXPECT_EQ(code, 0) << "exit " << code << " after " << took.count() << " ms\n" << peer.output();
  EXPECT_NE(peer.output().find("stop requested"), std::string::npos) << peer.output();
  const auto after = ShmEntries();
  for (const auto& name : after) EXPECT_TRUE(before.count(name)) << "left in /dev/shm: " << name;
}

INSTANTIATE_TEST_SUITE_P(BothVendors, Shutdown,
                         ::testing::Values(Case{"cyclonedds", SIGINT, 160}, Case{"cyclonedds", SIGTERM, 161},
                                           Case{"fastdds", SIGINT, 162}, Case{"fastdds", SIGTERM, 163}),
                         [](const auto& param_info) {
                           return param_info.param.vendor +
                                  (param_info.param.signal_number == SIGINT ? "_sigint" : "_sigterm");
                         });

}  // namespace
}  // namespace ddslam::testing
