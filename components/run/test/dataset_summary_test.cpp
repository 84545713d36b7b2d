// A dataset as a run sees it, on the bundled data: what each backend accounts for, the references.
#include "run/dataset_summary.hpp"

#include <gtest/gtest.h>

namespace ddslam::run {
namespace {

const std::string kData = std::string(DDSLAM_SOURCE_ROOT) + "/tests/data";

TEST(DatasetSummary, TinyslamAccountsForEveryScanOfACarmenLog) {
  RunOptions o;
  o.dataset = kData + "/carmen/intel-first100.clf.gz";
  const DatasetSummary d = Summarise(o, /*keep_scans=*/true);
  EXPECT_EQ(d.format_name, "carmen");
  EXPECT_EQ(d.events, 100u);
  EXPECT_EQ(d.event_name, "scans");
  EXPECT_FALSE(d.grid_for_fastslam);
  EXPECT_EQ(d.scans.size(), 100u);  // no reference: kept for scan consistency
  EXPECT_FALSE(d.dead_reckoning.empty());
  EXPECT_GT(d.last_s, d.first_s);
}

TEST(DatasetSummary, FastslamAccountsForOdometryAndSightingsAndHasTheLandmarksTruth) {
  RunOptions o;
  o.dataset = kData + "/mrclam/Dataset6";
  o.backend = "fastslam";
  const DatasetSummary d = Summarise(o, false);
  EXPECT_EQ(d.event_name, "odometry + sighting messages");
  EXPECT_GT(d.events, 1000u);
  EXPECT_FALSE(d.ground_truth.empty());
  EXPECT_EQ(d.landmarks.size(), 15u);
}

TEST(DatasetSummary, WithheldOdometryLeavesTheScansAndTellsTinyslamToGoAlone) {
  RunOptions o;
  o.dataset = kData + "/carmen/intel-first100.clf.gz";
  o.withhold_odometry = true;
  const DatasetSummary d = Summarise(o, true);
  EXPECT_FALSE(d.has_odometry);
  EXPECT_EQ(d.events, 100u);
  EXPECT_TRUE(d.dead_reckoning.empty());
  EXPECT_NE(d.notes.find("odometry withheld ("), std::string::npos) << d.notes;
  RunOptions with = o;
  with.withhold_odometry = false;
  EXPECT_TRUE(Summarise(with, true).has_odometry);
  // FastSLAM has no scans-alone mode: it says so.
  RunOptions fastslam;
  fastslam.dataset = kData + "/mrclam/Dataset6";
  fastslam.backend = "fastslam";
  fastslam.withhold_odometry = true;
  try {
    Summarise(fastslam, false);
    ADD_FAILURE() << "no error";
  } catch (const datasets::DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("fastslam needs odometry, and --no-odometry withholds it"), std::string::npos)
        << e.what();
  }
}

TEST(DatasetSummary, NothingForTheBackendIsAnError) {
  RunOptions o;
  o.dataset = kData + "/mrclam/Dataset6";  // sightings and odometry, no scans for tinyslam
  try {
    Summarise(o, false);
    ADD_FAILURE() << "no error";
  } catch (const datasets::DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("nothing for tinyslam in it (0 scans"), std::string::npos) << e.what();
  }
}

TEST(DatasetSummary, AWorldWithAnImuHasOneUnlessItIsWithheld) {
  RunOptions o;
  o.dataset = std::string(DDSLAM_SOURCE_ROOT) + "/config/sim/room_imu.yaml";
  const DatasetSummary d = Summarise(o, false);
  EXPECT_TRUE(d.has_imu);
  EXPECT_TRUE(d.has_odometry);
  o.withhold_imu = true;
  const DatasetSummary without = Summarise(o, false);
  EXPECT_FALSE(without.has_imu);
  EXPECT_NE(without.notes.find("IMU withheld (15"), std::string::npos) << without.notes;  // 100 Hz for 153 s
  o.dataset = std::string(DDSLAM_SOURCE_ROOT) + "/config/sim/room.yaml";
  o.withhold_imu = false;
  EXPECT_FALSE(Summarise(o, false).has_imu);
}

}  // namespace
}  // namespace ddslam::run
