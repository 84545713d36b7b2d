// `ddslam topic` against a real publisher process of the other vendor, and the configuration
// errors every process reports before it creates any DDS entity.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "child_process.hpp"

namespace ddslam::testing {
namespace {

using std::chrono::seconds;

std::unique_ptr<ChildProcess> Ddslam(std::vector<std::string> args) {
  args.insert(args.begin(), BinPath("ddslam"));
  return std::make_unique<ChildProcess>(args);
}

// Every verb and sub-verb of the verb table (`ddslam --verbs` lists them from it) prints its own
// usage on --help and exits 0, whatever else is on the line; `ddslam --help` names every verb.
TEST(HelpCli, EveryVerbAndSubVerbOfTheTablePrintsItsUsageAndExitsZero) {
  auto verbs = Ddslam({"--verbs"});
  ASSERT_EQ(verbs->WaitForExit(seconds(20)), 0) << verbs->output();
  std::istringstream lines(verbs->output());
  auto top = Ddslam({"--help"});
  ASSERT_EQ(top->WaitForExit(seconds(20)), 0) << top->output();
  int walked = 0;
  for (std::string line; std::getline(lines, line);) {
    SCOPED_TRACE(line);
    std::vector<std::string> args;
    std::istringstream words(line);
    for (std::string w; words >> w;) args.push_back(w);
    ASSERT_FALSE(args.empty());
    if (args.size() == 1) {
      EXPECT_NE(top->output().find("\n  " + args[0] + " "), std::string::npos) << top->output();
    }
    for (const char* help : {"--help", "-h"}) {
      std::vector<std::string> call = args;
      if (args.size() == 2) call.push_back("SOMETHING");  // an argument before the flag changes nothing
      call.push_back(help);
      auto run = Ddslam(call);
      ASSERT_EQ(run->WaitForExit(seconds(20)), 0) << run->output();
      EXPECT_EQ(run->output().rfind("usage: ddslam " + line, 0), 0u) << run->output();
    }
    ++walked;
  }
  EXPECT_GE(walked, 24);  // 9 verbs, 15 sub-verbs today
}

TEST(TopicCli, ListAndEchoReadAFastDdsPublisherFromCyclone) {
  const std::string domain = "dds.domain_id=150";
  ChildProcess publisher({BinPath("ddslam_scan_peer"), "--set", "dds.vendor=fastdds", "--set", domain, "--set",
                          "peer.count=100000", "--set", "peer.rate_hz=40", "--set", "peer.beams=4", "--set",
                          "peer.subscribers=0", "--set", "peer.linger_for=2", "--set", "peer.timeout_s=30"});
  auto list = Ddslam({"topic", "list", "--wait-s", "3", "--set", "dds.vendor=cyclonedds", "--set", domain});
  ASSERT_EQ(list->WaitForExit(seconds(20)), 0) << list->output();
  EXPECT_NE(list->output().find("/scan [sensor_msgs/msg/LaserScan] 1 publisher"), std::string::npos) << list->output();
  EXPECT_EQ(list->output().find("DCPS"), std::string::npos) << list->output();

  // hz and echo run at the same time: the publisher leaves once both came and went.
  auto hz = Ddslam({"topic", "hz", "/scan", "--count", "120", "--set", "dds.vendor=fastdds", "--set", domain});
  ASSERT_NE(hz->WaitForLine("average rate", seconds(20)), "") << hz->output();
  auto echo = Ddslam({"topic", "echo", "/scan", "--once", "--set", "dds.vendor=cyclonedds", "--set", domain});
  ASSERT_EQ(echo->WaitForExit(seconds(20)), 0) << echo->output();
  const std::string& out = echo->output();
  EXPECT_NE(out.find("header:\n  stamp:\n    sec: "), std::string::npos) << out;
  EXPECT_NE(out.find("  frame_id: laser\n"), std::string::npos) << out;
  EXPECT_NE(out.find("range_max: 30.0\n"), std::string::npos) << out;
  EXPECT_NE(out.find("ranges:\n- "), std::string::npos) << out;
  EXPECT_NE(out.find("\n---\n"), std::string::npos) << out;
  ASSERT_EQ(hz->WaitForExit(seconds(20)), 0) << hz->output();
  // The publisher runs at 40 Hz: the reported rate must be near it. The band is wide (a shared, loaded
  // machine delays arrivals) but excludes the errors a wrong computation gives (x2, /2, per-ms).
  const std::string& rates = hz->output();
  const size_t at = rates.rfind("average rate: ");
  ASSERT_NE(at, std::string::npos) << rates;
  const double hz_value = std::stod(rates.substr(at + 14));
  EXPECT_GT(hz_value, 25.0) << rates;
  EXPECT_LT(hz_value, 60.0) << rates;
  EXPECT_NE(rates.find("size: mean 76 B"), std::string::npos) << rates;
  EXPECT_EQ(publisher.WaitForExit(seconds(40)), 0) << publisher.output();
}

class ConfigErrors : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const std::string path =
        ::testing::TempDir() + "cfg_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
    std::ofstream(path) << text;
    return path;
  }
  // Runs a real process with the file and returns (exit code, output).
  std::pair<int, std::string> Run(const std::vector<std::string>& args) {
    auto p = Ddslam(args);
    const int code = p->WaitForExit(seconds(20));
    return {code, p->output()};
  }
};

TEST_F(ConfigErrors, UnknownKey) {
  const std::string path = Write("dds:\n  vendor: fastdds\n  vendr: cyclonedds\n");
  const auto [code, out] = Run({"topic", "list", "--config", path});
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find(path + ":3: unknown key 'dds.vendr'"), std::string::npos) << out;
}

TEST_F(ConfigErrors, WrongType) {
  const std::string path = Write("dds:\n  domain_id: seven\n");
  const auto [code, out] = Run({"topic", "list", "--config", path});
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find(path + ":2: dds.domain_id: expected a whole number, got 'seven'"), std::string::npos) << out;
}

TEST_F(ConfigErrors, OutOfRange) {
  const std::string path = Write("dds:\n  domain_id: 500\n");
  const auto [code, out] = Run({"topic", "list", "--config", path});
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find(path + ":2: dds.domain_id: must be in [0, 232], got 500"), std::string::npos) << out;
}

TEST_F(ConfigErrors, BadChoiceFromSet) {
  const auto [code, out] = Run({"topic", "list", "--set", "dds.vendor=opendds"});
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("dds.vendor: expected one of cyclonedds, fastdds, got 'opendds'"), std::string::npos) << out;
}

// A driver's timing named and the timing keys set as well: which one is meant is not guessed.
TEST_F(ConfigErrors, ADriversBeamTimingWithTheTimingKeysSetIsRefused) {
  const std::string path = Write("lidar_ingest:\n  beam_timing:\n    driver: auto\n    sweep_s: 0.1\n");
  ChildProcess check({BinPath("lidar_ingest"), "--config", SourcePath("config/lidar_ingest.yaml"), "--config", path,
                      "--check-config"});
  EXPECT_EQ(check.WaitForExit(seconds(20)), 2);
  EXPECT_NE(check.output().find("lidar_ingest.beam_timing.driver: names a driver's timing: sweep_s, "
                                "reverse_chronological and stamped_at_last_beam must be left unset"),
            std::string::npos)
      << check.output();
  ChildProcess profile({BinPath("lidar_ingest"), "--config", SourcePath("config/lidar_ingest.yaml"), "--config",
                        SourcePath("config/lidar_timing/auto.yaml"), "--check-config"});
  EXPECT_EQ(profile.WaitForExit(seconds(20)), 0) << profile.output();
}

TEST_F(ConfigErrors, MissingFile) {
  const auto [code, out] = Run({"topic", "list", "--config", "/nonexistent/ddslam.yaml"});
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("/nonexistent/ddslam.yaml: cannot open the configuration file"), std::string::npos) << out;
}

}  // namespace
}  // namespace ddslam::testing

namespace ddslam::testing {
namespace {

TEST(ArucoCli, DetectPrintsTheIdsAndWithACalibrationTheirRangeAndBearing) {
  ChildProcess plain({BinPath("ddslam"), "aruco", "detect", SourcePath("tests/data/aruco/singlemarkersoriginal.jpg")});
  ASSERT_EQ(plain.WaitForExit(std::chrono::seconds(30)), 0) << plain.output();
  EXPECT_NE(plain.output().find("6 markers"), std::string::npos) << plain.output();
  for (const char* id : {"id   23", "id   40", "id   62", "id   98", "id  124", "id  203"}) {
    EXPECT_NE(plain.output().find(id), std::string::npos) << id << "\n" << plain.output();
  }
  EXPECT_EQ(plain.output().find("range"), std::string::npos);  // no calibration: no range
  ChildProcess calibrated({BinPath("ddslam"), "aruco", "detect",
                           SourcePath("tests/data/aruco/singlemarkersoriginal.jpg"), "--calibration",
                           SourcePath("tests/data/aruco/tutorial_camera_params.yml"), "--marker-size-m", "0.05"});
  ASSERT_EQ(calibrated.WaitForExit(std::chrono::seconds(30)), 0) << calibrated.output();
  EXPECT_NE(calibrated.output().find("id   23  centre (316.1, 198.5) px"), std::string::npos) << calibrated.output();
  EXPECT_NE(calibrated.output().find("range 0.8"), std::string::npos) << calibrated.output();
  // A bare marker image (no white margin of its own) is found too.
  ChildProcess bare({BinPath("ddslam"), "aruco", "detect", SourcePath("tests/data/aruco/marker23.png")});
  ASSERT_EQ(bare.WaitForExit(std::chrono::seconds(30)), 0) << bare.output();
  EXPECT_NE(bare.output().find("1 marker\n  id   23"), std::string::npos) << bare.output();
  // A custom dictionary file: the tutorial's grid board.
  ChildProcess board({BinPath("ddslam"), "aruco", "detect", SourcePath("tests/data/aruco/gboriginal.png"),
                      "--dictionary", SourcePath("tests/data/aruco/tutorial_dict.yml")});
  ASSERT_EQ(board.WaitForExit(std::chrono::seconds(30)), 0) << board.output();
  EXPECT_NE(board.output().find("35 markers"), std::string::npos) << board.output();
}

TEST(ArucoCli, BadInputIsNamedWithItsExitCode) {
  ChildProcess missing({BinPath("ddslam"), "aruco", "detect", "/nonexistent/frame.png"});
  EXPECT_EQ(missing.WaitForExit(std::chrono::seconds(30)), 3);
  EXPECT_NE(missing.output().find("/nonexistent/frame.png"), std::string::npos) << missing.output();
  ChildProcess dictionary({BinPath("ddslam"), "aruco", "detect", SourcePath("tests/data/aruco/marker23.png"),
                           "--dictionary", "DICT_9X9_1"});
  EXPECT_EQ(dictionary.WaitForExit(std::chrono::seconds(30)), 2);
  EXPECT_NE(dictionary.output().find("DICT_9X9_1"), std::string::npos) << dictionary.output();
  ChildProcess calibration({BinPath("ddslam"), "aruco", "detect", SourcePath("tests/data/aruco/marker23.png"),
                            "--calibration", SourcePath("tests/data/aruco/marker23.png")});
  EXPECT_EQ(calibration.WaitForExit(std::chrono::seconds(30)), 3);
  EXPECT_NE(calibration.output().find("marker23.png"), std::string::npos) << calibration.output();
}

}  // namespace
}  // namespace ddslam::testing

namespace ddslam::testing {
namespace {

// A CARMEN log of 40 scans (181 beams over 180 deg, FLASER) taken inside the room [0, 8] x [0, 5]
// along a loop, and TUM files of the true poses and of poses off by `error(k)`.
struct RoomLog {
  std::string log, truth, bent, half;
};

// A planar pose (the test needs no more of the geometry library).
struct Pose {
  double x_m, y_m, yaw_rad;
};

Pose LoopPose(int k) {
  const double t = 2 * M_PI * k / 40;
  return {4 + 2.5 * std::cos(t), 2.5 + 1.2 * std::sin(t), t + M_PI / 2};
}

void WriteTum(std::ofstream& out, double stamp_s, const Pose& p) {
  out << stamp_s << " " << p.x_m << " " << p.y_m << " 0 0 0 " << std::sin(p.yaw_rad / 2) << " "
      << std::cos(p.yaw_rad / 2) << "\n";
}

RoomLog WriteRoomLog(const std::string& name) {
  const std::string base = ::testing::TempDir() + name;
  RoomLog files{base + ".clf", base + "-truth.tum", base + "-bent.tum", base + "-half.tum"};
  std::ofstream log(files.log), truth(files.truth), bent(files.bent), half(files.half);
  for (int k = 0; k < 40; ++k) {
    const Pose p = LoopPose(k);
    log << "FLASER 181";
    for (int i = 0; i < 181; ++i) {
      const double a = p.yaw_rad - M_PI / 2 + M_PI * i / 180, dx = std::cos(a), dy = std::sin(a);
      double range = 1e9;
      if (dx > 1e-9) range = std::min(range, (8 - p.x_m) / dx);
      if (dx < -1e-9) range = std::min(range, -p.x_m / dx);
      if (dy > 1e-9) range = std::min(range, (5 - p.y_m) / dy);
      if (dy < -1e-9) range = std::min(range, -p.y_m / dy);
      log << " " << range;
    }
    const double stamp_s = 100.0 + k;
    for (int i = 0; i < 2; ++i) log << " " << p.x_m << " " << p.y_m << " " << p.yaw_rad;
    log << " " << stamp_s << " host " << stamp_s << "\n";
    WriteTum(truth, stamp_s, p);
    // The second half of the loop drifts away: 5 cm and 1 deg more at every scan.
    const double drift = k < 20 ? 0.0 : (k - 19);
    WriteTum(bent, stamp_s, {p.x_m + 0.05 * drift, p.y_m, p.yaw_rad + 0.0175 * drift});
    if (k < 20) WriteTum(half, stamp_s, p);
  }
  return files;
}

// The mean of `ddslam eval consistency ... --json`, which must exit 0.
double ConsistencyMean(const std::vector<std::string>& args, std::string* output = nullptr) {
  std::vector<std::string> command{BinPath("ddslam"), "eval", "consistency"};
  command.insert(command.end(), args.begin(), args.end());
  command.push_back("--json");
  ChildProcess eval(command);
  EXPECT_EQ(eval.WaitForExit(seconds(60)), 0) << eval.output();
  if (output) *output = eval.output();
  std::smatch m;
  const std::string text = eval.output();
  if (!std::regex_search(text, m, std::regex("\"mean_m\": ([0-9.]+)"))) {
    ADD_FAILURE() << "no mean in: " << text;
    return NAN;
  }
  return std::stod(m[1]);
}

TEST(EvalCli, ConsistencyScoresTheTruePosesOfALogBelowDriftedOnesWithoutAReference) {
  const RoomLog files = WriteRoomLog("consistency_room");
  const double truth_m = ConsistencyMean({files.log, files.truth});
  const double bent_m = ConsistencyMean({files.log, files.bent});
  EXPECT_LT(truth_m, 0.03);
  EXPECT_GT(bent_m, truth_m + 0.02) << "truth " << truth_m << " bent " << bent_m;
  // Scans outside the trajectory's span are left out and counted.
  std::string output;
  ConsistencyMean({files.log, files.half, "--near", "5"}, &output);
  EXPECT_NE(output.find("\"scans\": 20, \"outside\": 20"), std::string::npos) << output;
}

TEST(EvalCli, ConsistencyNamesAMissingFileABadOptionAndATrajectoryThatMissesTheLog) {
  const RoomLog files = WriteRoomLog("consistency_errors");
  ChildProcess missing({BinPath("ddslam"), "eval", "consistency", files.log, "/nonexistent/trajectory.tum"});
  EXPECT_EQ(missing.WaitForExit(seconds(30)), 3);
  EXPECT_NE(missing.output().find("/nonexistent/trajectory.tum"), std::string::npos) << missing.output();
  ChildProcess cap({BinPath("ddslam"), "eval", "consistency", files.log, files.truth, "--cap", "-1"});
  EXPECT_EQ(cap.WaitForExit(seconds(30)), 2);
  EXPECT_NE(cap.output().find("--cap must be"), std::string::npos) << cap.output();
  const std::string elsewhere = ::testing::TempDir() + "consistency_elsewhere.tum";
  std::ofstream(elsewhere) << "5000 0 0 0 0 0 0 1\n5001 1 0 0 0 0 0 1\n";
  ChildProcess disjoint({BinPath("ddslam"), "eval", "consistency", files.log, elsewhere});
  EXPECT_EQ(disjoint.WaitForExit(seconds(30)), 3);
  EXPECT_NE(disjoint.output().find("no pose at any scan stamp"), std::string::npos) << disjoint.output();
  // A bag (here only its magic) is named as one, not misread as a CARMEN log.
  const std::string bag = ::testing::TempDir() + "consistency_bag.mcap";
  std::ofstream(bag, std::ios::binary) << "\x89MCAP0\r\n";
  ChildProcess recording({BinPath("ddslam"), "eval", "consistency", bag, files.truth});
  EXPECT_EQ(recording.WaitForExit(seconds(30)), 3);
  EXPECT_NE(recording.output().find("a rosbag2 recording"), std::string::npos) << recording.output();
}

}  // namespace
}  // namespace ddslam::testing
