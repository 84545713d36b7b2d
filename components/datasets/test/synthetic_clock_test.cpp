// Degenerate log stamps are detected, and the synthetic clock restamps a log in order.
#include "datasets/synthetic_clock.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "datasets/dataset.hpp"

namespace ddslam::datasets {
namespace {

LaserRecord Scan(double stamp_s) {
  LaserRecord s;
  s.stamp_s = stamp_s;
  s.ranges_m = {1.0f};
  return s;
}

OdometryRecord Odom(double stamp_s) {
  OdometryRecord o;
  o.stamp_s = stamp_s;
  return o;
}

std::vector<Record> Log(const std::vector<double>& scan_stamps) {
  std::vector<Record> records;
  for (double t : scan_stamps) {
    records.emplace_back(Odom(t));
    records.emplace_back(Scan(t));
  }
  return records;
}

TEST(SyntheticClock, GoodStampsAreKept) {
  EXPECT_FALSE(DegenerateStamps(Log({1.0, 1.1, 1.2, 1.3})));
  EXPECT_FALSE(DegenerateStamps(Log({5.0})));  // one scan: nothing to judge
  // One scan slightly out of order in a long log is the replay's business, not a broken clock.
  std::vector<double> mostly(100);
  for (size_t i = 0; i < mostly.size(); ++i) mostly[i] = 0.1 * static_cast<double>(i);
  std::swap(mostly[50], mostly[51]);
  EXPECT_FALSE(DegenerateStamps(Log(mostly)));
  EXPECT_FALSE(DegenerateStamps(Log({101.0, 100.0, 102.0})));  // one step back in a short log
}

TEST(SyntheticClock, DegenerateStampsAreNamed) {
  EXPECT_NE(DegenerateStamps(Log({0, 0, 0}))->find("all 3 scans are stamped 0 s"), std::string::npos);
  EXPECT_NE(DegenerateStamps(Log({7, 7}))->find("all 2 scans"), std::string::npos);
  // Wrapped at 2^32 microseconds: a step back of an hour.
  EXPECT_NE(DegenerateStamps(Log({4294.0, 4294.9, 0.1, 0.2}))->find("scan 3 is stamped"), std::string::npos);
  // Stamps in the wrong unit: microsecond ticks read as seconds.
  EXPECT_NE(DegenerateStamps(Log({1e-6, 2e-6, 3e-6, 4e-6}))->find("median time between scans"), std::string::npos);
  std::vector<double> jittery;
  for (int i = 0; i < 40; ++i) jittery.push_back(i % 4 == 0 ? 1.0 : 1.0 + 0.01 * i);
  EXPECT_NE(DegenerateStamps(Log(jittery))->find("do not move forward"), std::string::npos);
}

TEST(SyntheticClock, ScansTickAtThePeriodAndWhatLiesBetweenIsSpreadInOrder) {
  std::vector<Record> records = {Odom(0), Scan(0), Odom(0), Odom(0), Odom(0), Scan(0), Odom(0)};
  ApplySyntheticClock(records, 0.5);
  const std::vector<double> expected = {0.5, 0.5, 0.5 + 0.5 / 3, 0.5 + 1.0 / 3, 1.0, 1.0, 1.25};
  ASSERT_EQ(records.size(), expected.size());
  for (size_t i = 0; i < records.size(); ++i) EXPECT_NEAR(StampOf(records[i]), expected[i], 1e-12) << i;
}

TEST(SyntheticClock, ReadDatasetRestampsAnAllZeroCarmenLogAndSaysSo) {
  const std::string path = ::testing::TempDir() + "/zero_stamps.log";
  std::ofstream out(path);
  for (int i = 0; i < 3; ++i) out << "FLASER 4 1 1 1 1 0 0 0 " << i * 0.1 << " 0 0 0 host 0\n";
  out.close();
  DatasetOptions options;
  options.synthetic_scan_period_s = 0.2;
  const Dataset d = ReadDataset(path, Format::kCarmen, options);
  ASSERT_EQ(d.records.size(), 6u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(StampOf(d.records[2 * i]), 0.2 * static_cast<double>(i + 1), 1e-12);
    EXPECT_NEAR(StampOf(d.records[2 * i + 1]), 0.2 * static_cast<double>(i + 1), 1e-12);
  }
  EXPECT_NE(d.notes.find("all 3 scans are stamped 0 s"), std::string::npos) << d.notes;
  EXPECT_NE(d.notes.find("synthetic clock"), std::string::npos) << d.notes;
  EXPECT_TRUE(d.synthetic_clock);
}

}  // namespace
}  // namespace ddslam::datasets
