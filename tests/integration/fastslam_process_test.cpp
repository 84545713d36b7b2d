// The fastslam process live (process_every_message false) over real DDS: this test plays the
// drivers, with odometry and sightings on their own topics arriving out of stamp order, and checks
// that the filter still takes them in stamp order (its /pose stamps never go back).
#include <gtest/gtest.h>

#include <algorithm>

#include "child_process.hpp"
#include "common/msg_conversions.hpp"
#include "ddslam_msgs.h"
#include "driver_messages.hpp"
#include "process_vendors.hpp"
#include "transport/node.hpp"

namespace ddslam::testing {
namespace {

using namespace std::chrono;
using transport::QosProfile;

class FastSlamLive : public ::testing::TestWithParam<Vendors> {};

TEST_P(FastSlamLive, ASightingThatArrivesAfterLaterOdometryIsStillTakenInStampOrder) {
  // Odometry at 10, 12 and 14 s of data arrives at once; the sighting of 11 s comes 30 ms later
  // (another topic, another driver). A merge that judged "waited long enough" by data stamps let the
  // odometry of 12 s through before the sighting; by the wall clock (merge_wait_s) it waits.
  const Vendors v = GetParam();
  ChildProcess slam({BinPath("fastslam"), "--config", SourcePath("config/fastslam.yaml"), "--set",
                     "dds.vendor=" + v.slam, "--set", "dds.domain_id=" + std::to_string(v.domain), "--set",
                     "dds.topic_qos./odom=lossless", "--set", "dds.topic_qos./landmarks=lossless", "--set",
                     "dds.topic_qos./pose=lossless", "--set", "fastslam.merge_wait_s=1.0"});
  transport::TransportConfig tc = TestTransport(v);
  tc.topic_qos = {
      {"/odom", QosProfile::kLossless}, {"/landmarks", QosProfile::kLossless}, {"/pose", QosProfile::kLossless}};
  transport::Node node(tc);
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

INSTANTIATE_TEST_SUITE_P(Vendors, FastSlamLive,
                         ::testing::Values(Vendors{"cyclonedds", "fastdds", 213},
                                           Vendors{"fastdds", "cyclonedds", 214}),
                         [](const auto& param_info) { return param_info.param.slam + "_" + param_info.param.test; });

}  // namespace
}  // namespace ddslam::testing
