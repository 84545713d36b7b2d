// The tinyslam process over real DDS: this test plays the robot's drivers (synthetic scans and
// drifting odometry of a known path) and checks the poses and the map that come back.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <optional>

#include "child_process.hpp"
#include "ddslam_msgs.h"
#include "driver_messages.hpp"
#include "grid/map_io.hpp"
#include "nav_msgs.h"
#include "process_vendors.hpp"
#include "runtime/msg_conversions.hpp"
#include "sensor_msgs.h"
#include "synthetic_world.hpp"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam::testing {
namespace {

using namespace std::chrono;
using transport::QosProfile;

class TinySlamProcess : public ::testing::TestWithParam<Vendors> {};

// The tinyslam process with lossless inputs and output, processing every scan (the paper's mode).
std::vector<std::string> LosslessTinySlam(const Vendors& v, const std::vector<std::string>& extra_sets = {}) {
  std::vector<std::string> args{BinPath("tinyslam"),
                                "--config",
                                SourcePath("config/tinyslam.yaml"),
                                "--set",
                                "dds.vendor=" + v.slam,
                                "--set",
                                "dds.domain_id=" + std::to_string(v.domain),
                                "--set",
                                "dds.topic_qos./scan=lossless",
                                "--set",
                                "dds.topic_qos./odom=lossless",
                                "--set",
                                "dds.topic_qos./pose=lossless",
                                "--set",
                                "tinyslam.process_every_scan=true",
                                "--set",
                                "tinyslam.map.initial_size_m=12"};
  for (const std::string& set : extra_sets) {
    args.push_back("--set");
    args.push_back(set);
  }
  return args;
}

TEST_P(TinySlamProcess, CorrectsDriftingOdometryAndPublishesTheMap) {
  const Vendors v = GetParam();
  // /map and /trajectory with every scan, the running /trajectory thinned to 8 poses.
  constexpr size_t kMaxPublishedPoses = 8;
  ChildProcess slam(LosslessTinySlam(v, {"tinyslam.map_publish_period_s=0", "tinyslam.trajectory_publish_max_poses=" +
                                                                                std::to_string(kMaxPublishedPoses)}));
  transport::TransportConfig tc = TestTransport(v);
  // /pose lossless too: every pose must arrive, however late this reader's side of the match completes.
  tc.topic_qos = {{"/scan", QosProfile::kLossless}, {"/odom", QosProfile::kLossless}, {"/pose", QosProfile::kLossless}};
  transport::Node node(tc);
  auto scans = node.CreatePublisher<sensor_msgs::msg::dds_::LaserScan_>("/scan", QosProfile::kSensor);
  auto odom = node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>("/odom", QosProfile::kSensor);
  std::vector<grid::Pose2> poses;
  std::vector<std::array<double, 36>> covariances;
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>(
      "/pose", QosProfile::kState, [&](const auto& m, const auto&) {
        poses.push_back(msgs::ToPose2(m.pose().pose()));
        covariances.push_back(m.pose().covariance());
      });
  nav_msgs::msg::dds_::OccupancyGrid_ map;
  bool have_map = false;
  node.Subscribe<nav_msgs::msg::dds_::OccupancyGrid_>("/map", QosProfile::kLatched, [&](const auto& m, const auto&) {
    map = m;
    have_map = true;
  });
  std::vector<nav_msgs::msg::dds_::Path_> paths;
  node.Subscribe<nav_msgs::msg::dds_::Path_>("/trajectory", QosProfile::kState,
                                             [&](const auto& m, const auto&) { paths.push_back(m); });
  ASSERT_TRUE(node.SpinUntil([&] { return scans->MatchedCount() > 0 && odom->MatchedCount() > 0; }, seconds(20)))
      << slam.output();

  // A 2.4 m arc through the room; odometry overestimates distance by 8 % and drifts 1 degree per step.
  const auto world = tinyslam::testing::Room();
  constexpr int kSteps = 40;
  grid::Pose2 truth{2.0, 1.5, 0.2}, reported = truth;
  for (int i = 0; i < kSteps; ++i) {
    const grid::Pose2 step{0.06, 0.0, 0.015};
    truth = grid::Compose(truth, step);
    reported = grid::Compose(reported, {step.x_m * 1.08, 0.0, step.yaw_rad + M_PI / 180});
    const double stamp = 10.0 + 0.1 * i;
    ASSERT_TRUE(odom->Publish(OdometryMessage(reported, stamp)));
    ASSERT_TRUE(scans->Publish(ScanMessage(world.ScanFrom(truth, 360, 2 * M_PI * 359 / 360, 12.0), stamp)));
  }
  if (!node.SpinUntil([&] { return static_cast<int>(poses.size()) >= kSteps; }, seconds(60))) {
    slam.Signal(SIGINT);
    slam.WaitForExit(seconds(10));
    FAIL() << poses.size() << " poses\n" << slam.output();
  }
  const double odom_error = std::hypot(reported.x_m - truth.x_m, reported.y_m - truth.y_m);
  const double slam_error = std::hypot(poses.back().x_m - truth.x_m, poses.back().y_m - truth.y_m);
  // The match is weighed against the odometry (tinyslam/odometry_fusion.hpp): a heading drift of
  // 17 degrees per metre pulls the pose by about 2 degrees until the learned odometry noise has
  // grown (matcher alone: 0.05 m, 1 degree).
  EXPECT_GT(odom_error, 0.2);
  EXPECT_LT(slam_error, 0.12) << "odometry error " << odom_error;
  EXPECT_LT(std::abs(grid::WrapAngle(poses.back().yaw_rad - truth.yaw_rad)), 3 * M_PI / 180);
  // /pose carries the fused match's covariance (x, y, yaw of the row-major 6 x 6): symmetric, positive
  // on the diagonal, a few centimetres and under a few degrees here, z / roll / pitch left 0.
  for (const auto& c : covariances) {
    EXPECT_GT(c[0], 0.0);
    EXPECT_GT(c[7], 0.0);
    EXPECT_GT(c[35], 0.0);
    EXPECT_LT(std::sqrt(c[0]), 0.05);
    EXPECT_LT(std::sqrt(c[35]), 3 * M_PI / 180);
    EXPECT_DOUBLE_EQ(c[1], c[6]);
    EXPECT_DOUBLE_EQ(c[5], c[30]);
    EXPECT_DOUBLE_EQ(c[11], c[31]);
    EXPECT_GT(c[0] * c[7], c[1] * c[1]);  // a positive determinant of the x / y block
    EXPECT_EQ(c[14], 0.0);
    EXPECT_EQ(c[21], 0.0);
  }
  // While running, /trajectory is thinned but ends at the newest pose.
  const double last_stamp_s = 10.0 + 0.1 * (kSteps - 1);
  const auto ends_at_last_scan = [&](const nav_msgs::msg::dds_::Path_& p) {
    return !p.poses().empty() && std::abs(msgs::ToSeconds(p.poses().back().header().stamp()) - last_stamp_s) < 1e-6;
  };
  ASSERT_TRUE(node.SpinUntil([&] { return !paths.empty() && ends_at_last_scan(paths.back()); }, seconds(20)))
      << paths.size() << " paths\n"
      << slam.output();
  for (const auto& p : paths) EXPECT_LE(p.poses().size(), kMaxPublishedPoses);
  const size_t running_paths = paths.size();

  slam.Signal(SIGINT);  // the final map and the whole trajectory are published at shutdown
  ASSERT_TRUE(node.SpinUntil([&] { return have_map && paths.size() > running_paths; }, seconds(20))) << slam.output();
  ASSERT_EQ(paths.back().poses().size(), static_cast<size_t>(kSteps));
  for (size_t i = 0; i < paths.back().poses().size(); ++i) {
    EXPECT_NEAR(msgs::ToSeconds(paths.back().poses()[i].header().stamp()), 10.0 + 0.1 * i, 1e-6);
    const grid::Pose2 p = msgs::ToPose2(paths.back().poses()[i].pose());
    EXPECT_NEAR(p.x_m, poses[i].x_m, 1e-5);
    EXPECT_NEAR(p.y_m, poses[i].y_m, 1e-5);
  }
  EXPECT_EQ(slam.WaitForExit(seconds(20)), 0) << slam.output();
  EXPECT_FLOAT_EQ(map.info().resolution(), 0.1f);
  EXPECT_EQ(map.data().size(), static_cast<size_t>(map.info().width()) * map.info().height());
  const auto occupied = std::count_if(map.data().begin(), map.data().end(), [](int8_t c) { return c > 65; });
  const auto free = std::count_if(map.data().begin(), map.data().end(), [](int8_t c) { return c >= 0 && c < 25; });
  EXPECT_GT(occupied, 75);  // the room's walls at 0.1 m cells
  EXPECT_GT(free, 1200);
  EXPECT_NE(slam.output().find("processed 40 scans"), std::string::npos) << slam.output();
}

INSTANTIATE_TEST_SUITE_P(Vendors, TinySlamProcess,
                         ::testing::Values(Vendors{"cyclonedds", "fastdds", 170}, Vendors{"fastdds", "cyclonedds", 171},
                                           Vendors{"cyclonedds", "cyclonedds", 172}),
                         [](const auto& param_info) {
                           return "slam_" + param_info.param.slam + "_drivers_" + param_info.param.test;
                         });

// Localization mode over real DDS: scans that come before the map wait for it; the map comes on /map
// (latched, as map_server serves it); the first scan is found by a search over the whole map; a
// robot carried elsewhere is found again at once from an /initialpose (rviz2's "2D Pose Estimate"),
// and initial poses in the wrong frame or not finite are refused, naming the topic.
class TinySlamLocalization : public ::testing::TestWithParam<Vendors> {};

// The room as a nav_msgs/OccupancyGrid at 0.05 m: its walls occupied (100), everything else free.
nav_msgs::msg::dds_::OccupancyGrid_ RoomMapMessage(const tinyslam::testing::SyntheticWorld& world) {
  grid::OccupancyMap map;
  map.resolution_m = 0.05;
  map.width = static_cast<int>(std::round(world.width_m() / map.resolution_m));
  map.height = static_cast<int>(std::round(world.height_m() / map.resolution_m));
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const double cx = (x + 0.5) * map.resolution_m, cy = (y + 0.5) * map.resolution_m;
      map.data.push_back(
          world.Occupied(static_cast<int>(cx / world.cell_m()), static_cast<int>(cy / world.cell_m())) ? 100 : 0);
    }
  }
  return msgs::ToOccupancyGridMsg(map, "map", 1.0, 1.0);
}

TEST_P(TinySlamLocalization, WaitsForTheMapFindsThePoseAndFollowsAnInitialPose) {
  const Vendors v = GetParam();
  ChildProcess slam(LosslessTinySlam(v, {"tinyslam.mode=localization", "tinyslam.map_publish_period_s=0"}));
  transport::TransportConfig tc = TestTransport(v);
  tc.topic_qos = {{"/scan", QosProfile::kLossless}, {"/odom", QosProfile::kLossless}, {"/pose", QosProfile::kLossless}};
  transport::Node node(tc);
  auto scans = node.CreatePublisher<sensor_msgs::msg::dds_::LaserScan_>("/scan", QosProfile::kSensor);
  auto odom = node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>("/odom", QosProfile::kSensor);
  auto initial =
      node.CreatePublisher<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>("/initialpose", QosProfile::kState);
  std::vector<grid::Pose2> poses;
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>(
      "/pose", QosProfile::kState,
      [&](const auto& m, const auto&) { poses.push_back(msgs::ToPose2(m.pose().pose())); });
  std::vector<std::string> states;  // of the processed scans
  node.Subscribe<ddslam_msgs::msg::dds_::SlamStatus_>("/slam/status", QosProfile::kState,
                                                      [&](const auto& m, const auto&) {
                                                        if (m.update_time_s() > 0) states.push_back(m.state());
                                                      });
  ASSERT_TRUE(node.SpinUntil(
      [&] { return scans->MatchedCount() > 0 && odom->MatchedCount() > 0 && initial->MatchedCount() > 0; },
      seconds(20)))
      << slam.output();

  const auto world = tinyslam::testing::Room();
  std::vector<grid::Pose2> truth;
  // Odometry in its own frame, which has nothing to do with the map's.
  grid::Pose2 at{2.0, 1.5, 0.2}, reported{5.0, -3.0, 1.0};
  double stamp = 10.0;
  const auto drive = [&](int steps, const grid::Pose2& step) {
    for (int i = 0; i < steps; ++i) {
      at = grid::Compose(at, step);
      reported = grid::Compose(reported, {step.x_m * 1.05, 0.0, step.yaw_rad + 0.5 * M_PI / 180});
      truth.push_back(at);
      stamp += 0.1;
      ASSERT_TRUE(odom->Publish(OdometryMessage(reported, stamp)));
      ASSERT_TRUE(scans->Publish(ScanMessage(world.ScanFrom(at, 360, 2 * M_PI * 359 / 360, 12.0), stamp)));
    }
  };
  const auto expect_near_truth = [&](size_t from) {
    ASSERT_EQ(poses.size(), truth.size());
    for (size_t i = from; i < poses.size(); ++i) {
      EXPECT_LT(std::hypot(poses[i].x_m - truth[i].x_m, poses[i].y_m - truth[i].y_m), 0.05) << "scan " << i;
      EXPECT_LT(std::abs(grid::WrapAngle(poses[i].yaw_rad - truth[i].yaw_rad)), 0.03) << "scan " << i;
    }
  };

  // Ten scans before any map: they are received and wait.
  drive(10, {0.06, 0.0, 0.015});
  ASSERT_TRUE(scans->WaitForAcknowledgments(seconds(10)));
  auto map = node.CreatePublisher<nav_msgs::msg::dds_::OccupancyGrid_>("/map", QosProfile::kLatched);
  ASSERT_TRUE(map->Publish(RoomMapMessage(world)));
  ASSERT_NE(slam.WaitForLine("localizing on /map: 160 x 120 cells at 0.05 m", seconds(20)), "") << slam.output();
  ASSERT_TRUE(node.SpinUntil([&] { return poses.size() >= 10; }, seconds(30))) << poses.size() << slam.output();
  drive(20, {0.06, 0.0, 0.015});
  ASSERT_TRUE(node.SpinUntil([&] { return poses.size() >= 30 && states.size() >= 30; }, seconds(30)))
      << poses.size() << slam.output();
  expect_near_truth(0);
  ASSERT_EQ(states.size(), 30u);
  EXPECT_EQ(states.front(), "relocalised");
  EXPECT_EQ(states.back(), "tracking");

  // Refused: an initial pose that is not finite, and one in the odometry frame (its warning is
  // rate-limited away: it must simply have no effect).
  geometry_msgs::msg::dds_::PoseWithCovarianceStamped_ pose_msg;
  pose_msg.header().frame_id("map");
  pose_msg.pose().pose(msgs::ToPose({1.0, 1.0, 0.0}));
  pose_msg.pose().pose().position().x(std::numeric_limits<double>::quiet_NaN());
  ASSERT_TRUE(initial->Publish(pose_msg));
  ASSERT_NE(slam.WaitForLine("/initialpose: dropped an initial pose: not finite", seconds(20)), "") << slam.output();
  pose_msg.header().frame_id("odom");
  pose_msg.pose().pose(msgs::ToPose({1.0, 1.0, 0.0}));
  ASSERT_TRUE(initial->Publish(pose_msg));
  pose_msg.header().frame_id("map");
  // The robot is carried to the other side of the room; odometry notices nothing. The operator's
  // estimate is 0.3 m and 0.1 rad off, with a covariance saying so.
  at = {6.0, 2.0, 2.5};
  pose_msg.pose().pose(msgs::ToPose({at.x_m + 0.3, at.y_m - 0.2, at.yaw_rad + 0.1}));
  pose_msg.pose().covariance()[0] = pose_msg.pose().covariance()[7] = 0.1;
  pose_msg.pose().covariance()[35] = 0.05;
  ASSERT_TRUE(initial->Publish(pose_msg));
  ASSERT_NE(slam.WaitForLine("searched around at the next scan", seconds(20)), "") << slam.output();
  truth.push_back(at);
  stamp += 0.1;
  ASSERT_TRUE(odom->Publish(OdometryMessage(reported, stamp)));
  ASSERT_TRUE(scans->Publish(ScanMessage(world.ScanFrom(at, 360, 2 * M_PI * 359 / 360, 12.0), stamp)));
  drive(10, {0.05, 0.0, 0.02});
  ASSERT_TRUE(node.SpinUntil([&] { return poses.size() >= 41 && states.size() >= 41; }, seconds(30)))
      << poses.size() << slam.output();
  // Found at the first scan after the estimate: no scan went without a pose.
  expect_near_truth(0);
  ASSERT_EQ(states.size(), 41u);
  EXPECT_EQ(states[30], "relocalised");
  EXPECT_EQ(states.back(), "tracking");
  EXPECT_EQ(std::count(states.begin(), states.end(), "lost"), 0);

  slam.Signal(SIGINT);
  EXPECT_EQ(slam.WaitForExit(seconds(20)), 0) << slam.output();
  EXPECT_EQ(slam.output().find("initial pose (1, 1, 0)"), std::string::npos) << slam.output();
  EXPECT_NE(slam.output().find("localization: 2 relocalisations, 0 times lost"), std::string::npos) << slam.output();
}

// Maps it cannot use are refused with a warning naming the topic, and the process keeps waiting; at
// the end the waiting scans are counted rejected, not lost silently. (A suite of its own: each
// suite's cases share their domains, and ctest runs cases in parallel.)
class TinySlamLocalizationRefusal : public ::testing::TestWithParam<Vendors> {};

TEST_P(TinySlamLocalizationRefusal, RefusesMapsInAnotherFrameOrTooLargeAndCountsTheScansThatWaited) {
  const Vendors v = GetParam();
  ChildProcess slam(LosslessTinySlam(v, {"tinyslam.mode=localization", "tinyslam.localization.max_map_cells=10000"}));
  transport::TransportConfig tc = TestTransport(v);
  tc.topic_qos = {{"/scan", QosProfile::kLossless}, {"/odom", QosProfile::kLossless}};
  transport::Node node(tc);
  auto scans = node.CreatePublisher<sensor_msgs::msg::dds_::LaserScan_>("/scan", QosProfile::kSensor);
  auto odom = node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>("/odom", QosProfile::kSensor);
  auto map = node.CreatePublisher<nav_msgs::msg::dds_::OccupancyGrid_>("/map", QosProfile::kLatched);
  std::optional<ddslam_msgs::msg::dds_::SlamStatus_> status;
  node.Subscribe<ddslam_msgs::msg::dds_::SlamStatus_>("/slam/status", QosProfile::kState,
                                                      [&](const auto& m, const auto&) { status = m; });
  ASSERT_TRUE(node.SpinUntil(
      [&] { return scans->MatchedCount() > 0 && odom->MatchedCount() > 0 && map->MatchedCount() > 0; }, seconds(20)))
      << slam.output();
  const auto world = tinyslam::testing::Room();
  for (int i = 0; i < 5; ++i) {
    const grid::Pose2 at{2.0 + 0.05 * i, 1.5, 0.2};
    ASSERT_TRUE(odom->Publish(OdometryMessage(at, 10.0 + 0.1 * i)));
    ASSERT_TRUE(scans->Publish(ScanMessage(world.ScanFrom(at, 360, 2 * M_PI * 359 / 360, 12.0), 10.0 + 0.1 * i)));
  }
  ASSERT_TRUE(scans->WaitForAcknowledgments(seconds(10)));
  ASSERT_TRUE(odom->WaitForAcknowledgments(seconds(10)));
  // The status says the scans arrived and wait (what a lossless driver counts before it stops the backend).
  ASSERT_TRUE(node.SpinUntil([&] { return status && status->waiting_count() == 5; }, seconds(10)))
      << (status ? status->waiting_count() : 0) << slam.output();
  EXPECT_EQ(status->processed_count() + status->rejected_count(), 0u);
  nav_msgs::msg::dds_::OccupancyGrid_ room = RoomMapMessage(world);  // 160 x 120 = 19 200 cells
  room.header().frame_id("odom");
  ASSERT_TRUE(map->Publish(room));
  ASSERT_NE(slam.WaitForLine("/map: dropped a map: it is in frame 'odom' (tinyslam.map_frame is 'map')", seconds(20)),
            "")
      << slam.output();
  room.header().frame_id("map");
  ASSERT_TRUE(map->Publish(room));
  ASSERT_NE(slam.WaitForLine("/map: dropped a map: 160 x 120 cells is more than tinyslam.localization.max_map_cells "
                             "(10000)",
                             seconds(20)),
            "")
      << slam.output();
  slam.Signal(SIGINT);
  EXPECT_EQ(slam.WaitForExit(seconds(20)), 0) << slam.output();
  EXPECT_NE(slam.output().find("5 scans not used: no map came on /map"), std::string::npos) << slam.output();
  EXPECT_EQ(slam.output().find("localizing on"), std::string::npos) << slam.output();
  ASSERT_TRUE(node.SpinUntil([&] { return status && status->rejected_count() == 5; }, seconds(10)))
      << (status ? status->rejected_count() : 0);
  EXPECT_EQ(status->processed_count(), 0u);
  EXPECT_EQ(status->waiting_count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Vendors, TinySlamLocalization,
                         ::testing::Values(Vendors{"cyclonedds", "fastdds", 131},
                                           Vendors{"fastdds", "cyclonedds", 132}),
                         [](const auto& param_info) { return param_info.param.slam + "_" + param_info.param.test; });
INSTANTIATE_TEST_SUITE_P(Vendors, TinySlamLocalizationRefusal,
                         ::testing::Values(Vendors{"cyclonedds", "fastdds", 136},
                                           Vendors{"fastdds", "cyclonedds", 139}),
                         [](const auto& param_info) { return param_info.param.slam + "_" + param_info.param.test; });

// Resuming from a checkpoint that is not there (a new session asked for it) or is damaged is an error
// naming the key and the file (exit 3), before any DDS entity exists; a respawn with no checkpoint
// yet starts a new session.
TEST(TinySlamResume, AMissingOrDamagedCheckpointIsAnErrorNamingTheFile) {
  std::string dir = ::testing::TempDir() + "ddslam_resume_XXXXXX";
  ASSERT_NE(mkdtemp(dir.data()), nullptr);
  const auto run = [&](const std::vector<std::string>& sets) {
    std::vector<std::string> args{BinPath("tinyslam"), "--config", SourcePath("config/tinyslam.yaml"), "--set",
                                  "dds.domain_id=222"};
    for (const auto& s : sets) {
      args.push_back("--set");
      args.push_back(s);
    }
    return std::make_unique<ChildProcess>(args);
  };
  auto missing = run({"tinyslam.resume.from=" + dir});
  EXPECT_EQ(missing->WaitForExit(seconds(20)), 3) << missing->output();
  EXPECT_NE(missing->output().find("tinyslam.resume.from: no checkpoint at " + dir + "/tinyslam.ckpt"),
            std::string::npos)
      << missing->output();
  std::ofstream(dir + "/tinyslam.ckpt") << "DDSLAMCK but not really";
  auto damaged = run({"tinyslam.resume.from=" + dir});
  EXPECT_EQ(damaged->WaitForExit(seconds(20)), 3) << damaged->output();
  EXPECT_NE(damaged->output().find("tinyslam.resume.from: " + dir + "/tinyslam.ckpt:"), std::string::npos)
      << damaged->output();
  std::system(("rm -f '" + dir + "/tinyslam.ckpt'").c_str());
  auto respawn = run({"tinyslam.resume.from=" + dir, "tinyslam.resume.mode=respawn"});
  EXPECT_NE(respawn->WaitForLine("yet: starting a new session", seconds(20)), "") << respawn->output();
  respawn->Signal(SIGINT);
  EXPECT_EQ(respawn->WaitForExit(seconds(20)), 0) << respawn->output();
  std::system(("rm -rf '" + dir + "'").c_str());
}

TEST(TinySlamMount, TheLaserMountComesFromTfStatic) {
  // The laser sits 0.25 m ahead of base_link; scans are taken from there, odometry reports
  // base_link. With the mount from /tf_static the poses are base_link's, not the laser's.
  ChildProcess slam({BinPath("tinyslam"), "--config", SourcePath("config/tinyslam.yaml"), "--set", "dds.domain_id=173",
                     "--set", "dds.topic_qos./scan=lossless", "--set", "dds.topic_qos./odom=lossless", "--set",
                     "dds.topic_qos./pose=lossless", "--set", "tinyslam.process_every_scan=true", "--set",
                     "tinyslam.map.initial_size_m=12"});
  transport::TransportConfig tc{transport::Vendor::kCycloneDds, 173, transport::Discovery::kLocalhost};
  tc.topic_qos = {{"/scan", QosProfile::kLossless}, {"/odom", QosProfile::kLossless}, {"/pose", QosProfile::kLossless}};
  transport::Node node(tc);
  auto tf_static = node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>("/tf_static", QosProfile::kLatched);
  auto scans = node.CreatePublisher<sensor_msgs::msg::dds_::LaserScan_>("/scan", QosProfile::kSensor);
  auto odom = node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>("/odom", QosProfile::kSensor);
  std::vector<grid::Pose2> poses;
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>(
      "/pose", QosProfile::kState,
      [&](const auto& m, const auto&) { poses.push_back(msgs::ToPose2(m.pose().pose())); });
  std::optional<nav_msgs::msg::dds_::OccupancyGrid_> map;
  node.Subscribe<nav_msgs::msg::dds_::OccupancyGrid_>("/map", QosProfile::kLatched,
                                                      [&](const auto& m, const auto&) { map = m; });
  ASSERT_TRUE(node.SpinUntil(
      [&] { return tf_static->MatchedCount() > 0 && scans->MatchedCount() > 0 && odom->MatchedCount() > 0; },
      seconds(20)))
      << slam.output();
  const grid::Pose2 mount{0.25, 0.0, 0.0};
  geometry_msgs::msg::dds_::TransformStamped_ t;
  t.header().frame_id("base_link");
  t.child_frame_id("laser");
  t.transform().translation().x(mount.x_m);
  t.transform().rotation(msgs::QuaternionOfYaw(0.0));
  tf2_msgs::msg::dds_::TFMessage_ tf;
  tf.transforms().push_back(t);
  ASSERT_TRUE(tf_static->Publish(tf));
  ASSERT_TRUE(tf_static->WaitForAcknowledgments(milliseconds(20000)));

  const auto world = tinyslam::testing::Room();
  grid::Pose2 robot{3.0, 2.5, 0.3};
  constexpr int kSteps = 10;
  for (int i = 0; i < kSteps; ++i) {
    robot = grid::Compose(robot, {0.05, 0.0, 0.02});
    ASSERT_TRUE(odom->Publish(OdometryMessage(robot, 10.0 + 0.1 * i)));
    ASSERT_TRUE(scans->Publish(
        ScanMessage(world.ScanFrom(grid::Compose(robot, mount), 360, 2 * M_PI * 359 / 360, 12.0), 10.0 + 0.1 * i)));
  }
  ASSERT_TRUE(node.SpinUntil([&] { return static_cast<int>(poses.size()) >= kSteps; }, seconds(60))) << slam.output();
  EXPECT_NEAR(poses.back().x_m, robot.x_m, 0.05) << slam.output();
  EXPECT_NEAR(poses.back().y_m, robot.y_m, 0.05);
  // Poses alone cannot tell a wrong mount (a consistent error shifts map and poses together); the
  // map can: its walls must be where the world's are (odometry here is in the world frame). Read
  // from the laser's position as if it were base_link's, every wall would sit 0.25 m off.
  ASSERT_TRUE(node.SpinUntil([&] { return map.has_value(); }, seconds(30))) << slam.output();
  size_t occupied = 0, on_walls = 0;
  const double cell = world.cell_m();
  for (uint32_t y = 0; y < map->info().height(); ++y) {
    for (uint32_t x = 0; x < map->info().width(); ++x) {
      if (map->data()[y * map->info().width() + x] < 65) continue;
      ++occupied;
      const double wx = map->info().origin().position().x() + (x + 0.5) * map->info().resolution();
      const double wy = map->info().origin().position().y() + (y + 0.5) * map->info().resolution();
      bool near = false;  // within one world cell of a wall cell
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          near = near || world.Occupied(static_cast<int>(std::floor(wx / cell)) + dx,
                                        static_cast<int>(std::floor(wy / cell)) + dy);
        }
      }
      on_walls += near;
    }
  }
  ASSERT_GT(occupied, 50u);
  EXPECT_GT(static_cast<double>(on_walls) / static_cast<double>(occupied), 0.9) << on_walls << " of " << occupied;
  EXPECT_NE(slam.WaitForLine("laser mount for frame 'laser': [0.25, 0, 0] from /tf_static", seconds(10)), "")
      << slam.output();
  slam.Signal(SIGINT);
  EXPECT_EQ(slam.WaitForExit(seconds(20)), 0) << slam.output();
}

class TinySlamLive : public ::testing::TestWithParam<Vendors> {};

TEST_P(TinySlamLive, OdometryAfterEachScanAndOneBadStampFromAForeignPeerLoseNoGoodScan) {
  // Live pairing (process_every_scan false), odometry once per scan, published just after it, 2 s of
  // data apart (the Intel log's spacing): each scan waits for its odometry by the wall clock. Then a
  // foreign peer's scan stamped 1000 s ahead and one stamped 0: both are outliers (the one in the past
  // is not a restart, since the stream does not go on from there); the good scans after them are all
  // processed.
  const Vendors v = GetParam();
  ChildProcess slam({BinPath("tinyslam"), "--config", SourcePath("config/tinyslam.yaml"), "--set",
                     "dds.vendor=" + v.slam, "--set", "dds.domain_id=" + std::to_string(v.domain), "--set",
                     "dds.topic_qos./scan=lossless", "--set", "dds.topic_qos./odom=lossless", "--set",
                     "dds.topic_qos./pose=lossless", "--set", "tinyslam.map.initial_size_m=12"});
  transport::TransportConfig tc = TestTransport(v);
  tc.topic_qos = {{"/scan", QosProfile::kLossless}, {"/odom", QosProfile::kLossless}, {"/pose", QosProfile::kLossless}};
  transport::Node node(tc);
  auto scans = node.CreatePublisher<sensor_msgs::msg::dds_::LaserScan_>("/scan", QosProfile::kSensor);
  auto odom = node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>("/odom", QosProfile::kSensor);
  std::vector<double> pose_stamps;
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>(
      "/pose", QosProfile::kLossless,
      [&](const auto& m, const auto&) { pose_stamps.push_back(msgs::ToSeconds(m.header().stamp())); });
  ASSERT_TRUE(node.SpinUntil([&] { return scans->MatchedCount() > 0 && odom->MatchedCount() > 0; }, seconds(20)))
      << slam.output();

  const auto world = tinyslam::testing::Room();
  grid::Pose2 robot{3.0, 2.5, 0.3};
  ASSERT_TRUE(odom->Publish(OdometryMessage(robot, 8.0)));
  const auto drive = [&](int from, int to) {
    for (int i = from; i < to; ++i) {
      robot = grid::Compose(robot, {0.05, 0.0, 0.02});
      const double stamp = 10.0 + 2.0 * i;
      ASSERT_TRUE(scans->Publish(ScanMessage(world.ScanFrom(robot, 360, 2 * M_PI * 359 / 360, 12.0), stamp)));
      node.SpinUntil([] { return false; }, milliseconds(30));  // a driver's pace: the odometry comes after
      ASSERT_TRUE(odom->Publish(OdometryMessage(robot, stamp)));
    }
  };
  drive(0, 10);
  ASSERT_TRUE(node.SpinUntil([&] { return pose_stamps.size() >= 10; }, seconds(30))) << pose_stamps.size() << " poses\n"
                                                                                     << slam.output();
  const auto hostile = world.ScanFrom(robot, 360, 2 * M_PI * 359 / 360, 12.0);
  ASSERT_TRUE(scans->Publish(ScanMessage(hostile, 10.0 + 2.0 * 9 + 1000.0)));
  ASSERT_TRUE(scans->Publish(ScanMessage(hostile, 0.0)));
  drive(10, 20);
  const bool all = node.SpinUntil([&] { return pose_stamps.size() >= 20; }, seconds(30));
  slam.Signal(SIGINT);
  EXPECT_EQ(slam.WaitForExit(seconds(20)), 0) << slam.output();
  ASSERT_TRUE(all) << pose_stamps.size() << " poses\n" << slam.output();
  for (int i = 0; i < 20; ++i) EXPECT_DOUBLE_EQ(pose_stamps[static_cast<size_t>(i)], 10.0 + 2.0 * i) << i;
  EXPECT_NE(slam.output().find("processed 20 scans, skipped 0, rejected 2"), std::string::npos) << slam.output();
  EXPECT_NE(slam.output().find("ahead of the scans and the odometry: an outlier"), std::string::npos) << slam.output();
  // The scan stamped 0 is an outlier too (its warning within the 5 s rate limit of the first), not a
  // restart of the scan stream.
  EXPECT_EQ(slam.output().find("went back"), std::string::npos) << slam.output();
}

// A foreign peer sends well-formed messages with hostile values on both inputs, between good ones:
// every hostile message is dropped and counted, and every good scan around them is processed.
class TinySlamHostile : public ::testing::TestWithParam<Vendors> {};

TEST_P(TinySlamHostile, HostileScansAndOdometryAreDroppedAndCountedAndTheGoodOnesAroundThemProcessed) {
  const Vendors v = GetParam();
  ChildProcess slam(LosslessTinySlam(v));
  transport::TransportConfig tc = TestTransport(v);
  tc.topic_qos = {{"/scan", QosProfile::kLossless}, {"/odom", QosProfile::kLossless}, {"/pose", QosProfile::kLossless}};
  transport::Node node(tc);
  auto scans = node.CreatePublisher<sensor_msgs::msg::dds_::LaserScan_>("/scan", QosProfile::kSensor);
  auto odom = node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>("/odom", QosProfile::kSensor);
  size_t poses = 0;
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>("/pose", QosProfile::kLossless,
                                                                       [&](const auto&, const auto&) { ++poses; });
  ASSERT_TRUE(node.SpinUntil([&] { return scans->MatchedCount() > 0 && odom->MatchedCount() > 0; }, seconds(20)))
      << slam.output();

  const auto world = tinyslam::testing::Room();
  using Scan = sensor_msgs::msg::dds_::LaserScan_;
  using Odom = nav_msgs::msg::dds_::Odometry_;
  const std::vector<std::function<void(Scan&)>> hostile_scans = {
      [](Scan& m) { m.angle_increment(0.0f); },
      [](Scan& m) { m.angle_increment(std::numeric_limits<float>::quiet_NaN()); },
      [](Scan& m) { m.angle_min(std::numeric_limits<float>::infinity()); },
      [](Scan& m) {  // angle_min > angle_max
        const float a = m.angle_min();
        m.angle_min(m.angle_max());
        m.angle_max(a);
      },
      [](Scan& m) { m.intensities(std::vector<float>(m.ranges().size() + 7, 1.0f)); },
      [](Scan& m) {  // 200 000 beams
        m.ranges(std::vector<float>(200000, 1.0f));
        m.angle_increment(static_cast<float>((m.angle_max() - m.angle_min()) / 199999.0));
      },
      [](Scan& m) { m.header().frame_id(""); },
      [](Scan& m) { m.header().frame_id(std::string(64 * 1024, 'x')); },
      [](Scan& m) { m.range_max(std::numeric_limits<float>::quiet_NaN()); },
  };
  const std::vector<std::function<void(Odom&)>> hostile_odometry = {
      [](Odom& m) { m.pose().pose().orientation({}); },  // zero quaternion
      [](Odom& m) { m.pose().pose().orientation().w(2.0); },
      [](Odom& m) { m.pose().pose().position().x(std::numeric_limits<double>::quiet_NaN()); },
      [](Odom& m) { m.pose().covariance()[7] = std::numeric_limits<double>::quiet_NaN(); },
      [](Odom& m) { m.twist().twist().angular().z(std::numeric_limits<double>::infinity()); },
      [](Odom& m) { m.header().frame_id(""); },
      [](Odom& m) { m.child_frame_id(std::string(64 * 1024, 'y')); },
  };
  const int steps = static_cast<int>(std::max(hostile_scans.size(), hostile_odometry.size())) + 4;
  grid::Pose2 robot{3.0, 2.5, 0.3};
  for (int i = 0; i < steps; ++i) {
    robot = grid::Compose(robot, {0.05, 0.0, 0.02});
    const double stamp = 10.0 + 0.1 * i;
    ASSERT_TRUE(odom->Publish(OdometryMessage(robot, stamp)));
    if (static_cast<size_t>(i) < hostile_odometry.size()) {
      Odom bad = OdometryMessage(robot, stamp + 0.05);
      hostile_odometry[static_cast<size_t>(i)](bad);
      ASSERT_TRUE(odom->Publish(bad));
    }
    const Scan good = ScanMessage(world.ScanFrom(robot, 360, 2 * M_PI * 359 / 360, 12.0), stamp);
    ASSERT_TRUE(scans->Publish(good));
    if (static_cast<size_t>(i) < hostile_scans.size()) {
      Scan bad = good;
      bad.header().stamp(msgs::ToTime(stamp + 0.05));
      hostile_scans[static_cast<size_t>(i)](bad);
      ASSERT_TRUE(scans->Publish(bad));
    }
  }
  ASSERT_TRUE(odom->Publish(OdometryMessage(robot, 10.0 + 0.1 * steps)));  // pairs the last scan
  const bool all = node.SpinUntil([&] { return poses >= static_cast<size_t>(steps); }, seconds(60));
  slam.Signal(SIGINT);
  EXPECT_EQ(slam.WaitForExit(seconds(20)), 0) << slam.output();
  ASSERT_TRUE(all) << poses << " poses of " << steps << "\n" << slam.output();
  const size_t rejected = hostile_scans.size() + hostile_odometry.size();
  EXPECT_NE(slam.output().find("processed " + std::to_string(steps) + " scans, skipped 0, rejected " +
                               std::to_string(rejected)),
            std::string::npos)
      << slam.output();
  // The warnings are rate-limited (one per 5 s for both inputs): the first of either kind is logged.
  const bool scan_warning =
      slam.output().find("/scan: dropped a scan: angle_min/angle_max/angle_increment must be finite") !=
      std::string::npos;
  const bool odometry_warning =
      slam.output().find("/odom: dropped an odometry message: orientation is not a unit quaternion") !=
      std::string::npos;
  EXPECT_TRUE(scan_warning || odometry_warning) << slam.output();
}

INSTANTIATE_TEST_SUITE_P(Vendors, TinySlamHostile,
                         ::testing::Values(Vendors{"cyclonedds", "fastdds", 127},
                                           Vendors{"fastdds", "cyclonedds", 128}),
                         [](const auto& param_info) { return param_info.param.slam + "_" + param_info.param.test; });

INSTANTIATE_TEST_SUITE_P(Vendors, TinySlamLive,
                         ::testing::Values(Vendors{"cyclonedds", "fastdds", 206},
                                           Vendors{"fastdds", "cyclonedds", 207}),
                         [](const auto& param_info) { return param_info.param.slam + "_" + param_info.param.test; });

}  // namespace
}  // namespace ddslam::testing
