// bringup/robot.yaml as a robot runs it, inside a network namespace of its own (ROS 2's default
// discovery: multicast on the namespace's loopback): the SLAM backend killed with SIGKILL mid-mapping
// is restarted by the launcher, resumes from its checkpoint, and the map and trajectory go on.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <vector>

#include "child_process.hpp"
#include "common/monotonic_clock.hpp"
#include "ddslam_msgs.h"
#include "driver_messages.hpp"
#include "geometry_msgs.h"
#include "grid/map_io.hpp"
#include "nav_msgs.h"
#include "runtime/msg_conversions.hpp"
#include "sensor_msgs.h"
#include "synthetic_world.hpp"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam::testing {
namespace {

using namespace std::chrono;
using transport::QosProfile;
using OccupancyGridMsg = nav_msgs::msg::dds_::OccupancyGrid_;

pid_t PidIn(const std::string& line) {
  const size_t at = line.find("(pid ");
  return at == std::string::npos ? -1 : static_cast<pid_t>(std::stol(line.substr(at + 5)));
}

std::string FreshDir() {
  std::string pattern = ::testing::TempDir() + "ddslam_robot_XXXXXX";
  return mkdtemp(pattern.data()) != nullptr ? pattern : "";
}

struct StampedPose {
  double stamp_s;
  grid::Pose2 pose;
};

// The sample of `track` nearest to `stamp_s`.
const StampedPose& Nearest(const std::vector<StampedPose>& track, double stamp_s) {
  const StampedPose* best = &track.front();
  for (const StampedPose& p : track) {
    if (std::abs(p.stamp_s - stamp_s) < std::abs(best->stamp_s - stamp_s)) best = &p;
  }
  return *best;
}

// Occupied cells (>= 65 %) as world points.
std::vector<grid::Point2> OccupiedCells(const grid::OccupancyMap& map) {
  std::vector<grid::Point2> cells;
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (map.data[static_cast<size_t>(y * map.width + x)] >= 65) {
        cells.push_back({map.origin.x_m + (x + 0.5) * map.resolution_m, map.origin.y_m + (y + 0.5) * map.resolution_m});
      }
    }
  }
  return cells;
}

// Occupied at `p`, or with `tolerance_cells` > 0 in one of the cells that close.
bool OccupiedAt(const grid::OccupancyMap& map, grid::Point2 p, int tolerance_cells = 0) {
  const int cx = static_cast<int>(std::floor((p.x_m - map.origin.x_m) / map.resolution_m));
  const int cy = static_cast<int>(std::floor((p.y_m - map.origin.y_m) / map.resolution_m));
  for (int y = cy - tolerance_cells; y <= cy + tolerance_cells; ++y) {
    for (int x = cx - tolerance_cells; x <= cx + tolerance_cells; ++x) {
      if (x >= 0 && y >= 0 && x < map.width && y < map.height && map.data[static_cast<size_t>(y * map.width + x)] >= 65)
        return true;
    }
  }
  return false;
}

TEST(RobotGraph, TheSlamBackendKilledMidMappingResumesItsMapAndPose) {
  const int domain = 218;
  const std::string dir = FreshDir();
  ChildProcess launch({BinPath("ddslam"), "launch", SourcePath("bringup/robot.yaml"), "--set", "state_dir=" + dir,
                       "--set", "map_server.save_prefix=" + dir + "/map", "--set",
                       "dds.domain_id=" + std::to_string(domain)});
  const pid_t slam = PidIn(launch.WaitForLine("[slam] started (pid", seconds(20)));
  ASSERT_GT(slam, 0) << launch.output();
  ASSERT_NE(launch.WaitForLine("[map_server] [info] running on domain", seconds(20)), "") << launch.output();

  transport::Node node({transport::Vendor::kCycloneDds, static_cast<uint32_t>(domain), transport::Discovery::kLan});
  std::vector<StampedPose> poses, odometry;
  std::optional<OccupancyGridMsg> map;
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>(
      "/pose", QosProfile::kState, [&](const auto& m, const auto&) {
        poses.push_back({msgs::ToSeconds(m.header().stamp()), msgs::ToPose2(m.pose().pose())});
      });
  node.Subscribe<nav_msgs::msg::dds_::Odometry_>("/odom", QosProfile::kSensor, [&](const auto& m, const auto&) {
    odometry.push_back({msgs::ToSeconds(m.header().stamp()), msgs::ToPose2(m.pose().pose())});
  });
  std::vector<OccupancyGridMsg> maps_after_kill;
  bool killed = false;
  node.Subscribe<OccupancyGridMsg>("/map", QosProfile::kLatched, [&](const auto& m, const auto&) {
    map = m;
    if (killed) maps_after_kill.push_back(m);
  });

  // The Intel log's first 400 s at 10x real time, as drivers would publish it.
  ChildProcess replay({BinPath("ddslam"), "replay", SourcePath("tests/data/carmen/intel.clf.gz"), "--rate", "10",
                       "--duration", "400", "--quiet", "--set", "dds.domain_id=" + std::to_string(domain)});
  ASSERT_TRUE(node.SpinUntil([&] { return poses.size() >= 40 && map.has_value(); }, seconds(60)))
      << poses.size() << " poses\n"
      << launch.output() << replay.output();

  const grid::OccupancyMap before = msgs::ToOccupancyMap(*map);
  const auto map_before_stamp = map->header().stamp();
  const auto map_before_session = map->info().map_load_time();
  const std::vector<grid::Point2> occupied_before = OccupiedCells(before);
  const StampedPose last_before = poses.back();
  const size_t poses_before = poses.size();
  ASSERT_EQ(kill(slam, SIGKILL), 0);
  killed = true;
  ASSERT_NE(launch.WaitForLine("[slam] exited with code 137; respawn 1 of 3", seconds(20)), "") << launch.output();
  const std::string resumed =
      launch.WaitForLine("resumed the session of " + dir + "/checkpoint/tinyslam.ckpt", seconds(20));
  ASSERT_NE(resumed, "") << launch.output();
  EXPECT_NE(resumed.find("odometry continues"), std::string::npos) << resumed;

  // The rest of the data.
  while (replay.WaitForExit(milliseconds(1)) < 0) node.SpinUntil([] { return false; }, milliseconds(100));
  ASSERT_GT(poses.size(), poses_before + 20) << launch.output();
  launch.Signal(SIGINT);
  ASSERT_EQ(launch.WaitForExit(seconds(60)), 0) << launch.output();
  EXPECT_EQ(launch.output().find("new SLAM session"), std::string::npos) << launch.output();

  // The restarted backend's first map is the checkpoint's: it holds the map the server had before
  // the kill (the checkpoint is written with every /map), in the same map frame.
  const auto kept_in = [&](const grid::OccupancyMap& later, int tolerance_cells = 0) {
    size_t kept = 0;
    for (const grid::Point2& p : occupied_before) kept += OccupiedAt(later, p, tolerance_cells) ? 1 : 0;
    return static_cast<double>(kept) / static_cast<double>(occupied_before.size());
  };
  ASSERT_FALSE(occupied_before.empty());
  const auto restored = std::find_if(maps_after_kill.begin(), maps_after_kill.end(), [&](const OccupancyGridMsg& m) {
    return msgs::ToSeconds(m.header().stamp()) >= msgs::ToSeconds(map_before_stamp);
  });
  ASSERT_NE(restored, maps_after_kill.end());
  EXPECT_GE(kept_in(msgs::ToOccupancyMap(*restored)), 0.97);
  EXPECT_EQ(restored->info().map_load_time().sec(), map_before_session.sec()) << "the session changed";
  // The saved map at the end has at least as many occupied cells, in the same frame to within a cell
  // (later scans refine the walls, and may clear some cells, as in any run; loop closure moves
  // the scans after the restart by its corrections).
  const grid::OccupancyMap after = grid::LoadMap(dir + "/map.yaml");
  EXPECT_GE(OccupiedCells(after).size(), occupied_before.size());
  EXPECT_GE(kept_in(after, 1), 0.8);

  // The pose goes on from where it was, moved by the odometry of the downtime: the first pose after
  // the restart is within 0.2 m of the last one before it composed with that odometry.
  const StampedPose& first_after = poses[poses_before];
  ASSERT_GT(first_after.stamp_s, last_before.stamp_s);
  ASSERT_FALSE(odometry.empty());
  const grid::Pose2 moved =
      grid::Between(Nearest(odometry, last_before.stamp_s).pose, Nearest(odometry, first_after.stamp_s).pose);
  const grid::Pose2 expected = grid::Compose(last_before.pose, moved);
  const double jump_m = std::hypot(first_after.pose.x_m - expected.x_m, first_after.pose.y_m - expected.y_m);
  std::printf(
      "restored map keeps %.3f of %zu occupied cells, final map %.3f (%.3f within a cell); pose jump %.3f m "
      "over %.1f s of data\n",
      kept_in(msgs::ToOccupancyMap(*restored)), occupied_before.size(), kept_in(after), kept_in(after, 1), jump_m,
      first_after.stamp_s - last_before.stamp_s);
  EXPECT_LT(jump_m, 0.2) << "before (" << last_before.pose.x_m << ", " << last_before.pose.y_m << ") after ("
                         << first_after.pose.x_m << ", " << first_after.pose.y_m << ") expected (" << expected.x_m
                         << ", " << expected.y_m << ")";
  std::system(("rm -rf '" + dir + "'").c_str());
}

// The same with fastslam on the simulated room (landmarks): the restarted filter resumes its
// particles and landmark EKFs.
TEST(RobotGraph, FastSlamKilledMidMappingResumesItsLandmarks) {
  const int domain = 219;
  const std::string dir = FreshDir();
  ChildProcess launch({BinPath("ddslam"), "launch", SourcePath("bringup/robot.yaml"), "--set", "slam.backend=fastslam",
                       "--set", "state_dir=" + dir, "--set", "dds.domain_id=" + std::to_string(domain)});
  const pid_t slam = PidIn(launch.WaitForLine("[slam] started (pid", seconds(20)));
  ASSERT_GT(slam, 0) << launch.output();
  ASSERT_NE(launch.WaitForLine("[map_server] [info] running on domain", seconds(20)), "") << launch.output();

  transport::Node node({transport::Vendor::kCycloneDds, static_cast<uint32_t>(domain), transport::Discovery::kLan});
  std::optional<ddslam_msgs::msg::dds_::LandmarkMap_> landmarks;
  std::map<double, ddslam_msgs::msg::dds_::LandmarkMap_> maps_before_kill;  // by stamp, s
  bool killed = false;
  size_t poses = 0;
  node.Subscribe<ddslam_msgs::msg::dds_::LandmarkMap_>("/landmark_map", QosProfile::kLatched,
                                                       [&](const auto& m, const auto&) {
                                                         landmarks = m;
                                                         if (!killed)
                                                           maps_before_kill[msgs::ToSeconds(m.header().stamp())] = m;
                                                       });
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>("/pose", QosProfile::kState,
                                                                       [&](const auto&, const auto&) { ++poses; });
  ChildProcess replay({BinPath("ddslam"), "replay", SourcePath("config/sim/room.yaml"), "--rate", "4", "--duration",
                       "80", "--quiet", "--set", "dds.domain_id=" + std::to_string(domain)});
  ASSERT_TRUE(
      node.SpinUntil([&] { return landmarks && landmarks->landmarks().size() >= 4 && poses > 300; }, seconds(60)))
      << launch.output() << replay.output();
  // A landmark map is published only once the checkpoint holding it is on disk.
  ASSERT_EQ(kill(slam, SIGKILL), 0);
  killed = true;
  const auto before = maps_before_kill.rbegin()->second;
  landmarks.reset();
  const std::string resumed =
      launch.WaitForLine("resumed the session of " + dir + "/checkpoint/fastslam.ckpt", seconds(20));
  ASSERT_NE(resumed, "") << launch.output();
  EXPECT_NE(resumed.find("odometry continues"), std::string::npos) << resumed;
  // The first landmark map of the restarted filter is the checkpoint's (published at once, with the
  // checkpoint's stamp). Where the test heard that checkpoint's map before the kill, the restored
  // one is it exactly. The checkpoint may also be the one written just before the kill, whose map
  // had not reached the test: a map period newer, after a resampling that may have made another
  // particle the best (0.16 and 0.36 m moves seen), so then every landmark is checked to be there.
  ASSERT_TRUE(node.SpinUntil([&] { return landmarks.has_value(); }, seconds(20))) << launch.output();
  const double restored_stamp_s = msgs::ToSeconds(landmarks->header().stamp());
  const auto heard = maps_before_kill.find(restored_stamp_s);
  ASSERT_GE(restored_stamp_s, msgs::ToSeconds(before.header().stamp()));
  const auto& reference = heard != maps_before_kill.end() ? heard->second : before;
  std::printf("restored the landmark map of %.3f s: %s\n", restored_stamp_s,
              heard != maps_before_kill.end() ? "heard before the kill, compared exactly"
                                              : "newer than the maps heard, compared by landmark");
  for (const auto& old : reference.landmarks()) {
    bool found = false;
    for (const auto& now : landmarks->landmarks()) {
      if (now.id() != old.id()) continue;
      found = true;
      if (heard == maps_before_kill.end()) continue;
      EXPECT_EQ(now.x_m(), old.x_m()) << "landmark " << old.id();
      EXPECT_EQ(now.y_m(), old.y_m()) << "landmark " << old.id();
      EXPECT_EQ(now.observation_count(), old.observation_count()) << "landmark " << old.id();
    }
    EXPECT_TRUE(found) << "landmark " << old.id() << " lost";
  }
  replay.Signal(SIGINT);
  replay.WaitForExit(seconds(20));
  launch.Signal(SIGINT);
  EXPECT_EQ(launch.WaitForExit(seconds(60)), 0) << launch.output();
  std::system(("rm -rf '" + dir + "'").c_str());
}

// The number N in the first "processed N scans" line of `output`, or -1.
long ScansProcessed(const std::string& output) {
  const std::string key = "processed ";
  const size_t at = output.find(key);
  return at == std::string::npos ? -1 : std::strtol(output.c_str() + at + key.size(), nullptr, 10);
}

// On the robot with nothing set but ROS_DOMAIN_ID (docs/robot.md), the CLI and the graph of
// robot.yaml see each other: a replay with no flags feeds it, `topic echo` with no flags prints its
// /pose. On another domain, the echo says which domain and discovery it looked on.
TEST(RobotGraph, TheCliReachesTheRobotGraphWithNoDiscoveryFlags) {
  const std::string dir = FreshDir();
  const std::map<std::string, std::string> on_robot{{"ROS_DOMAIN_ID", "42"}};
  ChildProcess launch({BinPath("ddslam"), "launch", SourcePath("bringup/robot.yaml"), "--set", "state_dir=" + dir},
                      on_robot);
  ASSERT_NE(launch.WaitForLine("[map_server] [info] running on domain 42", seconds(20)), "") << launch.output();
  ChildProcess replay(
      {BinPath("ddslam"), "replay", SourcePath("config/sim/room.yaml"), "--rate", "1", "--duration", "15", "--quiet"},
      on_robot);
  ChildProcess echo({BinPath("ddslam"), "topic", "echo", "/pose", "--once", "--wait-s", "30"}, on_robot);
  EXPECT_EQ(echo.WaitForExit(seconds(60)), 0) << echo.output();
  EXPECT_NE(echo.output().find("position:"), std::string::npos) << echo.output();
  EXPECT_EQ(echo.output().find("no other DDS participant"), std::string::npos) << echo.output();
  EXPECT_EQ(replay.WaitForExit(seconds(60)), 0) << replay.output();

  ChildProcess elsewhere({BinPath("ddslam"), "topic", "echo", "/pose", "--once", "--wait-s", "5"},
                         {{"ROS_DOMAIN_ID", "43"}});
  EXPECT_NE(elsewhere.WaitForExit(seconds(30)), 0) << elsewhere.output();
  EXPECT_NE(elsewhere.output().find("ddslam topic echo: no other DDS participant found in 3 s on domain 43 with "
                                    "discovery 'lan' (cyclonedds)"),
            std::string::npos)
      << elsewhere.output();

  launch.Signal(SIGINT);
  EXPECT_EQ(launch.WaitForExit(seconds(60)), 0) << launch.output();
  // 15 s of the room at 5 Hz: 75 scans sent, all of them processed.
  EXPECT_GE(ScansProcessed(launch.output()), 70) << launch.output();
  std::system(("rm -rf '" + dir + "'").c_str());
}

// Two robots' graphs (bringup/robot.yaml) on one domain, robot1 on Cyclone DDS and robot2 on Fast
// DDS, each fed by its own replay in its namespace: a stock reader of each vendor subscribed under
// the other vendor's robot hears poses in that robot's map frame only; `ddslam topic list` shows both.
TEST(RobotGraph, TwoNamespacedRobotsOnOneDomainAreHeardApartByStockReaders) {
  const std::string domain = "221";
  const std::string dir = FreshDir();
  std::vector<std::unique_ptr<ChildProcess>> graphs, replays;
  for (const auto& [robot, vendor, port] :
       {std::tuple{"robot1", "cyclonedds", "8771"}, std::tuple{"robot2", "fastdds", "8772"}}) {
    graphs.push_back(std::make_unique<ChildProcess>(std::vector<std::string>{
        BinPath("ddslam"), "launch", SourcePath("bringup/robot.yaml"), "--set", std::string("ns=") + robot, "--set",
        std::string("vendor=") + vendor, "--set", "state_dir=" + dir + "/" + robot, "--set", "dds.domain_id=" + domain,
        "--set", std::string("bridge.port=") + port}));
  }
  for (auto& graph : graphs) {
    ASSERT_NE(graph->WaitForLine("[map_server] [info] running on domain", seconds(20)), "") << graph->output();
  }
  ChildProcess hears_robot2({BinPath("ddslam_stock_reader"), "cyclonedds", domain, "5", "90", "/robot2/pose"});
  ChildProcess hears_robot1({BinPath("ddslam_stock_reader"), "fastdds", domain, "5", "90", "/robot1/pose"});
  for (const auto& [robot, vendor, data] : {std::tuple{"robot1", "cyclonedds", "config/sim/room.yaml"},
                                            std::tuple{"robot2", "fastdds", "config/sim/block.yaml"}}) {
    replays.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{BinPath("ddslam"), "replay", SourcePath(data), "--rate", "5", "--quiet", "--set",
                                 std::string("dds.vendor=") + vendor, "--set", "dds.domain_id=" + domain, "--set",
                                 std::string("dds.namespace=") + robot}));
  }
  EXPECT_EQ(hears_robot2.WaitForExit(seconds(120)), 0) << hears_robot2.output() << graphs[1]->output();
  EXPECT_EQ(hears_robot1.WaitForExit(seconds(120)), 0) << hears_robot1.output() << graphs[0]->output();
  EXPECT_NE(hears_robot2.output().find("received 5\nframe robot2/map\n"), std::string::npos) << hears_robot2.output();
  EXPECT_EQ(hears_robot2.output().find("frame robot1"), std::string::npos) << hears_robot2.output();
  EXPECT_NE(hears_robot1.output().find("received 5\nframe robot1/map\n"), std::string::npos) << hears_robot1.output();
  EXPECT_EQ(hears_robot1.output().find("frame robot2"), std::string::npos) << hears_robot1.output();
  // `ddslam topic list` (no namespace: it shows every one) sees both robots' topics, none at the root.
  ChildProcess list({BinPath("ddslam"), "topic", "list", "--wait-s", "2", "--set", "dds.domain_id=" + domain});
  ASSERT_EQ(list.WaitForExit(seconds(30)), 0) << list.output();
  for (const char* topic : {"/robot1/pose", "/robot2/pose", "/robot1/scan", "/robot2/scan", "/robot1/tf",
                            "/robot2/tf_static", "/robot2/map"}) {
    EXPECT_NE(list.output().find(std::string(topic) + " "), std::string::npos) << topic << "\n" << list.output();
  }
  EXPECT_EQ(list.output().find("\n/pose "), std::string::npos) << list.output();
  // A verb in a namespace takes a relative name in it: `pose` is robot2's.
  ChildProcess echo({BinPath("ddslam"), "topic", "echo", "pose", "--once", "--wait-s", "30", "--set",
                     "dds.domain_id=" + domain, "--set", "dds.namespace=robot2"});
  ASSERT_EQ(echo.WaitForExit(seconds(60)), 0) << echo.output();
  EXPECT_NE(echo.output().find("frame_id: robot2/map"), std::string::npos) << echo.output();
  for (auto& replay : replays) replay->Signal(SIGINT);
  for (auto& replay : replays) replay->WaitForExit(seconds(20));
  for (auto& graph : graphs) graph->Signal(SIGINT);
  for (auto& graph : graphs) EXPECT_EQ(graph->WaitForExit(seconds(60)), 0) << graph->output();
  std::system(("rm -rf '" + dir + "'").c_str());
}

// An unconfigured DDS program of either vendor (its stock configuration: no XML, no environment)
// on the robot receives /pose from robot.yaml's graph, run on either vendor.
class RobotGraphVendor : public ::testing::TestWithParam<std::string> {};

TEST_P(RobotGraphVendor, StockReadersOfBothVendorsReceivePoseWithNoConfiguration) {
  const int domain = 220;
  const std::string dir = FreshDir();
  ChildProcess launch({BinPath("ddslam"), "launch", SourcePath("bringup/robot.yaml"), "--set", "vendor=" + GetParam(),
                       "--set", "state_dir=" + dir, "--set", "dds.domain_id=" + std::to_string(domain)});
  ASSERT_NE(launch.WaitForLine("[map_server] [info] running on domain", seconds(20)), "") << launch.output();
  ChildProcess cyclone({BinPath("ddslam_stock_reader"), "cyclonedds", std::to_string(domain), "5", "60"});
  ChildProcess fastdds({BinPath("ddslam_stock_reader"), "fastdds", std::to_string(domain), "5", "60"});
  ChildProcess replay({BinPath("ddslam"), "replay", SourcePath("tests/data/carmen/intel.clf.gz"), "--rate", "20",
                       "--quiet", "--set", "dds.vendor=" + GetParam(), "--set",
                       "dds.domain_id=" + std::to_string(domain)});
  EXPECT_EQ(cyclone.WaitForExit(seconds(90)), 0) << cyclone.output() << launch.output();
  EXPECT_EQ(fastdds.WaitForExit(seconds(90)), 0) << fastdds.output() << launch.output();
  EXPECT_NE(cyclone.output().find("received 5"), std::string::npos) << cyclone.output();
  replay.Signal(SIGINT);
  replay.WaitForExit(seconds(20));
  launch.Signal(SIGINT);
  EXPECT_EQ(launch.WaitForExit(seconds(60)), 0) << launch.output();
  std::system(("rm -rf '" + dir + "'").c_str());
}

INSTANTIATE_TEST_SUITE_P(Vendors, RobotGraphVendor, ::testing::Values("cyclonedds", "fastdds"),
                         [](const auto& param_info) { return param_info.param; });

// The live graph keeps up: every scan a real-time replay sends is processed (none dropped for want
// of odometry, none skipped behind the matcher), for the Intel log (odometry once per scan, just
// after it) at 20x real time and for the simulated room at 40 Hz scans with 20 Hz odometry.
class RobotGraphLive : public ::testing::TestWithParam<std::string> {};

TEST_P(RobotGraphLive, ARealTimeReplayIsProcessedScanForScan) {
  const int domain = 231;
  const std::string dir = FreshDir();
  std::string dataset = SourcePath("tests/data/carmen/intel.clf.gz");
  std::vector<std::string> replay_args{"--rate", "20", "--duration", "600"};
  if (GetParam() == "sim40hz") {
    // The room with scans at 40 Hz and odometry at 20 Hz: half the scans fall between odometry samples.
    std::ifstream in(SourcePath("config/sim/room.yaml"));
    std::string world((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto set = [&](const std::string& from, const std::string& to) {
      const size_t at = world.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      world.replace(at, from.size(), to);
    };
    set("scan_rate_hz: 5.0", "scan_rate_hz: 40.0");
    set("duration_s: 150.0", "duration_s: 15.0");
    dataset = dir + "/world.yaml";
    std::ofstream(dataset) << world;
    replay_args = {"--rate", "1"};
  }
  ChildProcess launch({BinPath("ddslam"), "launch", SourcePath("bringup/robot.yaml"), "--set", "state_dir=" + dir,
                       "--set", "dds.domain_id=" + std::to_string(domain)});
  ASSERT_NE(launch.WaitForLine("[map_server] [info] running on domain", seconds(20)), "") << launch.output();
  transport::Node node({transport::Vendor::kCycloneDds, static_cast<uint32_t>(domain), transport::Discovery::kLan});
  std::optional<ddslam_msgs::msg::dds_::SlamStatus_> status;
  node.Subscribe<ddslam_msgs::msg::dds_::SlamStatus_>("/slam/status", QosProfile::kState,
                                                      [&](const auto& m, const auto&) { status = m; });
  std::vector<std::string> args{BinPath("ddslam"), "replay", dataset};
  args.insert(args.end(), replay_args.begin(), replay_args.end());
  for (const std::string& a : {std::string("--set"), "dds.domain_id=" + std::to_string(domain)}) {
    args.push_back(a);
  }
  ChildProcess replay(args);
  while (replay.WaitForExit(milliseconds(1)) < 0) node.SpinUntil([] { return false; }, milliseconds(100));
  const std::string sent_line = replay.output().substr(replay.output().find("sent /scan_raw "));
  const long sent = std::stol(sent_line.substr(15));
  ASSERT_GT(sent, 50) << replay.output();
  // The last scans' statuses follow the replay's exit.
  const auto events = [&] {
    return status ? status->processed_count() + status->skipped_count() + status->rejected_count() : 0u;
  };
  node.SpinUntil([&] { return events() >= static_cast<uint32_t>(sent); }, seconds(10));
  ASSERT_TRUE(status.has_value()) << launch.output();
  std::printf("%s live: %u of %ld scans processed, %u skipped, %u rejected\n", GetParam().c_str(),
              status->processed_count(), sent, status->skipped_count(), status->rejected_count());
  launch.Signal(SIGINT);
  EXPECT_EQ(launch.WaitForExit(seconds(60)), 0) << launch.output();
  EXPECT_GE(static_cast<double>(status->processed_count()), 0.99 * static_cast<double>(sent)) << launch.output();
  std::system(("rm -rf '" + dir + "'").c_str());
}

INSTANTIATE_TEST_SUITE_P(Datasets, RobotGraphLive, ::testing::Values("intel20x", "sim40hz"),
                         [](const auto& param_info) { return param_info.param; });

// A writer with a driver's own QoS (the transport's profiles are ddslam's, not the drivers').
template <typename Message>
class DriverWriter {
 public:
  DriverWriter(transport::Node& node, const std::string& topic, transport::EndpointQos qos)
      : writer_(node.participant().CreateWriter(
            {transport::DdsTopicName(topic), transport::DdsTypeName<Message>(), qos}, nullptr)) {}
  bool Write(const Message& m) {
    transport::SerializeCdr(m, buffer_);
    return writer_->Write(buffer_.data(), buffer_.size());
  }

 private:
  std::unique_ptr<transport::SampleWriter> writer_;
  std::vector<uint8_t> buffer_;
};

transport::EndpointQos DriverQos(transport::Reliability reliability, transport::Durability durability, int32_t depth) {
  transport::EndpointQos q;
  q.reliability = reliability;
  q.durability = durability;
  q.depth = depth;
  return q;
}

geometry_msgs::msg::dds_::TransformStamped_ StaticTransform(const std::string& parent, const std::string& child,
                                                            double x_m, double z_m) {
  geometry_msgs::msg::dds_::TransformStamped_ t;
  t.header().frame_id(parent);
  t.child_frame_id(child);
  t.transform().translation().x(x_m);
  t.transform().translation().z(z_m);
  t.transform().rotation().w(1.0);
  return t;
}

// The writers of `dds_topic` seen by discovery, by participant.
std::set<std::string> WriterParticipants(transport::Node& node, const std::string& dds_topic) {
  std::set<std::string> keys;
  for (const auto& e : node.participant().DiscoveredEndpoints()) {
    if (e.is_writer && e.dds_topic == dds_topic) keys.insert(e.participant_key);
  }
  return keys;
}

// bringup/turtlebot3.yaml against emulated TurtleBot3 drivers (the stock ROS 2 bringup's topics,
// types, QoS and frames): the LDS-01's /scan (best effort, 360 beams from 0 to 2 pi, zeros for no
// return, frame base_scan), turtlebot3_node's /odom (reliable, odom -> base_footprint) and
// /joint_states, robot_state_publisher's /tf_static chain base_footprint -> base_link -> base_scan.
// The graph (on one vendor, the drivers on the other) maps with them and publishes none of their topics.
class TurtleBot3Graph : public ::testing::TestWithParam<std::string> {};

TEST_P(TurtleBot3Graph, MapsFromTheStockDriversAndPublishesNoneOfTheirTopics) {
  const int domain = 221;
  const std::string graph_vendor = GetParam();
  const bool drivers_on_fast = graph_vendor == "cyclonedds";
  const std::string dir = FreshDir();
  ChildProcess launch({BinPath("ddslam"), "launch", SourcePath("bringup/turtlebot3.yaml"), "--set",
                       "vendor=" + graph_vendor, "--set", "state_dir=" + dir, "--set",
                       "dds.domain_id=" + std::to_string(domain)});
  ASSERT_NE(launch.WaitForLine("[map_server] [info] running on domain", seconds(20)), "") << launch.output();

  transport::Node node({drivers_on_fast ? transport::Vendor::kFastDds : transport::Vendor::kCycloneDds,
                        static_cast<uint32_t>(domain), transport::Discovery::kLan});
  using transport::Durability;
  using transport::Reliability;
  DriverWriter<sensor_msgs::msg::dds_::LaserScan_> scan(node, "/scan",
                                                        DriverQos(Reliability::kBestEffort, Durability::kVolatile, 5));
  DriverWriter<nav_msgs::msg::dds_::Odometry_> odom(node, "/odom",
                                                    DriverQos(Reliability::kReliable, Durability::kVolatile, 10));
  DriverWriter<sensor_msgs::msg::dds_::JointState_> joints(
      node, "/joint_states", DriverQos(Reliability::kReliable, Durability::kVolatile, 10));
  DriverWriter<tf2_msgs::msg::dds_::TFMessage_> tf_static(
      node, "/tf_static", DriverQos(Reliability::kReliable, Durability::kTransientLocal, 1));
  tf2_msgs::msg::dds_::TFMessage_ chain;
  chain.transforms().push_back(StaticTransform("base_footprint", "base_link", 0.0, 0.010));
  chain.transforms().push_back(StaticTransform("base_link", "base_scan", -0.032, 0.172));

  size_t poses = 0;
  std::set<std::string> tf_children;
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>("/pose", QosProfile::kState,
                                                                       [&](const auto&, const auto&) { ++poses; });
  node.Subscribe<tf2_msgs::msg::dds_::TFMessage_>("/tf", QosProfile::kState, [&](const auto& m, const auto&) {
    for (const auto& t : m.transforms()) tf_children.insert(t.child_frame_id());
  });

  // The robot stands in the synthetic room; its LDS-01 scan: 360 beams from 0, every tenth a 0.
  const tinyslam::Scan room =
      tinyslam::testing::Room().ScanFrom({3.0 - 0.032, 2.5, 0.0}, 360, 2 * M_PI * 359 / 360, 3.5);
  grid::LaserScan lds = room;
  lds.angle_min_rad = 0.0;
  lds.range_min_m = 0.12;
  std::rotate(lds.ranges_m.begin(), lds.ranges_m.begin() + 180, lds.ranges_m.end());  // -pi.. -> 0..
  for (size_t i = 0; i < lds.ranges_m.size(); i += 10) lds.ranges_m[i] = 0.0f;
  double stamp_s = 1.7e9;
  for (int tick = 0; tick < 600 && poses < 5; ++tick) {
    // The chain comes after the first scans (another topic, another node): the backend holds its
    // first scans for it (tinyslam.mount_wait_s) instead of inserting them with a wrong mount.
    if (tick == 3) {
      ASSERT_TRUE(tf_static.Write(chain));
    }
    stamp_s += 0.1;
    nav_msgs::msg::dds_::Odometry_ o = OdometryMessage({3.0, 2.5, 0.0}, stamp_s);
    o.child_frame_id("base_footprint");
    odom.Write(o);
    sensor_msgs::msg::dds_::JointState_ j;
    j.header().stamp(msgs::ToTime(stamp_s));
    j.name({"wheel_left_joint", "wheel_right_joint"});
    j.position({0.0, 0.0});
    joints.Write(j);
    lds.stamp_s = stamp_s + 0.05;
    scan.Write(msgs::ToLaserScanMsg(lds, "base_scan"));
    node.SpinUntil([&] { return poses >= 5; }, milliseconds(100));
  }
  EXPECT_GE(poses, 5u) << launch.output();
  const std::string mount = launch.WaitForLine("laser mount for frame 'base_scan'", seconds(10));
  EXPECT_NE(mount.find("[-0.032, 0, 0] from /tf_static"), std::string::npos) << launch.output();
  // ddslam writes none of the robot's topics: each has one writer, the emulated driver. Discovery
  // of lidar_ingest's writer by this participant may lag the data it already carried: waited for.
  node.SpinUntil([&] { return !WriterParticipants(node, "rt/ddslam/scan").empty(); }, seconds(10));
  EXPECT_EQ(WriterParticipants(node, "rt/scan").size(), 1u);
  EXPECT_EQ(WriterParticipants(node, "rt/odom").size(), 1u);
  EXPECT_EQ(WriterParticipants(node, "rt/tf_static").size(), 1u);
  EXPECT_EQ(WriterParticipants(node, "rt/joint_states").size(), 1u);
  EXPECT_EQ(WriterParticipants(node, "rt/ddslam/scan").size(), 1u);  // lidar_ingest's cleaned scan
  EXPECT_EQ(tf_children, (std::set<std::string>{"odom"})) << "ddslam's /tf must be map -> odom only";
  launch.Signal(SIGINT);
  EXPECT_EQ(launch.WaitForExit(seconds(60)), 0) << launch.output();
  std::system(("rm -rf '" + dir + "'").c_str());
}

INSTANTIATE_TEST_SUITE_P(Vendors, TurtleBot3Graph, ::testing::Values("cyclonedds", "fastdds"),
                         [](const auto& param_info) { return param_info.param; });

}  // namespace
}  // namespace ddslam::testing

namespace ddslam::testing {
namespace {

TEST(RobotCameraGraph, MarkersSeenByTheCameraAreMappedLiveAndTheDetectorSurvivesAKill) {
  // bringup/robot_camera.yaml as on a robot: the camera process reads a folder (the tutorial
  // photo, looping at 5 Hz, stamped by the system clock as a device's frames are), aruco finds its
  // six markers, fastslam maps them against live odometry (this test plays the base driver at
  // 20 Hz, standing still). The aruco process is SIGKILLed: the launcher restarts it and the
  // sightings go on.
  const int domain = 107;
  const std::string dir = FreshDir(), photos = FreshDir();
  for (const char* name : {"a.jpg", "b.jpg"}) {
    std::system(("cp '" + SourcePath("tests/data/aruco/singlemarkersoriginal.jpg") + "' '" + photos + "/" + name + "'")
                    .c_str());
  }
  ChildProcess launch({BinPath("ddslam"), "launch", SourcePath("bringup/robot_camera.yaml"), "--set",
                       "state_dir=" + dir, "--set", "dds.domain_id=" + std::to_string(domain), "--set",
                       "camera.source=folder:" + photos, "--set",
                       "camera.calibration=" + SourcePath("tests/data/aruco/tutorial_camera_params.yml"), "--set",
                       "aruco.marker_size_m=0.05", "--set", "camera.fps=5", "--set", "camera.loop=true"});
  const pid_t aruco = PidIn(launch.WaitForLine("[aruco] started (pid", seconds(20)));
  ASSERT_GT(aruco, 0) << launch.output();
  transport::Node node({transport::Vendor::kCycloneDds, static_cast<uint32_t>(domain), transport::Discovery::kLan});
  auto odom = node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>("/odom_raw", QosProfile::kSensor);
  std::optional<ddslam_msgs::msg::dds_::LandmarkMap_> map;
  size_t six_sightings = 0;
  node.Subscribe<ddslam_msgs::msg::dds_::LandmarkMap_>("/landmark_map", QosProfile::kLatched,
                                                       [&](const auto& m, const auto&) { map = m; });
  node.Subscribe<ddslam_msgs::msg::dds_::LandmarkObservationArray_>(
      "/landmarks", QosProfile::kSensor,
      [&](const auto& m, const auto&) { six_sightings += m.observations().size() == 6; });
  node.AddTimer(milliseconds(50), [&] {  // the base driver: standing still, stamped now
    odom->Publish(OdometryMessage({0, 0, 0}, WallSeconds()));
  });
  ASSERT_TRUE(node.SpinUntil([&] { return map && map->landmarks().size() == 6 && six_sightings >= 5; }, seconds(60)))
      << launch.output();
  std::set<int> ids;
  for (const auto& l : map->landmarks()) {
    ids.insert(l.id());
    EXPECT_GT(l.x_m(), 0.5);  // ahead of the robot: the photo's markers are 0.6-0.9 m from the camera
  }
  EXPECT_EQ(ids, (std::set<int>{23, 40, 62, 98, 124, 203}));
  ASSERT_EQ(kill(aruco, SIGKILL), 0);
  ASSERT_NE(launch.WaitForLine("[aruco] started (pid", seconds(20)), "") << launch.output();
  const size_t before = six_sightings;
  EXPECT_TRUE(node.SpinUntil([&] { return six_sightings >= before + 5; }, seconds(30))) << launch.output();
  launch.Signal(SIGINT);
  EXPECT_EQ(launch.WaitForExit(seconds(60)), 0) << launch.output();
  std::system(("rm -rf '" + dir + "' '" + photos + "'").c_str());
}

}  // namespace
}  // namespace ddslam::testing
