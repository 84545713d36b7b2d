// The CoreSLAM reader on a crafted three-line log (coreslam_tiny.dat: known wheel counts across a
// 32-bit wrap and known ranges) and on malformed variants; format detection of every format.
#include "datasets/coreslam.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "datasets/dataset.hpp"
#include "temp_files.hpp"

namespace ddslam::datasets {
namespace {

std::string DataDir() {
  const char* root = std::getenv("DDSLAM_SOURCE_DIR");
  return std::string(root != nullptr ? root : ".") + "/components/datasets/test/data";
}

std::string Fixture() { return DataDir() + "/coreslam_tiny.dat"; }

// The fixture's lines, for crafting broken copies.
std::vector<std::string> FixtureLines() {
  std::ifstream in(Fixture());
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

using ddslam::test_files::WriteTemp;

TEST(Coreslam, ReadsTicksAndRangesOfEveryLine) {
  const CoreslamLog log = ReadCoreslam(Fixture());
  ASSERT_EQ(log.records.size(), 6u);  // ticks then scan, per line
  const auto& ticks = std::get<WheelTicksRecord>(log.records[2]);
  EXPECT_DOUBLE_EQ(ticks.stamp_s, 1.1);
  EXPECT_EQ(ticks.left_ticks, 1704);
  EXPECT_EQ(ticks.right_ticks, 704);
  const auto& scan = std::get<LaserRecord>(log.records[1]);
  EXPECT_DOUBLE_EQ(scan.stamp_s, 1.0);
  ASSERT_EQ(scan.ranges_m.size(), 682u);
  EXPECT_NEAR(scan.angle_min_rad, -120.0 * M_PI / 180, 1e-12);
  EXPECT_NEAR(scan.angle_min_rad + 681 * scan.angle_increment_rad, 120.0 * M_PI / 180, 1e-12);
  EXPECT_TRUE(std::isinf(scan.ranges_m[0]));  // 0 mm: no return (REP 117 +Inf)
  EXPECT_TRUE(std::isnan(scan.ranges_m[1]));  // 7 mm: a URG error code
  EXPECT_FLOAT_EQ(scan.ranges_m[2], 1.002f);
  EXPECT_FLOAT_EQ(scan.ranges_m[681], 5.0f);
}

// Lines 1, 300 and 301 of the original tinySLAM distribution's test/test_lab.dat (OpenSLAM's tinySLAM,
// docs/datasets.md): 695 fields; the left counter q1 as it is, the right one stored as -q2, which
// that distribution's reader (test_lab_reverse.c) negates: both grow as the robot drives forward.
TEST(Coreslam, TheOriginalTinySlamLayoutIsReadByItsFieldCount) {
  const std::string path = DataDir() + "/test_lab_lines.dat";
  EXPECT_TRUE(IsCoreslamLog(path));
  const CoreslamLog log = ReadCoreslam(path);
  ASSERT_EQ(log.records.size(), 6u);
  const auto& first = std::get<WheelTicksRecord>(log.records[0]);
  const auto& later = std::get<WheelTicksRecord>(log.records[2]);
  EXPECT_DOUBLE_EQ(first.stamp_s, 225.820438);
  EXPECT_EQ(first.left_ticks, 94981);
  EXPECT_EQ(first.right_ticks, 102848);  // stored as -102848
  EXPECT_EQ(later.left_ticks, 135459);
  EXPECT_EQ(later.right_ticks, 145045);
  // Forward: both wheels advanced, by about as much (a 0.077 m wheel, 2000 ticks a turn: 9.8 m).
  EXPECT_GT(later.left_ticks - first.left_ticks, 40000);
  EXPECT_NEAR(static_cast<double>(later.right_ticks - first.right_ticks) / (later.left_ticks - first.left_ticks), 1.0,
              0.1);
  const auto& scan = std::get<LaserRecord>(log.records[3]);
  ASSERT_EQ(scan.ranges_m.size(), 682u);
  EXPECT_TRUE(std::isinf(scan.ranges_m[0]));   // 0 mm: no return
  EXPECT_FLOAT_EQ(scan.ranges_m[86], 1.095f);  // field 100
  // A line of neither length names both.
  const std::string odd = WriteTemp("odd.dat", std::string(FixtureLines()[0]) + " 1\n");
  try {
    ReadCoreslam(odd);
    ADD_FAILURE() << "no error";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("expected 707 fields (25 robot fields and 682 ranges) or 695"),
              std::string::npos)
        << e.what();
  }
}

TEST(Coreslam, ClockwiseBeamsArePublishedInAscendingAngle) {
  CoreslamOptions options;
  options.beams_clockwise = true;
  const CoreslamLog log = ReadCoreslam(Fixture(), options);
  const auto& scan = std::get<LaserRecord>(log.records[1]);
  EXPECT_FLOAT_EQ(scan.ranges_m[0], 5.0f);
  EXPECT_FLOAT_EQ(scan.ranges_m[679], 1.002f);
  EXPECT_TRUE(std::isinf(scan.ranges_m[681]));
}

TEST(Coreslam, MalformedLinesNameTheFileLineAndField) {
  std::vector<std::string> lines = FixtureLines();
  const std::string good = lines[0] + "\n";
  const auto error_of = [](const std::string& path) {
    try {
      ReadCoreslam(path);
    } catch (const DatasetError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string short_line = WriteTemp("short.dat", good + "1 2 3 4 5\n");
  EXPECT_NE(error_of(short_line).find("short.dat:2: expected 707 fields"), std::string::npos) << error_of(short_line);
  std::string nan_line = lines[1];
  nan_line.replace(nan_line.rfind(' '), std::string::npos, " nan");
  const std::string nan_path = WriteTemp("nan.dat", good + nan_line + "\n");
  EXPECT_NE(error_of(nan_path).find("nan.dat:2: field 707: expected a range >= 0 in mm"), std::string::npos)
      << error_of(nan_path);
  std::string bad_ticks = lines[1];
  bad_ticks.replace(bad_ticks.find(" 1704 "), 6, " 17x4 ");
  const std::string ticks_path = WriteTemp("ticks.dat", bad_ticks + "\n");
  EXPECT_NE(error_of(ticks_path).find("ticks.dat:1: field 3: expected the left wheel's tick counter"),
            std::string::npos)
      << error_of(ticks_path);
  const std::string truncated = WriteTemp("truncated.dat", good + lines[1]);  // no final newline
  EXPECT_NE(error_of(truncated).find("truncated.dat:2: the file ends inside this line"), std::string::npos)
      << error_of(truncated);
  EXPECT_NE(error_of(DataDir() + "/missing.dat").find("missing.dat: cannot open"), std::string::npos);

  CoreslamOptions skipping;
  skipping.skip_bad_lines = true;
  const CoreslamLog log = ReadCoreslam(short_line, skipping);
  EXPECT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.skipped_lines, 1u);
  ASSERT_EQ(log.skipped_reasons.size(), 1u);
  EXPECT_NE(log.skipped_reasons[0].find("short.dat:2:"), std::string::npos);
}

TEST(Dataset, FormatsAreDetectedFromTheContent) {
  EXPECT_EQ(DetectFormat(Fixture()), Format::kCoreslam);
  EXPECT_EQ(DetectFormat(DataDir() + "/mrclam_tiny"), Format::kMrclam);
  const std::string carmen = WriteTemp("detect.clf", "# a comment\nODOM 0 0 0 0 0 0 1.0 host 1.0\n");
  EXPECT_EQ(DetectFormat(carmen), Format::kCarmen);
  EXPECT_EQ(ParseFormat("coreslam"), Format::kCoreslam);
  EXPECT_THROW(ParseFormat("bag"), DatasetError);
  DatasetOptions second_robot;
  second_robot.robot = 2;
  EXPECT_THROW(ReadDataset(Fixture(), Format::kCoreslam, second_robot), DatasetError);
  const Dataset d = ReadDataset(Fixture(), Format::kCoreslam);
  EXPECT_EQ(d.records.size(), 6u);
  // What the format knows of its robot: wheel encoders, the laser 0.145 m ahead of the axle.
  EXPECT_EQ(d.odometry, OdometryKind::kWheelTicks);
  EXPECT_DOUBLE_EQ(d.laser_mount.x_m, 0.145);
  EXPECT_EQ(d.frames.laser, "laser");
  EXPECT_EQ(ReadDataset(DataDir() + "/mrclam_tiny", Format::kMrclam).odometry, OdometryKind::kVelocity);
}

// A log that does not record its laser's mount can be given one (ddslam eval mount finds it):
// every scan then carries it; formats with their own mount or without a laser refuse it.
TEST(DatasetLaserMount, AGivenMountReachesEveryScanAndIsRefusedWhereTheFormatHasItsOwnOrNoLaser) {
  const std::string carmen = ::testing::TempDir() + "/mounted.log";
  std::ofstream out(carmen);
  for (int i = 0; i < 3; ++i)
    out << "FLASER 4 1 1 1 1 " << 0.1 * i << " 0 0 " << 0.1 * i << " 0 0 " << i << " host 0\n";
  out.close();
  EXPECT_DOUBLE_EQ(ReadDataset(carmen, Format::kCarmen).laser_mount.x_m, 0.0);  // the poses are the laser's
  DatasetOptions given;
  given.laser_mount = grid::Pose2{0.093, -0.001, -0.029};
  const Dataset d = ReadDataset(carmen, Format::kCarmen, given);
  EXPECT_DOUBLE_EQ(d.laser_mount.x_m, 0.093);
  EXPECT_DOUBLE_EQ(d.laser_mount.yaw_rad, -0.029);
  size_t scans = 0;
  for (const Record& r : d.records) {
    if (const auto* scan = std::get_if<LaserRecord>(&r)) {
      ++scans;
      EXPECT_DOUBLE_EQ(scan->mount.x_m, 0.093);
      EXPECT_DOUBLE_EQ(scan->mount.y_m, -0.001);
    }
  }
  EXPECT_EQ(scans, 3u);
  EXPECT_NE(d.notes.find("the laser mount given"), std::string::npos) << d.notes;
  EXPECT_DOUBLE_EQ(ReadDataset(Fixture(), Format::kCoreslam, given).laser_mount.x_m, 0.093);  // in place of 0.145
  try {
    ReadDataset(DataDir() + "/mrclam_tiny", Format::kMrclam, given);
    FAIL() << "MRCLAM has no laser";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("only to a CARMEN or CoreSLAM log"), std::string::npos) << e.what();
  }
  given.laser_mount->x_m = std::nan("");
  EXPECT_THROW(ReadDataset(carmen, Format::kCarmen, given), DatasetError);
}

}  // namespace
}  // namespace ddslam::datasets
