// The MRCLAM reader on a crafted five-file dataset: odometry integrated exactly, barcodes mapped to
// landmark subjects, sightings of robots and unknown barcodes dropped and counted, ground truth,
// and malformed lines and missing files named.
#include "datasets/mrclam.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

namespace ddslam::datasets {
namespace {

std::string Fixture() {
  const char* root = std::getenv("DDSLAM_SOURCE_DIR");
  return std::string(root != nullptr ? root : ".") + "/components/datasets/test/data/mrclam_tiny";
}

TEST(Mrclam, ReadsOdometrySightingsAndGroundTruth) {
  ASSERT_TRUE(IsMrclamDirectory(Fixture()));
  const MrclamLog log = ReadMrclam(Fixture());
  EXPECT_EQ(log.landmarks.size(), 2u);
  EXPECT_DOUBLE_EQ(log.landmarks.at(7).y_m, 3.25);
  EXPECT_EQ(log.robot_sightings, 1u);   // barcode 14 is robot 2
  EXPECT_EQ(log.unknown_barcodes, 1u);  // barcode 99
  ASSERT_EQ(log.ground_truth.size(), 2u);
  EXPECT_DOUBLE_EQ(log.ground_truth[1].pose.yaw_rad, 0.5);

  std::vector<OdometryRecord> odometry;
  std::vector<LandmarkRecord> sightings;
  std::vector<RobotSightingRecord> robots_seen;
  double previous = -1;
  for (const auto& r : log.records) {
    EXPECT_GE(StampOf(r), previous);
    previous = StampOf(r);
    if (const auto* o = std::get_if<OdometryRecord>(&r)) odometry.push_back(*o);
    if (const auto* l = std::get_if<LandmarkRecord>(&r)) sightings.push_back(*l);
    if (const auto* seen = std::get_if<RobotSightingRecord>(&r)) robots_seen.push_back(*seen);
  }
  ASSERT_EQ(robots_seen.size(), 1u);  // robot 2 at 101.5, 1 m straight ahead
  EXPECT_DOUBLE_EQ(robots_seen[0].stamp_s, 101.5);
  ASSERT_EQ(robots_seen[0].sightings.size(), 1u);
  EXPECT_EQ(robots_seen[0].sightings[0].id, 2);
  EXPECT_DOUBLE_EQ(robots_seen[0].sightings[0].range_m, 1.0);
  ASSERT_EQ(odometry.size(), 3u);
  // 0.5 m/s for 2 s straight, then 0.25 rad/s on the spot for 2 s.
  EXPECT_NEAR(odometry[1].pose.x_m, 1.0, 1e-12);
  EXPECT_NEAR(odometry[2].pose.x_m, 1.0, 1e-12);
  EXPECT_NEAR(odometry[2].pose.yaw_rad, 0.5, 1e-12);
  ASSERT_EQ(sightings.size(), 2u);
  ASSERT_EQ(sightings[0].sightings.size(), 2u);  // two at 101.0
  EXPECT_EQ(sightings[0].sightings[0].id, 6);
  EXPECT_EQ(sightings[0].sightings[1].id, 7);
  EXPECT_DOUBLE_EQ(sightings[0].sightings[1].bearing_rad, -0.2);
  EXPECT_DOUBLE_EQ(sightings[1].stamp_s, 103.5);
}

TEST(Mrclam, AnOdometryLineRepeatingItsPredecessorsStampIsMergedIntoIt) {
  std::string d = ::testing::TempDir() + "ddslam_mrclam_repeat_XXXXXX";
  ASSERT_NE(mkdtemp(d.data()), nullptr);
  ASSERT_EQ(std::system(("cp " + Fixture() + "/*.dat " + d).c_str()), 0);
  // Twice at 100: the second command (1 m/s) is the one held until 102.
  std::ofstream(d + "/Robot1_Odometry.dat") << "# Time [sec] \t Forward Velocity [m/s] \t Angular Velocity [rad/s]\n"
                                            << "100.0 \t 0.5 \t 0.0\n100.0 \t 1.0 \t 0.0\n102.0 \t 0.0 \t 0.0\n";
  const MrclamLog log = ReadMrclam(d);
  EXPECT_EQ(log.repeated_odometry_stamps, 1u);
  std::vector<OdometryRecord> odometry;
  for (const auto& r : log.records) {
    if (const auto* o = std::get_if<OdometryRecord>(&r)) odometry.push_back(*o);
  }
  ASSERT_EQ(odometry.size(), 2u);
  EXPECT_DOUBLE_EQ(odometry[0].linear_mps, 1.0);
  EXPECT_NEAR(odometry[1].pose.x_m, 2.0, 1e-12);
  std::system(("rm -rf '" + d + "'").c_str());
}

TEST(Mrclam, MalformedLinesAndMissingFilesAreNamed) {
  char dir[] = "/tmp/ddslam_mrclam_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string d = dir;
  ASSERT_EQ(std::system(("cp " + Fixture() + "/*.dat " + d).c_str()), 0);
  std::ofstream(d + "/Robot1_Measurement.dat", std::ios::app) << "105.0 \t 63 \t nan \t 0.1\n";
  try {
    ReadMrclam(d);
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find(d + "/Robot1_Measurement.dat:7: expected 4 finite numbers"), std::string::npos)
        << e.what();
  }
  MrclamOptions skip;
  skip.skip_bad_lines = true;
  EXPECT_EQ(ReadMrclam(d, skip).skipped_lines, 1u);
  std::ofstream(d + "/Robot1_Odometry.dat", std::ios::app) << "99.0 \t 0.1 \t 0.0\n";
  EXPECT_THROW(ReadMrclam(d, skip), DatasetError);  // odometry going back in time
  MrclamOptions robot3;
  robot3.robot = 3;
  try {
    ReadMrclam(d, robot3);
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("Robot3_Odometry.dat: missing"), std::string::npos) << e.what();
  }
  std::system(("rm -rf " + d).c_str());
}

}  // namespace
}  // namespace ddslam::datasets
