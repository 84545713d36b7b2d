// The fastslam process live (process_every_message false) over real DDS: this test plays the
// drivers, with odometry and sightings on their own topics arriving out of stamp order, and checks
// that the filter still takes them in stamp order (its /pose stamps never go back).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <tuple>

#include "child_process.hpp"
#include "ddslam_msgs.h"
#include "driver_messages.hpp"
#include "process_vendors.hpp"
#include "runtime/msg_conversions.hpp"
#include "transport/node.hpp"

namespace ddslam::testing {
namespace {

using namespace std::chrono;
using transport::QosProfile;

class FastSlamLive : public ::testing::TestWithParam<Vendors> {};

// The fastslam process on the case's vendor and domain with /odom, /landmarks and /pose lossless,
// and `sets` (key=value) on top.
std::vector<std::string> LosslessFastSlam(const Vendors& v, const std::vector<std::string>& sets) {
  std::vector<std::string> args{BinPath("fastslam"), "--config", SourcePath("config/fastslam.yaml")};
  for (const std::string& set : std::vector<std::string>{
           "dds.vendor=" + v.slam, "dds.domain_id=" + std::to_string(v.domain), "dds.topic_qos./odom=lossless",
           "dds.topic_qos./landmarks=lossless", "dds.topic_qos./pose=lossless"})
    args.insert(args.end(), {"--set", set});
  for (const std::string& set : sets) args.insert(args.end(), {"--set", set});
  return args;
}

// The drivers' side of LosslessFastSlam: the same topics lossless.
transport::TransportConfig LosslessDrivers(const Vendors& v) {
  transport::TransportConfig tc = TestTransport(v);
  tc.topic_qos = {
      {"/odom", QosProfile::kLossless}, {"/landmarks", QosProfile::kLossless}, {"/pose", QosProfile::kLossless}};
  return tc;
}

TEST_P(FastSlamLive, ASightingThatArrivesAfterLaterOdometryIsStillTakenInStampOrder) {
  // Odometry at 10, 12 and 14 s of data arrives at once; the sighting of 11 s comes 30 ms later
  // (another topic, another driver). A merge that judged "waited long enough" by data stamps let the
  // odometry of 12 s through before the sighting; by the wall clock (merge_wait_s) it waits.
  const Vendors v = GetParam();
  ChildProcess slam(LosslessFastSlam(v, {"fastslam.merge_wait_s=1.0"}));
  transport::Node node(LosslessDrivers(v));
  auto odom = node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>("/odom", QosProfile::kSensor);
  auto sightings =
      node.CreatePublisher<ddslam_msgs::msg::dds_::LandmarkObservationArray_>("/landmarks", QosProfile::kSensor);
  std::vector<double> pose_stamps;
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>(
      "/pose", QosProfile::kLossless,
      [&](const auto& m, const auto&) { pose_stamps.push_back(msgs::ToSeconds(m.header().stamp())); });
  // What the merge holds, as the status says it (a lossless driver counts it as received).
  uint32_t most_waiting = 0, last_waiting = 0;
  node.Subscribe<ddslam_msgs::msg::dds_::SlamStatus_>("/slam/status", QosProfile::kState,
                                                      [&](const auto& m, const auto&) {
                                                        most_waiting = std::max(most_waiting, m.waiting_count());
                                                        last_waiting = m.waiting_count();
                                                      });
  ASSERT_TRUE(node.SpinUntil([&] { return odom->MatchedCount() > 0 && sightings->MatchedCount() > 0; }, seconds(20)))
      << slam.output();

  for (double t : {10.0, 12.0, 14.0}) ASSERT_TRUE(odom->Publish(OdometryMessage({0.1 * t, 0.0, 0.0}, t)));
  node.SpinUntil([] { return false; }, milliseconds(30));  // the other driver's delay
  ddslam_msgs::msg::dds_::LandmarkObservationArray_ seen;
  seen.header().stamp(msgs::ToTime(11.0));
  seen.header().frame_id("base_link");
  ddslam_msgs::msg::dds_::LandmarkObservation_ o;
  o.marker_id(6);
  o.range_m(2.0);
  o.bearing_rad(0.3);
  seen.observations().push_back(o);
  ASSERT_TRUE(sightings->Publish(seen));
  // 14 s is released by the wall-clock wait (no sighting after it comes).
  const bool all = node.SpinUntil([&] { return pose_stamps.size() >= 4; }, seconds(30));
  // The status after the last release says the merge is empty (it follows the pose).
  const bool emptied = node.SpinUntil([&] { return last_waiting == 0; }, seconds(10));
  slam.Signal(SIGINT);
  EXPECT_EQ(slam.WaitForExit(seconds(30)), 0) << slam.output();
  ASSERT_TRUE(all) << pose_stamps.size() << " poses\n" << slam.output();
  EXPECT_EQ(pose_stamps[0], 10.0);
  EXPECT_EQ(pose_stamps[1], 11.0);  // the sighting, before the odometry of 12 s
  EXPECT_EQ(pose_stamps[2], 12.0);
  EXPECT_EQ(pose_stamps[3], 14.0);
  EXPECT_NE(slam.output().find("processed 3 odometry steps, 1 observation sets"), std::string::npos) << slam.output();
  // 12 s and 14 s waited a second in the merge after the sighting released 10 s and 11 s.
  EXPECT_GE(most_waiting, 2u);
  EXPECT_TRUE(emptied) << last_waiting << " still waiting";
}

TEST_P(FastSlamLive, AnOdometrySourceThatStartsOverIsFollowedWithoutAJump) {
  // A driver restarted: its stamps start again from 1 s and its pose from zero. The filter takes
  // the new stream (a step back beyond jump_back_s) and re-anchors its odometry: the pose goes on
  // from where it was instead of stopping for good or jumping to the new origin.
  Vendors v = GetParam();
  v.domain = v.domain == 213 ? 105 : 106;  // a domain of its own: ctest runs cases in parallel
  ChildProcess slam({BinPath("fastslam"), "--config", SourcePath("config/fastslam.yaml"), "--set",
                     "dds.vendor=" + v.slam, "--set", "dds.domain_id=" + std::to_string(v.domain), "--set",
                     "dds.topic_qos./odom=lossless", "--set", "dds.topic_qos./pose=lossless", "--set",
                     "fastslam.merge_wait_s=0.2"});
  transport::TransportConfig tc = TestTransport(v);
  tc.topic_qos = {{"/odom", QosProfile::kLossless}, {"/pose", QosProfile::kLossless}};
  transport::Node node(tc);
  auto odom = node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>("/odom", QosProfile::kSensor);
  std::vector<std::pair<double, double>> poses;  // stamp, x
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>(
      "/pose", QosProfile::kLossless, [&](const auto& m, const auto&) {
        poses.emplace_back(msgs::ToSeconds(m.header().stamp()), m.pose().pose().position().x());
      });
  ASSERT_TRUE(node.SpinUntil([&] { return odom->MatchedCount() > 0; }, seconds(20))) << slam.output();
  for (int k = 0; k <= 10; ++k)
    ASSERT_TRUE(odom->Publish(OdometryMessage({1.0 + 0.01 * k, 0.0, 0.0}, 100.0 + 0.1 * k)));
  for (int k = 0; k <= 10; ++k) ASSERT_TRUE(odom->Publish(OdometryMessage({0.01 * k, 0.0, 0.0}, 1.0 + 0.1 * k)));
  const bool all = node.SpinUntil([&] { return !poses.empty() && poses.back().first >= 2.0 - 1e-9; }, seconds(30));
  slam.Signal(SIGINT);
  EXPECT_EQ(slam.WaitForExit(seconds(30)), 0) << slam.output();
  ASSERT_TRUE(all) << poses.size() << " poses\n" << slam.output();
  EXPECT_NE(slam.output().find("the stream restarted"), std::string::npos) << slam.output();
  double before_x = 0;
  for (const auto& [stamp, x] : poses) {
    if (stamp >= 100.0) before_x = x;  // the last pose of the first timeline
  }
  // 0.1 m driven before, 0.1 m after: ~0.1 + 0.1 from the start, not 0.1 (a jump to the new origin).
  EXPECT_NEAR(poses.back().second, before_x + 0.1, 0.05) << "before " << before_x;
}

// Sightings of every landmark in `landmarks` (id, x, y) from `truth`, stamped `stamp_s`.
ddslam_msgs::msg::dds_::LandmarkObservationArray_ SightingsFrom(const grid::Pose2& truth,
                                                                const std::vector<std::array<double, 3>>& landmarks,
                                                                double stamp_s) {
  ddslam_msgs::msg::dds_::LandmarkObservationArray_ seen;
  seen.header().stamp(msgs::ToTime(stamp_s));
  seen.header().frame_id("base_link");
  for (const auto& [id, x, y] : landmarks) {
    ddslam_msgs::msg::dds_::LandmarkObservation_ o;
    o.marker_id(static_cast<int32_t>(id));
    o.range_m(std::hypot(x - truth.x_m, y - truth.y_m));
    o.bearing_rad(grid::WrapAngle(std::atan2(y - truth.y_m, x - truth.x_m) - truth.yaw_rad));
    seen.observations().push_back(o);
  }
  return seen;
}

TEST_P(FastSlamLive, LocalizesOnALandmarkFileFromNoPoseAndFollowsAnInitialPoseFromTheTopic) {
  // A robot standing still at (1, 0.5, 0.3) among four surveyed landmarks, localization with no
  // initial pose: no /pose until the sightings have placed the particles, then /pose there. rviz2's
  // "2D Pose Estimate" on /initialpose (a peer of the other vendor) after the robot was carried to
  // (-1, -1, 2): the particles are re-seeded there and /pose follows; one in the odom frame is refused.
  Vendors v = GetParam();
  v.domain = v.domain == 213 ? 114 : 115;  // a domain of its own
  const std::vector<std::array<double, 3>> landmarks{{1, 3, 0}, {2, 0, 3}, {3, -3, 0}, {4, 0, -3}};
  const std::string map = ::testing::TempDir() + "fastslam_live_landmarks_" + v.slam + ".csv";
  {
    std::ofstream out(map);
    out << "id,x_m,y_m\n";
    for (const auto& [id, x, y] : landmarks) out << id << "," << x << "," << y << "\n";
  }
  ChildProcess slam(LosslessFastSlam(
      v, {"fastslam.merge_wait_s=0.1", "fastslam.mode=localization", "fastslam.localization.landmark_map=" + map}));
  transport::Node node(LosslessDrivers(v));
  auto odom = node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>("/odom", QosProfile::kSensor);
  auto sightings =
      node.CreatePublisher<ddslam_msgs::msg::dds_::LandmarkObservationArray_>("/landmarks", QosProfile::kSensor);
  auto initial =
      node.CreatePublisher<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>("/initialpose", QosProfile::kState);
  std::vector<std::pair<double, grid::Pose2>> poses;
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>(
      "/pose", QosProfile::kLossless, [&](const auto& m, const auto&) {
        poses.emplace_back(msgs::ToSeconds(m.header().stamp()), msgs::ToPose2(m.pose().pose()));
      });
  std::string state;
  node.Subscribe<ddslam_msgs::msg::dds_::SlamStatus_>("/slam/status", QosProfile::kState,
                                                      [&](const auto& m, const auto&) { state = m.state(); });
  ASSERT_TRUE(node.SpinUntil(
      [&] { return odom->MatchedCount() > 0 && sightings->MatchedCount() > 0 && initial->MatchedCount() > 0; },
      seconds(20)))
      << slam.output();
  ASSERT_NE(slam.WaitForLine("localization mode: 4 landmarks of " + map, seconds(20)), "") << slam.output();

  // Odometry says the robot stands still; the first sightings place it.
  double t = 1.0;
  const grid::Pose2 first{1.0, 0.5, 0.3}, carried{-1.0, -1.0, 2.0};
  ASSERT_TRUE(odom->Publish(OdometryMessage({0, 0, 0}, t)));
  for (int k = 0; k < 10; ++k) {
    t += 0.1;
    ASSERT_TRUE(sightings->Publish(SightingsFrom(first, landmarks, t)));
    t += 0.1;
    ASSERT_TRUE(odom->Publish(OdometryMessage({0, 0, 0}, t)));
  }
  const double placed_at = t;
  const auto near = [&](const grid::Pose2& truth) {
    return !poses.empty() && poses.back().first >= t - 1e-9 &&
           std::hypot(poses.back().second.x_m - truth.x_m, poses.back().second.y_m - truth.y_m) < 0.2 &&
           std::abs(grid::WrapAngle(poses.back().second.yaw_rad - truth.yaw_rad)) < 0.1;
  };
  ASSERT_TRUE(node.SpinUntil([&] { return near(first) && state == "tracking"; }, seconds(30)))
      << poses.size() << " poses, state " << state << "\n"
      << slam.output();
  EXPECT_GT(poses.front().first, 1.0);  // none for the odometry before the first sighting

  // The robot is carried; the operator says where (and once in the wrong frame).
  geometry_msgs::msg::dds_::PoseWithCovarianceStamped_ estimate;
  estimate.header().frame_id("odom");
  estimate.pose().pose(msgs::ToPose(carried));
  estimate.pose().covariance()[0] = estimate.pose().covariance()[7] = 0.25;
  estimate.pose().covariance()[35] = 0.07;
  ASSERT_TRUE(initial->Publish(estimate));
  ASSERT_NE(slam.WaitForLine("dropped an initial pose: in frame 'odom'", seconds(20)), "") << slam.output();
  estimate.header().frame_id("map");
  ASSERT_TRUE(initial->Publish(estimate));
  ASSERT_NE(slam.WaitForLine("/initialpose: initial pose (-1, -1, 2)", seconds(20)), "") << slam.output();
  for (int k = 0; k < 10; ++k) {
    t += 0.1;
    ASSERT_TRUE(sightings->Publish(SightingsFrom(carried, landmarks, t)));
    t += 0.1;
    ASSERT_TRUE(odom->Publish(OdometryMessage({0, 0, 0}, t)));
  }
  const bool followed = node.SpinUntil([&] { return near(carried); }, seconds(30));
  slam.Signal(SIGINT);
  EXPECT_EQ(slam.WaitForExit(seconds(30)), 0) << slam.output();
  EXPECT_TRUE(followed) << poses.size() << " poses, the last at " << (poses.empty() ? 0.0 : poses.back().first)
                        << " (placed at " << placed_at << ")\n"
                        << slam.output();
  EXPECT_NE(slam.output().find("1 initial poses from /initialpose, 0 relocalisations; tracking at the end"),
            std::string::npos)
      << slam.output();
}

TEST(FastSlamLocalizationConfig, AMissingOrBadMapOrAnUnknownModeIsNamedBeforeAnyDdsEntity) {
  const auto run = [](const std::vector<std::string>& sets) {
    std::vector<std::string> args{BinPath("fastslam"), "--config", SourcePath("config/fastslam.yaml")};
    for (const std::string& set : sets) args.insert(args.end(), {"--set", set});
    auto process = std::make_unique<ChildProcess>(args);
    const int code = process->WaitForExit(seconds(20));
    return std::make_pair(code, process->output());
  };
  auto [code, out] = run({"fastslam.mode=localization"});
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("fastslam.localization.landmark_map: mode: localization needs the landmark map"),
            std::string::npos)
      << out;
  std::tie(code, out) = run({"fastslam.mode=relocate"});
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("fastslam.mode: expected one of mapping, localization, got 'relocate'"), std::string::npos) << out;
  std::tie(code, out) = run({"fastslam.mode=localization", "fastslam.localization.landmark_map=/nonexistent/l.csv"});
  EXPECT_EQ(code, 3);
  EXPECT_NE(out.find("fastslam.localization.landmark_map: /nonexistent/l.csv: cannot open"), std::string::npos) << out;
  const std::string bad = ::testing::TempDir() + "fastslam_bad_landmarks.csv";
  std::ofstream(bad) << "id,x_m,y_m\n1,2,3\n2,x,3\n";
  std::tie(code, out) = run({"fastslam.mode=localization", "fastslam.localization.landmark_map=" + bad});
  EXPECT_EQ(code, 3);
  EXPECT_NE(out.find(bad + ":3:"), std::string::npos) << out;
  std::tie(code, out) = run({"fastslam.localization.initial_pose=[1, 2]"});
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("fastslam.localization.initial_pose: expected [] (unknown) or three finite numbers"),
            std::string::npos)
      << out;
}

INSTANTIATE_TEST_SUITE_P(Vendors, FastSlamLive,
                         ::testing::Values(Vendors{"cyclonedds", "fastdds", 213},
                                           Vendors{"fastdds", "cyclonedds", 214}),
                         [](const auto& param_info) { return param_info.param.slam + "_" + param_info.param.test; });

}  // namespace
}  // namespace ddslam::testing
