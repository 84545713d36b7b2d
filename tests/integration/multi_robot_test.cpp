// Several robots on one DDS domain, each graph in its namespace (docs/multi_robot.md), through real
// processes: two `ddslam run` graphs side by side, on different vendors, each map exactly what it
// maps alone, and `ddslam topic list` shows both robots' topics. (Stock readers under one namespace:
// RobotGraph.TwoNamespacedRobotsOnOneDomainAreHeardApartByStockReaders, on default discovery.)
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "child_process.hpp"
#include "temp_files.hpp"

namespace ddslam {
namespace {

using std::chrono::seconds;
using test_files::MakeUniqueTempDir;
using testing::BinPath;
using testing::ChildProcess;
using testing::SourcePath;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// One robot's run: its data, vendor and namespace.
struct Robot {
  std::string world;
  std::string vendor;
  std::string ros_namespace;
};

std::unique_ptr<ChildProcess> StartRun(const Robot& robot, const std::string& out_dir, int domain, bool in_namespace) {
  std::vector<std::string> argv = {BinPath("ddslam"), "run",        SourcePath(robot.world),
                                   "--vendor",        robot.vendor, "--out",
                                   out_dir,           "--set",      "dds.domain_id=" + std::to_string(domain)};
  if (in_namespace) {
    argv.push_back("--set");
    argv.push_back("ns=" + robot.ros_namespace);
  }
  return std::make_unique<ChildProcess>(argv);
}

// Lossless runs depend on their data's stamps alone, so a graph that took one sample of the other
// robot's (a scan, an odometry message, a mount) would end elsewhere: together on one domain, each
// robot's trajectory must be its alone run's byte for byte.
TEST(MultiRobot, TwoNamespacedGraphsOnOneDomainOnTwoVendorsEachMapOnlyTheirOwnData) {
  const Robot robot1{"config/sim/room.yaml", "cyclonedds", "robot1"};
  const Robot robot2{"config/sim/block.yaml", "fastdds", "robot2"};
  const std::string dir = MakeUniqueTempDir("ddslam_multi_robot");
  std::string alone[2];
  {
    auto run1 = StartRun(robot1, dir + "/alone1", 81, false);
    auto run2 = StartRun(robot2, dir + "/alone2", 82, false);
    ASSERT_EQ(run1->WaitForExit(seconds(120)), 0) << run1->output();
    ASSERT_EQ(run2->WaitForExit(seconds(120)), 0) << run2->output();
    alone[0] = ReadText(dir + "/alone1/trajectory.tum");
    alone[1] = ReadText(dir + "/alone2/trajectory.tum");
  }
  constexpr int kTogether = 87;
  auto run1 = StartRun(robot1, dir + "/together1", kTogether, true);
  auto run2 = StartRun(robot2, dir + "/together2", kTogether, true);
  ASSERT_NE(run1->WaitForLine("namespace /robot1 ->", seconds(60)), "") << run1->output();
  ASSERT_NE(run2->WaitForLine("namespace /robot2 ->", seconds(60)), "") << run2->output();
  ChildProcess list({BinPath("ddslam"), "topic", "list", "--wait-s", "2", "--set",
                     "dds.domain_id=" + std::to_string(kTogether), "--set", "dds.discovery=localhost"});
  ASSERT_EQ(list.WaitForExit(seconds(30)), 0) << list.output();
  ASSERT_EQ(run1->WaitForExit(seconds(120)), 0) << run1->output();
  ASSERT_EQ(run2->WaitForExit(seconds(120)), 0) << run2->output();

  EXPECT_FALSE(alone[0].empty());
  EXPECT_TRUE(ReadText(dir + "/together1/trajectory.tum") == alone[0]) << "robot1's trajectory differs";
  EXPECT_TRUE(ReadText(dir + "/together2/trajectory.tum") == alone[1]) << "robot2's trajectory differs";
  for (const char* topic : {"/robot1/pose", "/robot2/pose", "/robot1/scan", "/robot2/scan", "/robot1/tf",
                            "/robot2/tf_static", "/robot2/map"}) {
    EXPECT_NE(list.output().find(std::string(topic) + " "), std::string::npos) << topic << "\n" << list.output();
  }
  EXPECT_EQ(list.output().find("\n/pose "), std::string::npos) << list.output();
  std::filesystem::remove_all(dir);
}

// The number after `key` in `text` (-1 when absent).
double NumberAfter(const std::string& text, const std::string& key) {
  const size_t at = text.find(key);
  return at == std::string::npos ? -1.0 : std::atof(text.c_str() + at + key.size());
}

// MRCLAM's robots at once (`ddslam run --robots`): each robot's graph in its namespace on one
// domain maps as it does alone (ATE 0.184 and 0.268 m, 15 landmarks each, measured alone), and
// map_merge aligns robot2's map onto robot1's from the landmarks they share (measured against the
// ground truth's: 0.077 m, 3.9 deg) and fuses them into a map better than either robot's (0.091 m
// against 0.170 and 0.100 m).
TEST(MultiRobot, TheRobotsOfMrclamMapAtOnceEachInItsNamespaceAndMergeIntoABetterMap) {
  const std::string dir = MakeUniqueTempDir("ddslam_robots");
  ChildProcess run({BinPath("ddslam"), "run", SourcePath("tests/data/mrclam/Dataset6"), "--robots", "1-2", "--backend",
                    "fastslam", "--out", dir},
                   {{"DDSLAM_DOMAIN_ID", "88"}});
  ASSERT_EQ(run.WaitForExit(seconds(300)), 0) << run.output();
  const std::string table = ReadText(dir + "/robots.md");
  double best_alone_m = 1e9;
  for (const auto& [robot, bound] : {std::pair{1, 0.21}, std::pair{2, 0.30}}) {
    const std::string ns = "robot" + std::to_string(robot);
    const std::string log = ReadText(dir + "/" + ns + "/run.log");
    EXPECT_NE(table.find("| " + std::to_string(robot) + " | /" + ns + " | 0 |"), std::string::npos) << table;
    EXPECT_NE(log.find("namespace /" + ns + " ->"), std::string::npos) << log;
    const double ate_m = NumberAfter(log, "poses): rmse ");
    EXPECT_GT(ate_m, 0.0) << log;
    EXPECT_LT(ate_m, bound) << log;
    EXPECT_NE(log.find("- landmarks: 15 matched (0 only estimated"), std::string::npos) << log;
    const double landmarks_m = NumberAfter(log.substr(log.find("- landmarks: ")), "RMSE ");
    EXPECT_GT(landmarks_m, 0.0) << log;
    best_alone_m = std::min(best_alone_m, landmarks_m);
  }
  const double merged_m = NumberAfter(table, "merged landmark map: 15 landmarks, RMSE ");
  EXPECT_GT(merged_m, 0.0) << table;
  EXPECT_LT(merged_m, best_alone_m) << table;
  const size_t row = table.find("| 2 | yes | (");
  ASSERT_NE(row, std::string::npos) << table;
  const std::string robot2 = table.substr(row);
  const double frame_error_m = NumberAfter(robot2, ") | ");
  EXPECT_GE(frame_error_m, 0.0) << table;
  EXPECT_LT(frame_error_m, 0.15) << table;
  EXPECT_LT(NumberAfter(robot2, " m, "), 6.0) << table;  // degrees
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ddslam
