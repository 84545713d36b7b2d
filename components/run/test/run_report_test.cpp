// The result files of a run from a record: an estimate equal to the ground truth scores zero, the
// dead reckoning is scored beside it, and every file is written.
#include "run/run_report.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "temp_files.hpp"

namespace ddslam::run {
namespace {

using ddslam::test_files::ReadAll;
using ddslam::test_files::TempSubdir;

TEST(RunReport, AnEstimateOnTheGroundTruthScoresZeroAndEveryFileIsWritten) {
  RunRecord r;
  r.dataset = "world.yaml";
  r.backend = "tinyslam";
  r.vendor = "cyclonedds";
  r.events_in_dataset = r.processed = 50;
  r.data_span_s = 5;
  r.wall_s = 0.5;
  for (int i = 0; i < 50; ++i) {
    const double t = 0.1 * i;
    r.ground_truth.push_back({t, {t, 0.5 * t, 0.1 * t}});
    r.dead_reckoning.push_back({t, {1.1 * t, 0.5 * t, 0.12 * t}});
    r.update_times_s.push_back(0.001 * (1 + i % 5));
  }
  r.trajectory = r.ground_truth;
  const std::string dir = TempSubdir("run_report");
  testing::internal::CaptureStdout();
  EXPECT_EQ(WriteRunResults(r, "", dir), 0);
  const std::string summary = testing::internal::GetCapturedStdout();
  EXPECT_NE(summary.find("ATE against the ground truth (SE(2)-aligned, 50 poses): rmse 0.000 m"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("x10.000 real time"), std::string::npos) << summary;
  const std::string metrics = ReadAll(dir + "/metrics.json");
  EXPECT_NE(metrics.find("\"rmse_m\": 0.000000"), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"dead_reckoning\": {\"ate_rmse_m\": "), std::string::npos) << metrics;
  EXPECT_EQ(metrics.find("\"dead_reckoning\": {\"ate_rmse_m\": 0.000000"), std::string::npos) << metrics;
  for (const char* file : {"trajectory.tum", "ground_truth.tum", "map.png", "update_time.png", "report.md"}) {
    EXPECT_FALSE(ReadAll(dir + "/" + file).empty()) << file;
  }
}

TEST(RunReport, ARecordWithNoReferenceSaysSo) {
  RunRecord r;
  r.trajectory = {{0, {0, 0, 0}}, {1, {1, 0, 0}}};
  const std::string dir = TempSubdir("run_report_none");
  testing::internal::CaptureStdout();
  EXPECT_EQ(WriteRunResults(r, "", dir), 0);
  EXPECT_NE(testing::internal::GetCapturedStdout().find("the dataset has no reference next to it"), std::string::npos);
  EXPECT_EQ(WriteRunResults(r, "", "/nonexistent/dir"), 1);
}

}  // namespace
}  // namespace ddslam::run
