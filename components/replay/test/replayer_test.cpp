// The replay over real DDS on loopback: a bundled log sent lossless reaches a subscriber whole, with
// its laser mount latched first; without a subscriber a waiting replay fails and says which topics.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "common/topics.hpp"
#include "nav_msgs.h"
#include "replay/replay.hpp"
#include "runtime/component.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"

namespace ddslam::replay {
namespace {

const std::string kIntel100 = std::string(DDSLAM_SOURCE_ROOT) + "/tests/data/carmen/intel-first100.clf.gz";

transport::TransportConfig Loopback(uint32_t domain) {
  transport::TransportConfig config;
  config.domain_id = domain;
  config.discovery = transport::Discovery::kLocalhost;
  return config;
}

TEST(Replayer, ALosslessReplayReachesItsSubscriberWholeWithTheMountFirst) {
  transport::Node sender(Loopback(212));
  transport::Node receiver(Loopback(212));
  std::atomic<int> scans{0}, odometry{0}, mounts{0}, scans_before_mount{0};
  receiver.Subscribe<tf2_msgs::msg::dds_::TFMessage_>(topics::kTfStatic, transport::QosProfile::kLatched,
                                                      [&](const auto&, const auto&) { ++mounts; });
  receiver.Subscribe<sensor_msgs::msg::dds_::LaserScan_>(topics::kScanRaw, transport::QosProfile::kLossless,
                                                         [&](const auto&, const auto&) {
                                                           if (mounts == 0) ++scans_before_mount;
                                                           ++scans;
                                                         });
  receiver.Subscribe<nav_msgs::msg::dds_::Odometry_>(topics::kOdomRaw, transport::QosProfile::kLossless,
                                                     [&](const auto&, const auto&) { ++odometry; });
  std::thread spinning([&] { receiver.Spin(); });
  ReplayConfig config;
  config.dataset = kIntel100;
  config.lossless = true;
  config.quiet = true;
  config.wait_for = "/scan_raw,/odom_raw,/tf_static";
  testing::internal::CaptureStdout();
  const int code = ReplayDataset(config, sender, "replay test");
  const std::string summary = testing::internal::GetCapturedStdout();
  receiver.Stop();
  spinning.join();
  while (receiver.SpinSome(/*include_paused=*/true) > 0) {  // what was acknowledged, not yet handled
  }
  EXPECT_EQ(code, kExitOk);
  EXPECT_NE(summary.find("sent /scan_raw 100, /odom_raw 100; failed 0"), std::string::npos) << summary;
  EXPECT_EQ(scans, 100);
  EXPECT_EQ(odometry, 100);
  EXPECT_EQ(mounts, 1);
  EXPECT_EQ(scans_before_mount, 0);
}

TEST(Replayer, WithNoSubscriberAWaitingReplayFailsNamingTheTopics) {
  transport::Node sender(Loopback(213));
  ReplayConfig config;
  config.dataset = kIntel100;
  config.lossless = true;
  config.quiet = true;
  config.wait_s = 0.2;
  testing::internal::CaptureStderr();
  const int code = ReplayDataset(config, sender, "replay test");
  const std::string errors = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, kExitFailure);
  EXPECT_NE(errors.find("replay test: no subscriber for /scan_raw, /odom_raw within 0.2 s"), std::string::npos)
      << errors;
}

TEST(Replayer, AnUnreadableDatasetIsBadInput) {
  transport::Node sender(Loopback(214));
  ReplayConfig config;
  config.dataset = std::string(DDSLAM_SOURCE_ROOT) + "/tests/data/no-such-log.clf";
  testing::internal::CaptureStderr();
  EXPECT_EQ(ReplayDataset(config, sender, "replay test"), kExitBadInput);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("no-such-log.clf"), std::string::npos);
}

}  // namespace
}  // namespace ddslam::replay
