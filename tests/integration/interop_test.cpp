// Cross-process, cross-vendor transport tests: a publisher process and a subscriber process (both
// ddslam_scan_peer) on their own DDS domain, for every writer/reader vendor pair.
#include <gtest/gtest.h>

#include <regex>

#include "child_process.hpp"

namespace ddslam::testing {
namespace {

using std::chrono::seconds;

struct Direction {
  std::string writer;
  std::string reader;
  int index;
};

void PrintTo(const Direction& d, std::ostream* os) { *os << d.writer << " -> " << d.reader; }

// A peer process with the given vendor, domain and peer.* settings.
std::unique_ptr<ChildProcess> StartPeer(const std::string& vendor, int domain, const std::vector<std::string>& sets) {
  std::vector<std::string> argv = {BinPath("ddslam_scan_peer"), "--set", "dds.vendor=" + vendor, "--set",
                                   "dds.domain_id=" + std::to_string(domain)};
  for (const auto& s : sets) {
    argv.push_back("--set");
    argv.push_back("peer." + s);
  }
  return std::make_unique<ChildProcess>(argv);
}

// Pulls "key value" pairs out of the subscriber's summary line.
double Field(const std::string& line, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(line, m, std::regex(key + " (-?[0-9.e+-]+)"))) return -1;
  return std::stod(m[1]);
}

class Interop : public ::testing::TestWithParam<Direction> {
 protected:
  int Domain(int test_number) const { return 100 + test_number * 4 + GetParam().index; }
};

TEST_P(Interop, ScansArriveIntactAndInOrderOfContent) {
  const int domain = Domain(0);
  // The peers hand-shake before streaming (the reader reports its match on a latched topic), so not
  // one sample may be lost, even though the state profile is volatile.
  auto sub = StartPeer(GetParam().reader, domain, {"mode=subscribe", "count=100", "qos=state", "timeout_s=30"});
  auto pub =
      StartPeer(GetParam().writer, domain, {"mode=publish", "count=100", "rate_hz=100", "qos=state", "timeout_s=30"});
  ASSERT_EQ(sub->WaitForExit(seconds(40)), 0) << sub->output();
  EXPECT_EQ(pub->WaitForExit(seconds(40)), 0) << pub->output();
  const std::string line = sub->output().substr(sub->output().find("received"));
  EXPECT_EQ(Field(line, "gaps"), 0) << line;
  EXPECT_EQ(Field(line, "received"), 100) << line;
  EXPECT_EQ(Field(line, "corrupt"), 0) << line;
  EXPECT_EQ(Field(line, "rejected"), 0) << line;
}

TEST_P(Interop, LateJoinerGetsLatchedSampleWithinOneSecond) {
  const int domain = Domain(1);
  auto pub = StartPeer(GetParam().writer, domain,
                       {"mode=publish", "count=1", "qos=latched", "subscribers=0", "linger_for=1", "timeout_s=30"});
  ASSERT_NE(pub->WaitForLine("published 1", seconds(20)), "") << pub->output();
  auto sub = StartPeer(GetParam().reader, domain, {"mode=subscribe", "count=1", "qos=latched", "timeout_s=20"});
  ASSERT_EQ(sub->WaitForExit(seconds(30)), 0) << sub->output();
  const std::string line = sub->output().substr(sub->output().find("received"));
  const double latency_ms = Field(line, "first_after_match_ms");
  EXPECT_GE(latency_ms, 0) << line;
  EXPECT_LT(latency_ms, 1000) << line;
  EXPECT_EQ(pub->WaitForExit(seconds(30)), 0) << pub->output();
}

TEST_P(Interop, FortyHertzFullScansWithSensorQosLoseNothing) {
  const int domain = Domain(2);
  // After the hand-shake both sides are matched: with a best-effort reader at 40 Hz, not one scan may
  // be lost.
  auto sub = StartPeer(GetParam().reader, domain, {"mode=subscribe", "count=400", "qos=sensor", "timeout_s=40"});
  auto pub = StartPeer(GetParam().writer, domain,
                       {"mode=publish", "count=400", "rate_hz=40", "beams=1081", "qos=sensor", "timeout_s=40"});
  EXPECT_EQ(sub->WaitForExit(seconds(60)), 0) << sub->output();
  EXPECT_EQ(pub->WaitForExit(seconds(60)), 0) << pub->output();
  const std::string line = sub->output().substr(sub->output().find("received"));
  EXPECT_EQ(Field(line, "gaps"), 0) << line;
  EXPECT_EQ(Field(line, "leading"), 0) << line;
  EXPECT_EQ(Field(line, "corrupt"), 0) << line;
}

TEST_P(Interop, LosslessLosesNothingWithAReaderSlowerThanTheWriter) {
  const int domain = Domain(3);
  // 300 samples at full speed against 3 ms of work per sample: the writer must block, never drop.
  auto sub = StartPeer(GetParam().reader, domain,
                       {"mode=subscribe", "count=300", "qos=lossless", "work_ms=3", "timeout_s=60"});
  auto pub = StartPeer(GetParam().writer, domain, {"mode=publish", "count=300", "qos=lossless", "timeout_s=60"});
  EXPECT_EQ(sub->WaitForExit(seconds(90)), 0) << sub->output();
  EXPECT_EQ(pub->WaitForExit(seconds(90)), 0) << pub->output();
  const std::string line = sub->output().substr(sub->output().find("received"));
  EXPECT_EQ(Field(line, "received"), 300) << line;
  EXPECT_EQ(Field(line, "duplicates"), 0) << line;
}

INSTANTIATE_TEST_SUITE_P(AllDirections, Interop,
                         ::testing::Values(Direction{"cyclonedds", "cyclonedds", 0}, Direction{"fastdds", "fastdds", 1},
                                           Direction{"fastdds", "cyclonedds", 2},
                                           Direction{"cyclonedds", "fastdds", 3}),
                         [](const auto& param_info) {
                           return param_info.param.writer + "_to_" + param_info.param.reader;
                         });

}  // namespace
}  // namespace ddslam::testing
