// CARMEN parsing: the fields that matter, and FILE:LINE errors for malformed or truncated input.
#include "datasets/carmen.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <fstream>
#include <tuple>

namespace ddslam::datasets {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::string& path, CarmenOptions o = {}) {
  try {
    ReadCarmen(path, o);
  } catch (const DatasetError& e) {
    return e.what();
  }
  return "";
}

const char* kFlaser = "FLASER 4 1.0 2.0 80.0 3.5 0.1 0.2 0.3 0.1 0.2 0.3 976052896.784 host 1.5\n";

TEST(Carmen, FlaserGivesOdometryAndAScan) {
  const auto log =
      ReadCarmen(Write("a.log", std::string("# comment\n") + kFlaser + "ODOM 1 2 0.5 0.3 0.1 0 976052897.0 host 2\n"));
  ASSERT_EQ(log.records.size(), 3u);
  const auto& odom = std::get<OdometryRecord>(log.records[0]);
  const auto& scan = std::get<LaserRecord>(log.records[1]);
  EXPECT_DOUBLE_EQ(odom.stamp_s, 976052896.784);
  EXPECT_DOUBLE_EQ(odom.pose.yaw_rad, 0.3);
  EXPECT_DOUBLE_EQ(scan.stamp_s, 976052896.784);
  ASSERT_EQ(scan.ranges_m.size(), 4u);
  EXPECT_FLOAT_EQ(scan.ranges_m[1], 2.0f);
  EXPECT_TRUE(std::isinf(scan.ranges_m[2]));  // at max range: no return
  EXPECT_NEAR(scan.angle_min_rad, -M_PI / 2, 1e-12);
  EXPECT_NEAR(scan.angle_increment_rad, M_PI / 4, 1e-12);
  const auto& odom2 = std::get<OdometryRecord>(log.records[2]);
  EXPECT_DOUBLE_EQ(odom2.linear_mps, 0.3);
}

// "FLASER n r1..rn" with n readings of 1 m, then the poses and stamps.
std::string FlaserLine(size_t n, double stamp_s) {
  std::string line = "FLASER " + std::to_string(n);
  for (size_t i = 0; i < n; ++i) line += " 1.0";
  return line + " 0 0 0 0 0 0 " + std::to_string(stamp_s) + " host " + std::to_string(stamp_s) + "\n";
}

TEST(Carmen, OddFlaserCountsSpanTheFieldOfViewInclusively) {
  // 181 and 361 readings: a beam at -90, one straight ahead, one at +90 deg (1 deg and 0.5 deg apart);
  // 180 and 360: fov / n apart, the last beam one step short of +90 deg.
  for (const auto& [n, step_deg, last_deg] : {std::tuple{size_t{180}, 1.0, 89.0}, std::tuple{size_t{181}, 1.0, 90.0},
                                              std::tuple{size_t{360}, 0.5, 89.5}, std::tuple{size_t{361}, 0.5, 90.0}}) {
    const auto log = ReadCarmen(Write("fov" + std::to_string(n) + ".log", FlaserLine(n, 1.0)));
    const auto& scan = std::get<LaserRecord>(log.records[1]);
    ASSERT_EQ(scan.ranges_m.size(), n);
    EXPECT_NEAR(scan.angle_min_rad, -M_PI / 2, 1e-12) << n;
    EXPECT_NEAR(scan.angle_increment_rad, step_deg * M_PI / 180, 1e-12) << n;
    EXPECT_NEAR(scan.angle_max_rad(), last_deg * M_PI / 180, 1e-12) << n;
  }
}

TEST(Carmen, OdomLinesWithZeroStampsAreIgnoredAndTimeNeverGoesBack) {
  // A Radish "-corrected" log: after each scan an ODOM line with the corrected pose and no stamp.
  const std::string text = FlaserLine(4, 10.0) + "ODOM 5 5 1 0 0 0 0 host 0\n" + FlaserLine(4, 10.2) +
                           "ODOM 6 5 1 0 0 0 0 host 0\n" + "ODOM 1 2 0.5 0.3 0.1 0 10.3 host 10.3\n";
  const auto log = ReadCarmen(Write("corrected.log", text));
  EXPECT_EQ(log.unstamped_odometry, 2u);
  ASSERT_EQ(log.records.size(), 5u);  // two scans with their odometry, one stamped ODOM
  double previous = -1;
  for (const auto& r : log.records) {
    EXPECT_GE(StampOf(r), previous);
    previous = StampOf(r);
  }
}

TEST(Carmen, ReadsGzipByContent) {
  const std::string path = ::testing::TempDir() + "z.log.gz";
  gzFile f = gzopen(path.c_str(), "wb");
  gzputs(f, kFlaser);
  gzclose(f);
  EXPECT_EQ(ReadCarmen(path).records.size(), 2u);
}

TEST(Carmen, MalformedLinesNameFileAndLine) {
  const std::string nan_path = Write("nan.log", std::string(kFlaser) + "ODOM 1 nan 0.5 0 0 0 5 h 5\n");
  EXPECT_EQ(ErrorOf(nan_path), nan_path + ":2: field 3 (y) is not finite");
  const std::string short_path = Write("short.log", "FLASER 4 1.0 2.0\n");
  EXPECT_NE(ErrorOf(short_path).find(short_path + ":1: expected at least"), std::string::npos);
  const std::string word_path = Write("word.log", "ODOM 1 2 x 0 0 0 5 h 5\n");
  EXPECT_EQ(ErrorOf(word_path), word_path + ":1: field 4 (theta) 'x' is not a number");
  const std::string cut_path = Write("cut.log", std::string(kFlaser) + "ODOM 1 2 0.5 0 0 0 5 h");
  EXPECT_EQ(ErrorOf(cut_path), cut_path + ":2: the file ends inside this line (truncated)");
  EXPECT_EQ(ErrorOf("/nonexistent.log"), "/nonexistent.log: cannot open the dataset file");
}

TEST(Carmen, SkipBadLinesCountsThem) {
  CarmenOptions o;
  o.skip_bad_lines = true;
  const auto log = ReadCarmen(Write("skip.log", std::string(kFlaser) + "ODOM bad\n" + kFlaser), o);
  EXPECT_EQ(log.records.size(), 4u);
  EXPECT_EQ(log.skipped_lines, 1u);
  EXPECT_NE(log.skipped_reasons.front().find("skip.log:2:"), std::string::npos);
}

}  // namespace
}  // namespace ddslam::datasets
