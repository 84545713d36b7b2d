// The replay graph's settings for a run: lossless, on its domain, what the backend takes waited for,
// what the data needs of the backend, and the user's own settings last.
#include "run/graph_overrides.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace ddslam::run {
namespace {

bool Has(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

TEST(GraphOverrides, TinyslamRunsLosslessOnItsDomainAndWaitsForScansOdometryAndTheMount) {
  RunOptions o;
  o.dataset = "/data/intel.clf.gz";
  const std::vector<std::string> sets = GraphOverrides(o, DatasetSummary{}, 150);
  EXPECT_TRUE(Has(sets, "dataset=/data/intel.clf.gz"));
  EXPECT_TRUE(Has(sets, "replay.rate=lossless"));
  EXPECT_TRUE(Has(sets, "domain_id=150"));
  EXPECT_TRUE(Has(sets, "dds.topic_qos.scan=lossless"));
  EXPECT_TRUE(Has(sets, "replay.wait_for=scan_raw,odom_raw,joint_states,tf_static"));
  EXPECT_TRUE(Has(sets, "tinyslam.process_every_scan=true"));
  EXPECT_FALSE(Has(sets, "tinyslam.odom_max_speed_mps=0"));
  EXPECT_FALSE(Has(sets, "replay.wait_subscribers=2"));
  EXPECT_TRUE(Has(sets, "camera=false"));  // no camera frames: no aruco process
}

TEST(GraphOverrides, DataWithoutOdometryRunsTinyslamOnTheScansAloneAndWithheldOdometryIsNotSent) {
  RunOptions o;
  DatasetSummary d;
  d.has_odometry = false;
  std::vector<std::string> sets = GraphOverrides(o, d, 150);
  EXPECT_TRUE(Has(sets, "tinyslam.motion.source=scans"));
  EXPECT_FALSE(Has(sets, "replay.withhold_odometry=true"));  // nothing to withhold: the data has none
  o.withhold_odometry = true;
  sets = GraphOverrides(o, d, 150);
  EXPECT_TRUE(Has(sets, "replay.withhold_odometry=true"));
  EXPECT_FALSE(Has(GraphOverrides(RunOptions{}, DatasetSummary{}, 150), "tinyslam.motion.source=scans"));
}

TEST(GraphOverrides, AnImuGivesTheOdometryItsHeadingOrTinyslamItsTurnAndIsWaitedFor) {
  RunOptions o;
  DatasetSummary d;
  d.has_imu = true;
  std::vector<std::string> sets = GraphOverrides(o, d, 150);
  EXPECT_TRUE(Has(sets, "odometry.imu.use=rate"));
  EXPECT_TRUE(Has(sets, "replay.wait_for=scan_raw,odom_raw,joint_states,tf_static,imu"));
  EXPECT_TRUE(Has(sets, "dds.topic_qos.imu=lossless"));
  d.has_odometry = false;  // no wheels: tinyslam reads the gyro itself
  sets = GraphOverrides(o, d, 150);
  EXPECT_TRUE(Has(sets, "tinyslam.motion.source=imu"));
  EXPECT_FALSE(Has(sets, "tinyslam.motion.source=scans"));
  EXPECT_FALSE(Has(sets, "odometry.imu.use=rate"));
  // The user turns the odometry's IMU off: nobody reads /imu, nobody is waited for on it.
  d.has_odometry = true;
  o.sets = {"odometry.imu.use=off"};
  sets = GraphOverrides(o, d, 150);
  EXPECT_FALSE(Has(sets, "odometry.imu.use=rate"));
  EXPECT_TRUE(Has(sets, "replay.wait_for=scan_raw,odom_raw,joint_states,tf_static"));
  o.sets.clear();
  o.withhold_imu = true;
  EXPECT_TRUE(Has(GraphOverrides(o, d, 150), "replay.withhold_imu=true"));
  EXPECT_FALSE(Has(GraphOverrides(RunOptions{}, DatasetSummary{}, 150), "odometry.imu.use=rate"));
}

TEST(GraphOverrides, TheUsersSettingsAreReadByKeyTheLastWinning) {
  EXPECT_EQ(SetValue({"lidar_ingest.source=cloud"}, "lidar_ingest.source"), "cloud");
  EXPECT_EQ(SetValue({"lidar_ingest.source = 'cloud'", "x=1"}, "lidar_ingest.source"), "cloud");
  EXPECT_EQ(SetValue({"lidar_ingest.source=cloud", "lidar_ingest.source=topic"}, "lidar_ingest.source"), "topic");
  EXPECT_EQ(SetValue({"lidar_ingest.sources=cloud"}, "lidar_ingest.source"), "");
  RunOptions o;
  o.sets = {"lidar_ingest.source: cloud"};  // not an assignment: nothing to read
  EXPECT_TRUE(
      Has(GraphOverrides(o, DatasetSummary{}, 150), "replay.wait_for=scan_raw,odom_raw,joint_states,tf_static"));
  o.sets = {"lidar_ingest.source=\"cloud\""};
  EXPECT_TRUE(Has(GraphOverrides(o, DatasetSummary{}, 150), "replay.wait_for=points,odom_raw,joint_states,tf_static"));
}

TEST(GraphOverrides, ALidarIngestSlicingCloudsIsWaitedForOnPoints) {
  RunOptions o;
  o.sets = {"lidar_ingest.source=cloud"};
  const std::vector<std::string> sets = GraphOverrides(o, DatasetSummary{}, 150);
  EXPECT_TRUE(Has(sets, "replay.wait_for=points,odom_raw,joint_states,tf_static"));
  EXPECT_TRUE(Has(sets, "dds.topic_qos.points=lossless"));
}

TEST(GraphOverrides, FastslamWaitsForSightingsAndCameraAndGetsItsGridWhenTheDataHasScans) {
  RunOptions o;
  o.backend = "fastslam";
  o.robot = 3;
  DatasetSummary d;
  d.grid_for_fastslam = true;
  d.reordered = true;
  const std::vector<std::string> sets = GraphOverrides(o, d, 150);
  EXPECT_TRUE(Has(sets, "replay.robot=3"));
  EXPECT_TRUE(Has(sets, "fastslam.grid.enabled=true"));
  EXPECT_TRUE(Has(sets, "fastslam.odom_max_speed_mps=0"));  // a sorted log: no restarts to find
  EXPECT_TRUE(Has(sets, "fastslam.process_every_message=true"));
  EXPECT_TRUE(Has(sets, "camera=false"));
  d.has_camera = true;  // a simulated camera or a recording's images: the aruco process runs
  EXPECT_FALSE(Has(GraphOverrides(o, d, 150), "camera=false"));
  EXPECT_NE(std::find_if(sets.begin(), sets.end(),
                         [](const std::string& s) {
                           return s.rfind("replay.wait_for=", 0) == 0 && s.find(",landmarks") != std::string::npos;
                         }),
            sets.end());
}

TEST(GraphOverrides, TheUsersSettingsComeLastAndTheFlagsBecomeReplayKeys) {
  RunOptions o;
  o.skip_bad_lines = true;
  o.record = true;
  o.laser_mount = grid::Pose2{0.1, 0, -0.03};
  o.scan_topic = "/base_scan";
  o.sets = {"tinyslam.map.resolution_m=0.05"};
  const std::vector<std::string> sets = GraphOverrides(o, DatasetSummary{}, 150);
  EXPECT_TRUE(Has(sets, "replay.bad_lines=skip"));
  EXPECT_TRUE(Has(sets, "replay.wait_subscribers=2"));
  EXPECT_TRUE(Has(sets, "replay.laser_mount=0.1,0,-0.03"));
  EXPECT_TRUE(Has(sets, "replay.scan_topic=/base_scan"));
  EXPECT_EQ(sets.back(), "tinyslam.map.resolution_m=0.05");
}

TEST(ChooseDomain, TheSetDomainThenTheEnvironmentThenOneFromThePid) {
  RunOptions o;
  EXPECT_EQ(ChooseDomain(o, "42", 7), 42);
  EXPECT_EQ(ChooseDomain(o, nullptr, 7), 108);
  EXPECT_EQ(ChooseDomain(o, nullptr, 127), 108);
  o.domain = 9;
  EXPECT_EQ(ChooseDomain(o, "42", 7), 9);
}

}  // namespace
}  // namespace ddslam::run
