// The map_server process over real DDS, per vendor pair: a map it received is served to a subscriber
// that joins after the map's publisher is gone; `ddslam map save` writes files that reload to the
// same cells; a map file given at start is published; malformed maps are dropped and counted.
#include <gtest/gtest.h>
#include <unistd.h>

#include <functional>
#include <limits>

#include "child_process.hpp"
#include "grid/map_io.hpp"
#include "nav_msgs.h"
#include "runtime/msg_conversions.hpp"
#include "transport/node.hpp"

namespace ddslam::testing {
namespace {

using namespace std::chrono;
using transport::QosProfile;
using OccupancyGridMsg = nav_msgs::msg::dds_::OccupancyGrid_;

struct Vendors {
  std::string server;
  std::string test;
  int domain;
};
void PrintTo(const Vendors& v, std::ostream* os) { *os << "map_server on " << v.server << ", test on " << v.test; }

transport::TransportConfig Transport(const Vendors& v) {
  return {v.test == "fastdds" ? transport::Vendor::kFastDds : transport::Vendor::kCycloneDds,
          static_cast<uint32_t>(v.domain), transport::Discovery::kLocalhost};
}

std::vector<std::string> ServerArgs(const Vendors& v, const std::vector<std::string>& sets = {}) {
  std::vector<std::string> args{
      BinPath("map_server"),    "--config", SourcePath("config/map_server.yaml"),       "--set",
      "dds.vendor=" + v.server, "--set",    "dds.domain_id=" + std::to_string(v.domain)};
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  return args;
}

std::string TempDir() {
  std::string pattern = ::testing::TempDir() + "ddslam_map_server_XXXXXX";
  return mkdtemp(pattern.data()) != nullptr ? pattern : "";
}

// A 30 x 20 map with a wall, free space and unknown cells.
grid::OccupancyMap TestMap() {
  grid::OccupancyMap m;
  m.resolution_m = 0.05;
  m.width = 30;
  m.height = 20;
  m.origin = {-1.0, -0.5, 0.0};
  m.data.assign(600, -1);
  for (int x = 0; x < 30; ++x) {
    for (int y = 0; y < 10; ++y) m.data[static_cast<size_t>(y * 30 + x)] = x == 20 ? 100 : 0;
  }
  return m;
}

// Receives the latched /map; returns it once one arrives (or nullopt after the timeout).
std::optional<OccupancyGridMsg> LatchedMap(const Vendors& v, seconds timeout) {
  transport::Node node(Transport(v));
  std::optional<OccupancyGridMsg> map;
  node.Subscribe<OccupancyGridMsg>("/map", QosProfile::kLatched, [&](const auto& m, const auto&) { map = m; });
  node.SpinUntil([&] { return map.has_value(); }, timeout);
  return map;
}

class MapServer : public ::testing::TestWithParam<Vendors> {};

TEST_P(MapServer, ServesLateJoinersAndSavesOnRequest) {
  const Vendors v = GetParam();
  ChildProcess server(ServerArgs(v));
  const grid::OccupancyMap sent = TestMap();
  {
    // The SLAM side: publishes a malformed map and a good one, each acknowledged by the server's
    // reader (the only reader on this domain), then goes away.
    transport::Node node(Transport(v));
    auto pub = node.CreatePublisher<OccupancyGridMsg>("/map", QosProfile::kLatched);
    auto bad = msgs::ToOccupancyGridMsg(sent, "map", 12.0, 1.0);
    bad.data().resize(10);  // inconsistent with 30 x 20: must be dropped
    ASSERT_TRUE(node.SpinUntil([&] { return pub->MatchedCount() > 0; }, seconds(20))) << server.output();
    ASSERT_TRUE(pub->Publish(bad));
    // The server's latched reader keeps one sample: the good map must not replace the bad one
    // before the server has taken it.
    ASSERT_NE(server.WaitForLine("dropped a map", seconds(20)), "") << server.output();
    ASSERT_TRUE(pub->Publish(msgs::ToOccupancyGridMsg(sent, "map", 12.5, 1.0)));
    ASSERT_TRUE(pub->WaitForAcknowledgments(milliseconds(20000)));
  }
  // A subscriber joining now, with the original publisher gone, still gets the map at once.
  const auto late = LatchedMap(v, seconds(20));
  ASSERT_TRUE(late.has_value()) << server.output();
  EXPECT_EQ(late->data(), sent.data);
  EXPECT_DOUBLE_EQ(msgs::ToSeconds(late->header().stamp()), 12.5);

  const std::string dir = TempDir();
  ChildProcess save({BinPath("ddslam"), "map", "save", dir + "/saved", "--set", "dds.vendor=" + v.test, "--set",
                     "dds.domain_id=" + std::to_string(v.domain)});
  ASSERT_EQ(save.WaitForExit(seconds(40)), 0) << save.output() << server.output();
  EXPECT_NE(save.output().find(dir + "/saved.yaml"), std::string::npos) << save.output();
  const grid::OccupancyMap reloaded = grid::LoadMap(dir + "/saved.yaml");
  EXPECT_EQ(reloaded.data, sent.data);
  EXPECT_EQ(reloaded.width, 30);
  EXPECT_NEAR(reloaded.origin.x_m, -1.0, 1e-9);

  // A save the server cannot do is answered with the reason.
  ChildProcess refused({BinPath("ddslam"), "map", "save", "/nonexistent-dir/m", "--set", "dds.vendor=" + v.test,
                        "--set", "dds.domain_id=" + std::to_string(v.domain)});
  EXPECT_EQ(refused.WaitForExit(seconds(40)), 1) << refused.output();
  EXPECT_NE(refused.output().find("/nonexistent-dir/m.pgm: cannot create"), std::string::npos) << refused.output();
  server.Signal(SIGINT);
  EXPECT_EQ(server.WaitForExit(seconds(20)), 0) << server.output();
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST_P(MapServer, PublishesAMapFileGivenAtStart) {
  Vendors v = GetParam();
  v.domain += 35;  // a domain of its own: ctest runs the cases of this suite in parallel
  ChildProcess server(ServerArgs(v, {"map_server.load_map_yaml=" + SourcePath("components/grid/test/data/tiny.yaml")}));
  const auto map = LatchedMap(v, seconds(20));
  ASSERT_TRUE(map.has_value()) << server.output();
  EXPECT_EQ(map->data(), grid::LoadMap(SourcePath("components/grid/test/data/tiny.yaml")).data);
  EXPECT_FLOAT_EQ(map->info().resolution(), 0.5f);
  EXPECT_EQ(map->header().frame_id(), "map");
  server.Signal(SIGINT);
  EXPECT_EQ(server.WaitForExit(seconds(20)), 0) << server.output();
}

INSTANTIATE_TEST_SUITE_P(Vendors, MapServer,
                         ::testing::Values(Vendors{"cyclonedds", "cyclonedds", 190},
                                           Vendors{"fastdds", "cyclonedds", 191},
                                           Vendors{"cyclonedds", "fastdds", 192}),
                         [](const auto& param_info) {
                           return "server_" + param_info.param.server + "_test_" + param_info.param.test;
                         });

// Well-formed maps with hostile values, sent losslessly in order with a good map last: each is dropped
// with its reason and counted, the good one is served, and the server lives on.
class MapServerHostile : public ::testing::TestWithParam<Vendors> {};

TEST_P(MapServerHostile, DropsAndCountsEveryMalformedMapAndServesTheGoodOne) {
  const Vendors v = GetParam();
  ChildProcess server(ServerArgs(
      v, {"dds.topic_qos./map=lossless", "map_server.output_topic=/map_served", "map_server.save_on_shutdown=false"}));
  transport::TransportConfig tc = Transport(v);
  tc.topic_qos = {{"/map", QosProfile::kLossless}};
  transport::Node node(tc);
  auto pub = node.CreatePublisher<OccupancyGridMsg>("/map", QosProfile::kLatched);
  std::optional<OccupancyGridMsg> served;
  node.Subscribe<OccupancyGridMsg>("/map_served", QosProfile::kLatched,
                                   [&](const auto& m, const auto&) { served = m; });
  ASSERT_TRUE(node.SpinUntil([&] { return pub->MatchedCount() > 0; }, seconds(20))) << server.output();

  const grid::OccupancyMap good = TestMap();
  const auto base = [&] { return msgs::ToOccupancyGridMsg(good, "map", 12.0, 1.0); };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::pair<std::string, OccupancyGridMsg>> hostile;
  const auto add = [&](const std::string& reason, const std::function<void(OccupancyGridMsg&)>& spoil) {
    OccupancyGridMsg m = base();
    spoil(m);
    hostile.emplace_back(reason, m);
  };
  add("600 cells for 30 x 21", [](auto& m) { m.info().height(21); });
  add("10 cells for 30 x 20", [](auto& m) { m.data().resize(10); });
  add("600 cells for 65536 x 65536", [](auto& m) {
    m.info().width(65536);
    m.info().height(65536);
  });
  add("the map is empty", [](auto& m) { m.info().width(0); });
  add("resolution must be finite and > 0", [](auto& m) { m.info().resolution(0.0f); });
  add("resolution must be finite and > 0", [&](auto& m) { m.info().resolution(static_cast<float>(nan)); });
  add("resolution must be finite and > 0", [](auto& m) { m.info().resolution(-0.05f); });
  add("outside -1..100", [](auto& m) { m.data()[5] = 101; });
  add("origin has a NaN", [&](auto& m) { m.info().origin().position().x(nan); });
  add("not a unit quaternion", [](auto& m) { m.info().origin().orientation().w(0.0); });
  add("header.frame_id is empty", [](auto& m) { m.header().frame_id(""); });
  add("header.frame_id is 65536 characters", [](auto& m) { m.header().frame_id(std::string(65536, 'f')); });
  for (const auto& [reason, m] : hostile) ASSERT_TRUE(pub->Publish(m)) << reason;
  ASSERT_TRUE(pub->Publish(msgs::ToOccupancyGridMsg(good, "map", 12.5, 1.0)));
  ASSERT_TRUE(pub->WaitForAcknowledgments(milliseconds(20000))) << server.output();
  ASSERT_TRUE(node.SpinUntil([&] { return served.has_value(); }, seconds(20))) << server.output();
  EXPECT_EQ(served->data(), good.data);
  EXPECT_DOUBLE_EQ(msgs::ToSeconds(served->header().stamp()), 12.5);
  server.Signal(SIGINT);
  ASSERT_EQ(server.WaitForExit(seconds(20)), 0) << server.output();
  EXPECT_NE(server.output().find("received 1 maps, rejected " + std::to_string(hostile.size()) + " malformed"),
            std::string::npos)
      << server.output();
  // The first warnings name their reasons (later ones may be rate-limited).
  EXPECT_NE(server.output().find("/map: dropped a map: " + hostile[0].first), std::string::npos) << server.output();
}

INSTANTIATE_TEST_SUITE_P(Vendors, MapServerHostile,
                         ::testing::Values(Vendors{"cyclonedds", "fastdds", 129},
                                           Vendors{"fastdds", "cyclonedds", 130}),
                         [](const auto& param_info) {
                           return "server_" + param_info.param.server + "_test_" + param_info.param.test;
                         });

// Maps name their SLAM session in info.map_load_time: an older session's map is dropped; a newer
// session's map replaces the served one only after the served one was saved, with a warning.
TEST(MapServerSessions, AnOlderSessionIsDroppedAndANewerOneReplacesAfterSaving) {
  const Vendors v{"cyclonedds", "cyclonedds", 217};
  const std::string dir = TempDir();
  ChildProcess server(ServerArgs(v, {"map_server.output_topic=/map_served", "map_server.save_prefix=" + dir + "/m",
                                     "map_server.save_on_shutdown=false"}));
  transport::Node node(Transport(v));
  auto pub = node.CreatePublisher<OccupancyGridMsg>("/map", QosProfile::kLatched);
  std::optional<OccupancyGridMsg> served;
  node.Subscribe<OccupancyGridMsg>("/map_served", QosProfile::kLatched,
                                   [&](const auto& m, const auto&) { served = m; });
  ASSERT_TRUE(node.SpinUntil([&] { return pub->MatchedCount() > 0; }, seconds(20))) << server.output();

  const grid::OccupancyMap first = TestMap();
  const double session_s = 1.7e9;  // 2023-11-14 22:13:20 UTC
  ASSERT_TRUE(pub->Publish(msgs::ToOccupancyGridMsg(first, "map", 10.0, session_s)));
  ASSERT_TRUE(node.SpinUntil([&] { return served && served->data() == first.data; }, seconds(20))) << server.output();

  grid::OccupancyMap older = TestMap();
  older.data.assign(older.data.size(), 0);
  ASSERT_TRUE(pub->Publish(msgs::ToOccupancyGridMsg(older, "map", 20.0, session_s - 3600)));
  ASSERT_NE(server.WaitForLine("older than the served session 20231114-221320", seconds(20)), "") << server.output();

  grid::OccupancyMap newer = TestMap();
  newer.data.assign(newer.data.size(), 100);
  ASSERT_TRUE(pub->Publish(msgs::ToOccupancyGridMsg(newer, "map", 5.0, session_s + 60)));
  const std::string line = server.WaitForLine("replaces the map of session 20231114-221320", seconds(20));
  ASSERT_NE(line, "") << server.output();
  EXPECT_NE(line.find("saved to " + dir + "/m-session-20231114-221320.yaml"), std::string::npos) << line;
  ASSERT_TRUE(node.SpinUntil([&] { return served && served->data() == newer.data; }, seconds(20))) << server.output();
  EXPECT_EQ(grid::LoadMap(dir + "/m-session-20231114-221320.yaml").data, first.data);
  server.Signal(SIGINT);
  EXPECT_EQ(server.WaitForExit(seconds(20)), 0) << server.output();
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(MapServerConfig, AMissingMapFileIsAnErrorNamingIt) {
  ChildProcess server(
      {BinPath("map_server"), "--set", "dds.domain_id=193", "--set", "map_server.load_map_yaml=/nonexistent/map.yaml"});
  EXPECT_EQ(server.WaitForExit(seconds(20)), 3) << server.output();
  EXPECT_NE(server.output().find("/nonexistent/map.yaml: cannot open the map file"), std::string::npos)
      << server.output();
}

}  // namespace
}  // namespace ddslam::testing
