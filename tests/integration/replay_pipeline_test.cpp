// A real dataset through the real process chain, mixing vendors:
//   ddslam replay (Fast DDS) -> lidar_ingest (Fast DDS) + odometry (Cyclone) -> tinyslam (Cyclone),
// lossless end to end: every scan of the first 100 of the Intel log reaches tinySLAM, which starts
// last (a lossless publisher with no subscriber yet waits for one).
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>

#include "child_process.hpp"
#include "ddslam_msgs.h"
#include "transport/node.hpp"

namespace ddslam::testing {
namespace {

using namespace std::chrono;

std::vector<std::string> Lossless(const std::string& vendor) {
  return {"--set", "dds.vendor=" + vendor,
          "--set", "dds.domain_id=180",
          "--set", "dds.topic_qos./scan_raw=lossless",
          "--set", "dds.topic_qos./odom_raw=lossless",
          "--set", "dds.topic_qos./scan=lossless",
          "--set", "dds.topic_qos./odom=lossless",
          "--set", "dds.topic_qos./slam/status=latched"};
}

std::vector<std::string> Command(std::vector<std::string> head, const std::string& vendor) {
  for (auto& a : Lossless(vendor)) head.push_back(a);
  return head;
}

TEST(ReplayPipeline, EveryScanOfTheIntelLogReachesTinySlamEvenWhenItStartsLast) {
  ChildProcess lidar(Command({BinPath("lidar_ingest"), "--config", SourcePath("config/lidar_ingest.yaml")}, "fastdds"));
  ChildProcess odom(Command({BinPath("odometry"), "--config", SourcePath("config/odometry.yaml")}, "cyclonedds"));
  ASSERT_NE(lidar.WaitForLine("forwarding", seconds(20)), "") << lidar.output();
  ASSERT_NE(odom.WaitForLine("forwarding", seconds(20)), "") << odom.output();
  // The status is latched here, so this test sees the newest count however late it matches.
  transport::TransportConfig tc{transport::Vendor::kFastDds, 180, transport::Discovery::kLocalhost};
  tc.topic_qos["/slam/status"] = transport::QosProfile::kLatched;
  transport::Node node(tc);
  uint32_t processed = 0;
  node.Subscribe<ddslam_msgs::msg::dds_::SlamStatus_>(
      "/slam/status", transport::QosProfile::kState,
      [&](const ddslam_msgs::msg::dds_::SlamStatus_& s, const auto&) { processed = s.processed_count(); });

  ChildProcess replay(Command(
      {BinPath("ddslam"), "replay", SourcePath("tests/data/carmen/intel-first100.clf.gz"), "--lossless", "--quiet"},
      "fastdds"));
  // tinySLAM joins after the stream began: the lossless chain holds the scans for it.
  ChildProcess slam(Command({BinPath("tinyslam"), "--config", SourcePath("config/tinyslam.yaml"), "--set",
                             "tinyslam.process_every_scan=true"},
                            "cyclonedds"));
  ASSERT_EQ(replay.WaitForExit(seconds(90)), 0) << replay.output();
  EXPECT_NE(replay.output().find("sent /scan_raw 100, /odom_raw 100; failed 0"), std::string::npos) << replay.output();
  const bool all = node.SpinUntil([&] { return processed >= 100; }, seconds(60));
  for (ChildProcess* p : {&slam, &lidar, &odom}) p->Signal(SIGINT);
  EXPECT_EQ(slam.WaitForExit(seconds(20)), 0) << slam.output();
  EXPECT_EQ(lidar.WaitForExit(seconds(20)), 0) << lidar.output();
  EXPECT_EQ(odom.WaitForExit(seconds(20)), 0) << odom.output();
  EXPECT_TRUE(all) << processed << " scans processed\n" << slam.output() << lidar.output() << odom.output();
  EXPECT_NE(slam.output().find("processed 100 scans, skipped 0, rejected 0"), std::string::npos) << slam.output();
  EXPECT_NE(lidar.output().find("forwarded 100 scans, dropped 0"), std::string::npos) << lidar.output();
}

TEST(ReplayPipeline, MalformedDatasetLineStopsWithFileLineAndExitCode3) {
  const std::string path = ::testing::TempDir() + "bad.clf";
  {
    std::ofstream out(path);
    out << "FLASER 3 1.0 1.0 1.0 0 0 0 0 0 0 100.0 host 1\nFLASER 3 1.0 x 1.0 0 0 0 0 0 0 101.0 host 2\n";
  }
  ChildProcess replay({BinPath("ddslam"), "replay", path, "--quiet", "--set", "dds.domain_id=181"});
  EXPECT_EQ(replay.WaitForExit(seconds(20)), 3) << replay.output();
  EXPECT_NE(replay.output().find(path + ":2: field 4 (range) 'x' is not a number"), std::string::npos)
      << replay.output();
}

}  // namespace
}  // namespace ddslam::testing
