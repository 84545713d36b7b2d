// A real dataset through the real process chain, mixing vendors:
//   ddslam replay (Fast DDS) -> lidar_ingest (Fast DDS) + odometry (Cyclone) -> tinyslam (Cyclone),
// lossless end to end: every scan of the first 100 of the Intel log reaches tinySLAM, which starts
// last (a lossless publisher with no subscriber yet waits for one).
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <fstream>
#include <memory>

#include "child_process.hpp"
#include "ddslam_msgs.h"
#include "nav_msgs.h"
#include "runtime/msg_conversions.hpp"
#include "sensor_msgs.h"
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
  ASSERT_NE(odom.WaitForLine("-> /odom", seconds(20)), "") << odom.output();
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

TEST(ReplayPipeline, OutOfOrderStampsAreSortedWhenReadOrSentAsLoggedAndReported) {
  const std::string path = ::testing::TempDir() + "unsorted.clf";
  std::ofstream(path)
      << "FLASER 3 1.0 1.0 1.0 0 0 0 0 0 0 101.0 host 1\nFLASER 3 1.0 1.0 1.0 0 0 0 0 0 0 100.0 host 2\n"
         "FLASER 3 1.0 1.0 1.0 0 0 0 0 0 0 102.0 host 3\n";
  ChildProcess as_is(
      {BinPath("ddslam"), "replay", path, "--quiet", "--rate", "1000", "--file-order", "--set", "dds.domain_id=199"});
  EXPECT_EQ(as_is.WaitForExit(seconds(20)), 0) << as_is.output();
  EXPECT_NE(as_is.output().find("sent /scan_raw 3, /odom_raw 3; failed 0; skipped lines 0; out-of-order stamps 2"),
            std::string::npos)
      << as_is.output();  // the scan and the odometry at 100.0 after 101.0
  // By default a log at rest is read in stamp order, and the reader says what it moved.
  ChildProcess sorted({BinPath("ddslam"), "replay", path, "--quiet", "--rate", "1000", "--set", "dds.domain_id=199"});
  EXPECT_EQ(sorted.WaitForExit(seconds(20)), 0) << sorted.output();
  EXPECT_NE(sorted.output().find("out-of-order stamps 0"), std::string::npos) << sorted.output();
  EXPECT_NE(sorted.output().find("sorted by stamp: 1 scan, 1 odometry record"), std::string::npos) << sorted.output();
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

namespace ddslam::testing {
namespace {

struct MrclamCase {
  std::string replay;
  std::string odometry;
  int domain;
};
void PrintTo(const MrclamCase& c, std::ostream* os) {
  *os << "replay on " << c.replay << ", odometry on " << c.odometry;
}

class MrclamReplay : public ::testing::TestWithParam<MrclamCase> {};

TEST_P(MrclamReplay, VelocitiesAreIntegratedAndSightingsArriveWithTheirStamps) {
  // The crafted five-file dataset: 0.5 m/s for 2 s, then 0.25 rad/s for 2 s; sightings of landmarks
  // 6 and 7 at 101.0 and of 6 at 103.5, of robot 2 at 101.5 (on /robot_sightings); an unknown
  // barcode is dropped by the replay.
  const MrclamCase c = GetParam();
  const std::vector<std::string> qos{"--set", "dds.domain_id=" + std::to_string(c.domain),
                                     "--set", "dds.topic_qos./odom_raw=lossless",
                                     "--set", "dds.topic_qos./odom=lossless",
                                     "--set", "dds.topic_qos./landmarks=lossless"};
  // odometry.input stays auto (config/odometry.yaml): the replay marks the poses "not provided".
  std::vector<std::string> odometry_args{BinPath("odometry"), "--config", SourcePath("config/odometry.yaml"), "--set",
                                         "dds.vendor=" + c.odometry};
  odometry_args.insert(odometry_args.end(), qos.begin(), qos.end());
  ChildProcess odometry(odometry_args);
  ASSERT_NE(odometry.WaitForLine("auto input", seconds(20)), "") << odometry.output();

  transport::TransportConfig tc{transport::Vendor::kCycloneDds, static_cast<uint32_t>(c.domain),
                                transport::Discovery::kLocalhost};
  tc.topic_qos = {{"/odom", transport::QosProfile::kLossless},
                  {"/landmarks", transport::QosProfile::kLossless},
                  {"/robot_sightings", transport::QosProfile::kLossless},
                  {"/ground_truth", transport::QosProfile::kLossless}};
  transport::Node node(tc);
  std::vector<std::pair<double, grid::Pose2>> poses;
  std::vector<ddslam_msgs::msg::dds_::LandmarkObservationArray_> sightings;
  std::vector<geometry_msgs::msg::dds_::PoseStamped_> truth;
  node.Subscribe<geometry_msgs::msg::dds_::PoseStamped_>("/ground_truth", transport::QosProfile::kSensor,
                                                         [&](const auto& m, const auto&) { truth.push_back(m); });
  node.Subscribe<nav_msgs::msg::dds_::Odometry_>(
      "/odom", transport::QosProfile::kSensor, [&](const auto& m, const auto&) {
        poses.emplace_back(msgs::ToSeconds(m.header().stamp()), msgs::ToPose2(m.pose().pose()));
      });
  node.Subscribe<ddslam_msgs::msg::dds_::LandmarkObservationArray_>(
      "/landmarks", transport::QosProfile::kSensor, [&](const auto& m, const auto&) { sightings.push_back(m); });
  std::vector<ddslam_msgs::msg::dds_::LandmarkObservationArray_> robots_seen;
  node.Subscribe<ddslam_msgs::msg::dds_::LandmarkObservationArray_>(
      "/robot_sightings", transport::QosProfile::kSensor,
      [&](const auto& m, const auto&) { robots_seen.push_back(m); });

  std::vector<std::string> replay_args{BinPath("ddslam"),
                                       "replay",
                                       SourcePath("components/datasets/test/data/mrclam_tiny"),
                                       "--lossless",
                                       "--quiet",
                                       "--wait-for",
                                       "/odom_raw,/landmarks,/robot_sightings,/ground_truth",
                                       "--set",
                                       "dds.vendor=" + c.replay,
                                       "--set",
                                       "dds.topic_qos./ground_truth=lossless",
                                       "--set",
                                       "dds.topic_qos./robot_sightings=lossless"};
  replay_args.insert(replay_args.end(), qos.begin(), qos.end());
  ChildProcess replay(replay_args);
  ASSERT_EQ(replay.WaitForExit(seconds(60)), 0) << replay.output();
  EXPECT_NE(replay.output().find("sent /odom_raw 3, /landmarks 2, /robot_sightings 1, /ground_truth 2; failed 0"),
            std::string::npos)
      << replay.output();
  EXPECT_NE(replay.output().find("robot 1: 1 sightings of other robots, sent on robot_sightings; robot 1: dropped 1 "
                                 "sightings of unknown barcodes"),
            std::string::npos)
      << replay.output();
  ASSERT_TRUE(node.SpinUntil(
      [&] { return poses.size() >= 3 && sightings.size() >= 2 && truth.size() >= 2 && robots_seen.size() >= 1; },
      seconds(30)))
      << poses.size() << " poses, " << sightings.size() << " sightings\n"
      << odometry.output();
  EXPECT_DOUBLE_EQ(poses[0].first, 100.0);
  EXPECT_NEAR(poses[1].second.x_m, 1.0, 1e-9);  // 0.5 m/s for 2 s
  EXPECT_DOUBLE_EQ(poses[2].first, 104.0);
  EXPECT_NEAR(poses[2].second.x_m, 1.0, 1e-9);
  EXPECT_NEAR(poses[2].second.yaw_rad, 0.5, 1e-9);  // 0.25 rad/s for 2 s
  ASSERT_EQ(sightings[0].observations().size(), 2u);
  EXPECT_DOUBLE_EQ(msgs::ToSeconds(sightings[0].header().stamp()), 101.0);
  EXPECT_EQ(sightings[0].observations()[1].marker_id(), 7);
  EXPECT_DOUBLE_EQ(sightings[0].observations()[1].range_m(), 3.0);
  EXPECT_DOUBLE_EQ(sightings[1].observations()[0].bearing_rad(), 0.3);
  ASSERT_EQ(robots_seen[0].observations().size(), 1u);
  EXPECT_DOUBLE_EQ(msgs::ToSeconds(robots_seen[0].header().stamp()), 101.5);
  EXPECT_EQ(robots_seen[0].observations()[0].marker_id(), 2);  // barcode 14: robot 2
  EXPECT_DOUBLE_EQ(robots_seen[0].observations()[0].range_m(), 1.0);
  // The motion capture, as recorded (frame `world`).
  EXPECT_EQ(truth[1].header().frame_id(), "world");
  EXPECT_NEAR(msgs::ToPose2(truth[1].pose()).yaw_rad, 0.5, 1e-9);
  odometry.Signal(SIGINT);
  EXPECT_EQ(odometry.WaitForExit(seconds(20)), 0) << odometry.output();
  EXPECT_NE(odometry.output().find("input: auto -> velocity"), std::string::npos) << odometry.output();
}

INSTANTIATE_TEST_SUITE_P(Vendors, MrclamReplay,
                         ::testing::Values(MrclamCase{"cyclonedds", "fastdds", 182},
                                           MrclamCase{"fastdds", "cyclonedds", 183}),
                         [](const auto& param_info) {
                           return "replay_" + param_info.param.replay + "_odometry_" + param_info.param.odometry;
                         });

}  // namespace
}  // namespace ddslam::testing

namespace ddslam::testing {
namespace {

// Which vendor replays and which runs the front ends, on a domain of the case's own.
struct FrontEndCase {
  std::string replay;
  std::string front_ends;
  int domain;
};
void PrintTo(const FrontEndCase& c, std::ostream* os) {
  *os << "replay on " << c.replay << ", lidar_ingest and odometry on " << c.front_ends;
}
std::string FrontEndCaseName(const ::testing::TestParamInfo<FrontEndCase>& info) {
  return "replay_" + info.param.replay + "_front_ends_" + info.param.front_ends;
}

// lidar_ingest and odometry (with `odometry_sets`) on the case's vendor, lossless on `topics`, and
// this test's own subscriber collecting what they publish on /scan and /odom.
class FrontEndRig {
 public:
  FrontEndRig(const FrontEndCase& c, const std::vector<std::string>& odometry_sets,
              const std::vector<std::string>& topics)
      : case_(c) {
    qos_ = {"--set", "dds.domain_id=" + std::to_string(c.domain)};
    for (const auto& t : topics) qos_.insert(qos_.end(), {"--set", "dds.topic_qos." + t + "=lossless"});
    std::vector<std::string> odometry{BinPath("odometry"), "--config", SourcePath("config/odometry.yaml"), "--set",
                                      "dds.vendor=" + c.front_ends};
    for (const auto& set : odometry_sets) odometry.insert(odometry.end(), {"--set", set});
    odometry_ = std::make_unique<ChildProcess>(WithQos(odometry));
    lidar_ = std::make_unique<ChildProcess>(
        WithQos({BinPath("lidar_ingest"), "--config", SourcePath("config/lidar_ingest.yaml"), "--set",
                 "dds.vendor=" + c.front_ends}));
    transport::TransportConfig tc{transport::Vendor::kCycloneDds, static_cast<uint32_t>(c.domain),
                                  transport::Discovery::kLocalhost};
    tc.topic_qos = {{"/odom", transport::QosProfile::kLossless}, {"/scan", transport::QosProfile::kLossless}};
    node_ = std::make_unique<transport::Node>(tc);
    node_->Subscribe<nav_msgs::msg::dds_::Odometry_>("/odom", transport::QosProfile::kSensor,
                                                     [this](const auto& m, const auto&) { poses.push_back(m); });
    node_->Subscribe<sensor_msgs::msg::dds_::LaserScan_>("/scan", transport::QosProfile::kSensor,
                                                         [this](const auto& m, const auto&) { scans.push_back(m); });
  }

  std::vector<std::string> WithQos(std::vector<std::string> args) const {
    args.insert(args.end(), qos_.begin(), qos_.end());
    return args;
  }
  // Both front ends said they are running.
  ::testing::AssertionResult Started(const std::string& odometry_line) {
    if (odometry_->WaitForLine(odometry_line, std::chrono::seconds(20)).empty()) {
      return ::testing::AssertionFailure() << odometry_->output();
    }
    if (lidar_->WaitForLine("forwarding", std::chrono::seconds(20)).empty()) {
      return ::testing::AssertionFailure() << lidar_->output();
    }
    return ::testing::AssertionSuccess();
  }
  // Replays `fixture` losslessly from the replay vendor; its output.
  ::testing::AssertionResult Replay(const std::string& fixture, std::string& output) {
    ChildProcess replay(WithQos({BinPath("ddslam"), "replay", SourcePath(fixture), "--lossless", "--quiet", "--set",
                                 "dds.vendor=" + case_.replay}));
    const int code = replay.WaitForExit(std::chrono::seconds(60));
    output = replay.output();
    if (code != 0) return ::testing::AssertionFailure() << "replay exited with " << code << ": " << output;
    return ::testing::AssertionSuccess();
  }
  ::testing::AssertionResult Received(size_t n_poses, size_t n_scans) {
    if (node_->SpinUntil([&] { return poses.size() >= n_poses && scans.size() >= n_scans; },
                         std::chrono::seconds(30))) {
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << poses.size() << " poses, " << scans.size() << " scans\n"
                                         << odometry_->output() << lidar_->output();
  }
  // Stops both front ends; each must exit cleanly.
  void Stop() {
    for (ChildProcess* p : {odometry_.get(), lidar_.get()}) {
      p->Signal(SIGINT);
      EXPECT_EQ(p->WaitForExit(std::chrono::seconds(20)), 0) << p->output();
    }
  }
  transport::Node& node() { return *node_; }
  ChildProcess& odometry() { return *odometry_; }

  std::vector<nav_msgs::msg::dds_::Odometry_> poses;
  std::vector<sensor_msgs::msg::dds_::LaserScan_> scans;

 private:
  FrontEndCase case_;
  std::vector<std::string> qos_;
  std::unique_ptr<ChildProcess> odometry_, lidar_;
  std::unique_ptr<transport::Node> node_;
};

class CoreslamReplay : public ::testing::TestWithParam<FrontEndCase> {};

TEST_P(CoreslamReplay, WheelTicksBecomeOdometryAndScansKeepTheirRanges) {
  // The crafted three-line log: the wheels turn once each (2 pi 0.077 m straight) across the 32-bit
  // counter wrap, then 500 ticks in opposite directions (a turn on the spot of 2 x 500 x per-tick / axle);
  // beam 0 has no return, beam 1 an error code, beam i 1000 + i mm otherwise.
  // odometry.input stays auto: the JointStates decide.
  FrontEndRig rig(GetParam(), {}, {"/joint_states", "/scan_raw", "/odom", "/scan"});
  ASSERT_TRUE(rig.Started("auto input"));
  std::string output;
  ASSERT_TRUE(rig.Replay("components/datasets/test/data/coreslam_tiny.dat", output));
  EXPECT_NE(output.find("sent /scan_raw 3, /joint_states 3; failed 0"), std::string::npos) << output;
  ASSERT_TRUE(rig.Received(3, 3));
  const auto& poses = rig.poses;
  const auto& scans = rig.scans;
  const double per_tick_m = 2 * M_PI * 0.077 / 2000;
  EXPECT_DOUBLE_EQ(msgs::ToSeconds(poses[1].header().stamp()), 1.1);
  EXPECT_NEAR(msgs::ToPose2(poses[1].pose().pose()).x_m, 2000 * per_tick_m, 1e-9);
  EXPECT_NEAR(poses[1].twist().twist().linear().x(), 2000 * per_tick_m / 0.1, 1e-6);
  const grid::Pose2 turned = msgs::ToPose2(poses[2].pose().pose());
  EXPECT_NEAR(turned.x_m, 2000 * per_tick_m, 1e-9);
  EXPECT_NEAR(turned.yaw_rad, 2 * 500 * per_tick_m / 0.33, 1e-9);
  EXPECT_EQ(poses[2].child_frame_id(), "base_link");
  EXPECT_DOUBLE_EQ(poses[2].pose().covariance()[35], 0.0025);  // from config/odometry.yaml
  EXPECT_DOUBLE_EQ(msgs::ToSeconds(scans[2].header().stamp()), 1.2);
  ASSERT_EQ(scans[0].ranges().size(), 682u);
  EXPECT_TRUE(std::isinf(scans[0].ranges()[0]) && scans[0].ranges()[0] > 0);
  EXPECT_TRUE(std::isnan(scans[0].ranges()[1]));
  EXPECT_FLOAT_EQ(scans[0].ranges()[2], 1.002f);
  EXPECT_NEAR(scans[0].angle_min(), -120.0 * M_PI / 180, 1e-6);
  rig.Stop();
  EXPECT_NE(rig.odometry().output().find("input: auto -> wheel_ticks"), std::string::npos) << rig.odometry().output();
}

INSTANTIATE_TEST_SUITE_P(Vendors, CoreslamReplay,
                         ::testing::Values(FrontEndCase{"cyclonedds", "fastdds", 186},
                                           FrontEndCase{"fastdds", "cyclonedds", 187}),
                         FrontEndCaseName);

TEST(WheelTicks, MalformedJointStatesAreDroppedAndCounted) {
  // Straight to the odometry process's wheel_ticks input: a good reading, five bad ones (a wheel
  // missing, names and positions of different lengths, a NaN, a fractional tick count, a stamp
  // going back), then a good one 1000 ticks on: two poses come out, the second 1000 ticks ahead.
  FrontEndRig rig({"cyclonedds", "fastdds", 178}, {"odometry.input=wheel_ticks"}, {"/joint_states", "/odom", "/scan"});
  ASSERT_TRUE(rig.Started("integrating wheel_ticks from /joint_states"));
  transport::TransportConfig tc{transport::Vendor::kCycloneDds, 178, transport::Discovery::kLocalhost};
  tc.topic_qos = {{"/joint_states", transport::QosProfile::kLossless}};
  transport::Node driver(tc);
  auto joints =
      driver.CreatePublisher<sensor_msgs::msg::dds_::JointState_>("/joint_states", transport::QosProfile::kSensor);
  ASSERT_TRUE(driver.SpinUntil([&] { return joints->MatchedCount() > 0; }, std::chrono::seconds(20)));
  const auto reading = [](double stamp_s, std::vector<std::string> names, std::vector<double> positions) {
    sensor_msgs::msg::dds_::JointState_ m;
    m.header().stamp(msgs::ToTime(stamp_s));
    m.name(std::move(names));
    m.position(std::move(positions));
    return m;
  };
  const std::vector<std::string> wheels{"wheel_left_joint", "wheel_right_joint"};
  ASSERT_TRUE(joints->Publish(reading(1.0, wheels, {100, 200})));
  ASSERT_TRUE(joints->Publish(reading(1.1, {"wheel_left_joint"}, {150})));
  ASSERT_TRUE(joints->Publish(reading(1.2, wheels, {150})));
  ASSERT_TRUE(joints->Publish(reading(1.3, wheels, {std::nan(""), 250})));
  ASSERT_TRUE(joints->Publish(reading(1.4, wheels, {150.5, 250})));
  ASSERT_TRUE(joints->Publish(reading(0.5, wheels, {150, 250})));
  ASSERT_TRUE(joints->Publish(reading(2.0, wheels, {1100, 1200})));
  ASSERT_TRUE(joints->WaitForAcknowledgments(std::chrono::seconds(20)));
  ASSERT_TRUE(rig.Received(2, 0));
  EXPECT_NEAR(msgs::ToPose2(rig.poses[1].pose().pose()).x_m, 1000 * 2 * M_PI * 0.077 / 2000, 1e-9);
  EXPECT_DOUBLE_EQ(msgs::ToSeconds(rig.poses[1].header().stamp()), 2.0);
  rig.Stop();
  EXPECT_EQ(rig.poses.size(), 2u);
  EXPECT_NE(rig.odometry().output().find("forwarded 2 odometry messages, dropped 5"), std::string::npos)
      << rig.odometry().output();
  EXPECT_NE(rig.odometry().output().find("no wheel_right_joint joint"), std::string::npos) << rig.odometry().output();
}

class CarmenReplay : public ::testing::TestWithParam<FrontEndCase> {};

TEST_P(CarmenReplay, ScansAndOdometryArriveWithTheirValuesAndStamps) {
  // The crafted log: FLASER at 10.0 s (ranges 1, 2, 60 -> +Inf beyond the 50 m SICK range, 3.5) and
  // 11.0 s with their odometry poses, an ODOM line at 10.5 s; through lidar_ingest and the odometry
  // pass-through.
  FrontEndRig rig(GetParam(), {}, {"/odom_raw", "/scan_raw", "/odom", "/scan"});
  ASSERT_TRUE(rig.Started("auto input"));
  std::string output;
  ASSERT_TRUE(rig.Replay("components/datasets/test/data/carmen_tiny.clf", output));
  EXPECT_NE(output.find("sent /scan_raw 2, /odom_raw 3; failed 0"), std::string::npos) << output;
  ASSERT_TRUE(rig.Received(3, 2));
  const auto& poses = rig.poses;
  const auto& scans = rig.scans;
  EXPECT_DOUBLE_EQ(msgs::ToSeconds(poses[1].header().stamp()), 10.5);
  const grid::Pose2 second = msgs::ToPose2(poses[1].pose().pose());
  EXPECT_NEAR(second.x_m, 0.75, 1e-9);
  EXPECT_NEAR(second.yaw_rad, 0.2, 1e-9);
  EXPECT_NEAR(msgs::ToPose2(poses[2].pose().pose()).x_m, 1.0, 1e-9);
  ASSERT_EQ(scans[0].ranges().size(), 4u);
  EXPECT_DOUBLE_EQ(msgs::ToSeconds(scans[0].header().stamp()), 10.0);
  EXPECT_FLOAT_EQ(scans[0].ranges()[1], 2.0f);
  EXPECT_TRUE(std::isinf(scans[0].ranges()[2]));
  EXPECT_FLOAT_EQ(scans[1].ranges()[3], 4.0f);
  EXPECT_DOUBLE_EQ(msgs::ToSeconds(scans[1].header().stamp()), 11.0);
  EXPECT_NEAR(scans[0].angle_min(), -M_PI / 2, 1e-6);
  rig.Stop();
  EXPECT_NE(rig.odometry().output().find("input: auto -> passthrough"), std::string::npos) << rig.odometry().output();
}

INSTANTIATE_TEST_SUITE_P(Vendors, CarmenReplay,
                         ::testing::Values(FrontEndCase{"cyclonedds", "fastdds", 176},
                                           FrontEndCase{"fastdds", "cyclonedds", 177}),
                         FrontEndCaseName);

}  // namespace
}  // namespace ddslam::testing
