// CARMEN parsing: the fields that matter, and FILE:LINE errors for malformed or truncated input.
#include "datasets/carmen.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <fstream>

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
