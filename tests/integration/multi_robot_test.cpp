// Several robots on one DDS domain, each graph in its namespace (docs/multi_robot.md), through real
// processes: two `ddslam run` graphs side by side, on different vendors, each map exactly what it
// maps alone; map_merge live; MRCLAM's robots at once. (Stock readers under one namespace and
// `ddslam topic list`: RobotGraph.TwoNamespacedRobotsOnOneDomainAreHeardApartByStockReaders, on
// default discovery, with graphs that stay up.)
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "child_process.hpp"
#include "ddslam_msgs.h"
#include "nav_msgs.h"
#include "runtime/msg_conversions.hpp"
#include "temp_files.hpp"
#include "tf2_msgs.h"
#include "transport/node.hpp"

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
  ASSERT_EQ(run1->WaitForExit(seconds(120)), 0) << run1->output();
  ASSERT_EQ(run2->WaitForExit(seconds(120)), 0) << run2->output();

  EXPECT_FALSE(alone[0].empty());
  EXPECT_TRUE(ReadText(dir + "/together1/trajectory.tum") == alone[0]) << "robot1's trajectory differs";
  EXPECT_TRUE(ReadText(dir + "/together2/trajectory.tum") == alone[1]) << "robot2's trajectory differs";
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
    EXPECT_NE(table.find("| " + std::to_string(robot) + " | /" + ns + " | cyclonedds | 0 |"), std::string::npos)
        << table;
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
  const size_t row = table.find("| 2 | landmarks | (");
  ASSERT_NE(row, std::string::npos) << table;
  const std::string robot2 = table.substr(row);
  const double frame_error_m = NumberAfter(robot2, ") | ");
  EXPECT_GE(frame_error_m, 0.0) << table;
  EXPECT_LT(frame_error_m, 0.15) << table;
  EXPECT_LT(NumberAfter(robot2, " m, "), 6.0) << table;  // degrees
  // Cooperative localization: robot 2's frame from the two robots' sightings of each other alone.
  const size_t by_sightings = robot2.find(" | 15 | ");
  ASSERT_NE(by_sightings, std::string::npos) << table;
  const std::string merge_log = ReadText(dir + "/merged/map_merge.log");
  const std::string sightings = robot2.substr(by_sightings + 8);
  EXPECT_GE(NumberAfter(sightings, ""), 0.0) << table;
  EXPECT_LT(NumberAfter(sightings, ""), 0.15) << table;
  EXPECT_LT(NumberAfter(sightings, " m, "), 6.0) << table;   // degrees
  EXPECT_GT(NumberAfter(sightings, "deg ("), 100) << table;  // sightings between the two
  std::filesystem::remove_all(dir);
}

// tinySLAM robots have no landmarks: map_merge places robot 2 by matching its grid against robot
// 1's over the whole map (any place, any heading), never told where either started; the frame
// found is checked against where the two robots' map frames truly lie (their trajectories fitted
// onto their ground truth). Robot 1's graph and map_merge run on Cyclone DDS, robot 2's on Fast DDS.
TEST(MultiRobot, TwoSimulatedTinySlamRobotsOnTwoVendorsAreMergedByMatchingTheirGrids) {
  const std::string dir = MakeUniqueTempDir("ddslam_team");
  ChildProcess run({BinPath("ddslam"), "run", SourcePath("config/sim/team.yaml"), "--robots", "1-2", "--vendor",
                    "cyclonedds,fastdds", "--out", dir},
                   {{"DDSLAM_DOMAIN_ID", "89"}});
  ASSERT_EQ(run.WaitForExit(seconds(300)), 0) << run.output();
  const std::string table = ReadText(dir + "/robots.md");
  for (const std::string ns : {"robot1", "robot2"}) {
    const std::string log = ReadText(dir + "/" + ns + "/run.log");
    EXPECT_NE(log.find("namespace /" + ns + " ->"), std::string::npos) << log;
    EXPECT_LT(NumberAfter(log, "poses): rmse "), 0.05) << log;
  }
  EXPECT_NE(table.find("| 1 | /robot1 | cyclonedds | 0 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 2 | /robot2 | fastdds | 0 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 1 | frame | (0.000, 0.000, 0.000) |"), std::string::npos) << table;
  const size_t row = table.find("| 2 | grid | (");
  ASSERT_NE(row, std::string::npos) << table << ReadText(dir + "/merged/map_merge.log");
  const std::string robot2 = table.substr(row);
  const double frame_error_m = NumberAfter(robot2, ") | ");
  EXPECT_GE(frame_error_m, 0.0) << table;
  EXPECT_LT(frame_error_m, 0.05) << table;
  EXPECT_LT(NumberAfter(robot2, " m, "), 1.0) << table;  // degrees
  const std::string yaml = ReadText(dir + "/merged/map.yaml");
  EXPECT_NE(yaml.find("image: map.pgm"), std::string::npos) << yaml;
  EXPECT_NE(ReadText(dir + "/merged/map_merge.log").find("2 of 2 robots placed"), std::string::npos)
      << ReadText(dir + "/merged/map_merge.log");
  std::filesystem::remove_all(dir);
}

ddslam_msgs::msg::dds_::Landmark_ MakeLandmark(int id, double x_m, double y_m) {
  ddslam_msgs::msg::dds_::Landmark_ l;
  l.id(id);
  l.x_m(x_m);
  l.y_m(y_m);
  l.covariance({0.01, 0.0, 0.0, 0.01});
  l.observation_count(5);
  return l;
}

// The map_merge process live: two robots' latched landmark maps in (robot2's the same landmarks
// seen from a frame 2 m ahead, turned 90 deg; robot1's with one landmark that is not finite), the
// merged map, map -> robot2/map and the status out, the bad landmark dropped and said, a turned grid
// refused, the files saved at exit.
TEST(MapMerge, MergesTwoRobotsMapsLiveDropsABadLandmarkAndSavesAtExit) {
  const std::string dir = MakeUniqueTempDir("ddslam_map_merge");
  constexpr uint32_t kDomain = 149;
  ChildProcess merge({BinPath("map_merge"), "--config", SourcePath("config/map_merge.yaml"), "--set",
                      "map_merge.save_dir=" + dir, "--set", "dds.domain_id=" + std::to_string(kDomain)});
  ASSERT_NE(merge.WaitForLine("running on domain", seconds(20)), "") << merge.output();
  transport::Node node({transport::Vendor::kCycloneDds, kDomain, transport::Discovery::kLocalhost});
  ddslam_msgs::msg::dds_::LandmarkMap_ merged;
  std::vector<geometry_msgs::msg::dds_::TransformStamped_> transforms;
  node.Subscribe<ddslam_msgs::msg::dds_::LandmarkMap_>("/landmark_map", transport::QosProfile::kLatched,
                                                       [&](const auto& m, const auto&) { merged = m; });
  node.Subscribe<tf2_msgs::msg::dds_::TFMessage_>("/tf", transport::QosProfile::kState,
                                                  [&](const auto& m, const auto&) { transforms = m.transforms(); });
  ddslam_msgs::msg::dds_::MapMergeStatus_ status;
  node.Subscribe<ddslam_msgs::msg::dds_::MapMergeStatus_>("/map_merge/status", transport::QosProfile::kLatched,
                                                          [&](const auto& m, const auto&) { status = m; });
  const grid::Pose2 robot2_in_robot1{2.0, 0.0, M_PI / 2};
  const std::vector<std::array<double, 2>> places = {{0, 0}, {3, 0}, {3, 2}, {0, 4}};
  ddslam_msgs::msg::dds_::LandmarkMap_ robot1, robot2;
  robot1.header().frame_id("robot1/map");
  robot2.header().frame_id("robot2/map");
  const grid::Pose2 inverse = grid::Between(robot2_in_robot1, grid::Pose2{});
  for (size_t i = 0; i < places.size(); ++i) {
    robot1.landmarks().push_back(MakeLandmark(static_cast<int>(i), places[i][0], places[i][1]));
    const grid::Point2 seen = grid::Transform(inverse, {places[i][0], places[i][1]});
    robot2.landmarks().push_back(MakeLandmark(static_cast<int>(i), seen.x_m, seen.y_m));
  }
  robot1.landmarks().push_back(MakeLandmark(9, std::nan(""), 1.0));
  auto out1 = node.CreatePublisher<ddslam_msgs::msg::dds_::LandmarkMap_>("/robot1/landmark_map",
                                                                         transport::QosProfile::kLatched);
  auto out2 = node.CreatePublisher<ddslam_msgs::msg::dds_::LandmarkMap_>("/robot2/landmark_map",
                                                                         transport::QosProfile::kLatched);
  ASSERT_TRUE(out1->Publish(robot1));
  ASSERT_TRUE(out2->Publish(robot2));
  const auto robot2_frame = [&]() -> const geometry_msgs::msg::dds_::TransformStamped_* {
    for (const auto& t : transforms) {
      if (t.child_frame_id() == "robot2/map") return &t;
    }
    return nullptr;
  };
  ASSERT_TRUE(node.SpinUntil(
      [&] {
        // Both placed: had robot2's map come first, it was the merged frame until robot1's came.
        return merged.landmarks().size() == places.size() && robot2_frame() != nullptr && status.robots().size() == 2 &&
               status.robots()[0].aligned() && status.robots()[1].aligned();
      },
      seconds(30)))
      << merge.output();
  EXPECT_EQ(status.robots()[0].robot(), "robot1");
  EXPECT_EQ(status.robots()[1].source(), "landmarks");
  EXPECT_NEAR(status.robots()[1].yaw_rad(), M_PI / 2, 1e-6);
  EXPECT_EQ(status.robots()[1].support(), 4.0);  // its four shared landmarks agree
  EXPECT_EQ(status.merged_landmarks(), 4u);
  // A grid it cannot use (its origin turned) is refused by name; the placements stand.
  nav_msgs::msg::dds_::OccupancyGrid_ turned;
  turned.header().frame_id("robot2/map");
  turned.info().resolution(0.05f);
  turned.info().width(4);
  turned.info().height(4);
  turned.info().origin().orientation().z(std::sin(0.25));
  turned.info().origin().orientation().w(std::cos(0.25));
  turned.data().assign(16, 0);
  auto grid2 =
      node.CreatePublisher<nav_msgs::msg::dds_::OccupancyGrid_>("/robot2/map", transport::QosProfile::kLatched);
  ASSERT_TRUE(grid2->Publish(turned));
  ASSERT_NE(merge.WaitForLine("robot2: grid refused: its origin is rotated", seconds(20)), "") << merge.output();
  const auto& t = *robot2_frame();
  EXPECT_EQ(t.header().frame_id(), "map");
  EXPECT_NEAR(t.transform().translation().x(), 2.0, 1e-6);
  EXPECT_NEAR(t.transform().translation().y(), 0.0, 1e-6);
  EXPECT_NEAR(msgs::YawOf(t.transform().rotation()), M_PI / 2, 1e-6);
  EXPECT_EQ(merged.header().frame_id(), "map");
  for (size_t i = 0; i < places.size(); ++i) {
    EXPECT_NEAR(merged.landmarks()[i].x_m(), places[i][0], 1e-6);
    EXPECT_NEAR(merged.landmarks()[i].y_m(), places[i][1], 1e-6);
    EXPECT_LT(merged.landmarks()[i].covariance()[0], 0.01);  // two robots' estimates fused
    EXPECT_EQ(merged.landmarks()[i].observation_count(), 10u);
  }
  merge.Signal(SIGINT);
  ASSERT_EQ(merge.WaitForExit(seconds(20)), 0) << merge.output();
  EXPECT_NE(merge.output().find("robot1: dropped 1 landmarks not finite"), std::string::npos) << merge.output();
  EXPECT_NE(merge.output().find("robot2: placed by its landmarks (support 4)"), std::string::npos) << merge.output();
  EXPECT_NE(ReadText(dir + "/alignments.csv").find("robot2,1,2,"), std::string::npos)
      << ReadText(dir + "/alignments.csv");
  EXPECT_NE(ReadText(dir + "/landmarks.csv").find("id,x_m,y_m,cov_xx,cov_xy,cov_yy\n0,"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ddslam
