// rosbag2 and MCAP end to end: `ddslam run --record` writes an MCAP file that the reference
// TypeScript reader (@mcap/core, run by node) reads whole with every CRC; replaying the recording
// (on the other vendor), a copy the reference writer laid out its own way, and a sqlite3 bag made
// from it all give the run's trajectory byte for byte. Topic choice, odometry from /tf, unknown
// types, cut-off files and bags without scans; `ddslam record` stopped by Ctrl-C leaves a valid file.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "child_process.hpp"
#include "grid/map_io.hpp"
#include "nav_msgs.h"
#include "rosbag/bag_reader.hpp"
#include "rosbag/mcap_reader.hpp"
#include "rosbag/mcap_writer.hpp"
#include "runtime/msg_conversions.hpp"
#include "sensor_msgs.h"
#include "temp_files.hpp"
#include "tf2_msgs.h"
#include "transport/cdr.hpp"

namespace ddslam::testing {
namespace {

using namespace std::chrono;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string MakeTempDir(const std::string& name) { return test_files::MakeUniqueTempDir(name); }

// Runs a node checker from tools/node; its JSON output parsed (yaml-cpp reads JSON).
YAML::Node RunNodeScript(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"/usr/bin/env", "node"};  // node from PATH
  for (const auto& a : args) argv.push_back(a);
  ChildProcess node(argv);
  const int code = node.WaitForExit(seconds(120));
  EXPECT_EQ(code, 0) << node.output();
  if (code != 0) return YAML::Node();
  const std::string out = node.output();
  return YAML::Load(out.substr(out.find('{')));
}

// `ddslam run DATASET` into `out` on `vendor`; returns the exit code (output kept in `log`). These
// cases test the recorder and the bag readers, not the backend: loop closure, whose background
// optimisations are most of an Intel run's time under the sanitizers, is off (tinyslam runs).
int RunDdslam(const std::string& dataset, const std::string& out, const std::string& vendor, int domain,
              std::string& log, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv{BinPath("ddslam"), "run", dataset, "--out", out, "--vendor", vendor};
  argv.insert(argv.end(), extra.begin(), extra.end());
  if (std::find(argv.begin(), argv.end(), "fastslam") == argv.end()) {
    argv.insert(argv.end(), {"--set", "tinyslam.loop_closure.enabled=false"});
  }
  ChildProcess run(argv, {{"DDSLAM_DOMAIN_ID", std::to_string(domain)}});
  const int code = run.WaitForExit(seconds(240));
  log = run.output() + ReadText(out + "/processes.log");
  return code;
}

// One recorded run of the Intel log shared by the suite.
class RosbagRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(MakeTempDir("ddslam_rosbag"));
    std::string log;
    code_ = RunDdslam(SourcePath("tests/data/carmen/intel.clf.gz"), *dir_ + "/recorded", "cyclonedds", 116, log,
                      {"--record"});
    log_ = new std::string(log);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);  // the recording and the runs from it (about 180 MB)
    delete dir_;
    delete log_;
  }
  void SetUp() override { ASSERT_EQ(code_, 0) << *log_; }
  static std::string Recording() { return *dir_ + "/recorded/run.mcap"; }
  static std::string Trajectory() { return ReadText(*dir_ + "/recorded/trajectory.tum"); }

  // `ddslam run` of a bag gives the recorded run's trajectory exactly.
  static void ExpectSameTrajectory(const std::string& bag, const std::string& name, const std::string& vendor,
                                   int domain, const std::vector<std::string>& extra = {}) {
    const std::string out = *dir_ + "/" + name;
    std::string log;
    ASSERT_EQ(RunDdslam(bag, out, vendor, domain, log, extra), 0) << log;
    EXPECT_NE(log.find("910 processed of 910"), std::string::npos) << log;
    const std::string replayed = ReadText(out + "/trajectory.tum");
    EXPECT_FALSE(replayed.empty());
    EXPECT_TRUE(replayed == Trajectory()) << name << ": the trajectory differs from the recorded run's";
  }

  static std::string* dir_;
  static std::string* log_;
  static int code_;
};
std::string* RosbagRun::dir_ = nullptr;
std::string* RosbagRun::log_ = nullptr;
int RosbagRun::code_ = -1;

TEST_F(RosbagRun, TheReferenceReaderReadsEveryRecordAndCrcOfTheRecording) {
  const YAML::Node check = RunNodeScript({SourcePath("tools/node/mcap_check.mjs"), Recording()});
  ASSERT_TRUE(check.IsMap());
  EXPECT_EQ(check["profile"].as<std::string>(), "ros2");
  EXPECT_TRUE(check["crcs"]["ok"].as<bool>()) << check["crcs"];
  EXPECT_EQ(check["topics"]["/scan_raw"]["messages"].as<int>(), 910);
  EXPECT_EQ(check["topics"]["/odom_raw"]["messages"].as<int>(), 910);
  EXPECT_EQ(check["topics"]["/scan_raw"]["messageEncoding"].as<std::string>(), "cdr");
  EXPECT_NE(
      check["topics"]["/scan_raw"]["metadata"]["offered_qos_profiles"].as<std::string>().find("reliability: reliable"),
      std::string::npos);
  EXPECT_GE(check["topics"]["/pose"]["messages"].as<int>(), 900);  // outputs found through discovery
  EXPECT_GE(check["topics"]["/map"]["messages"].as<int>(), 1);
  EXPECT_GE(check["topics"]["/tf_static"]["messages"].as<int>(), 1);
  // The ros2msg schema: the type's fields, then its dependencies.
  const std::string scan = check["schemas"]["sensor_msgs/msg/LaserScan"]["text"].as<std::string>();
  EXPECT_EQ(check["schemas"]["sensor_msgs/msg/LaserScan"]["encoding"].as<std::string>(), "ros2msg");
  EXPECT_EQ(scan.rfind("std_msgs/Header header\nfloat32 angle_min\n", 0), 0u) << scan;
  EXPECT_NE(scan.find("float32[] ranges\n"), std::string::npos) << scan;
  EXPECT_NE(scan.find(std::string(80, '=') + "\nMSG: std_msgs/Header\n"), std::string::npos) << scan;
  EXPECT_NE(scan.find("MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"), std::string::npos) << scan;
  // Indexed: the summary's statistics and the index give every message.
  const int messages = check["indexed"]["messages"].as<int>();
  EXPECT_EQ(messages, check["indexed"]["statisticsMessages"].as<int>());
  EXPECT_EQ(messages, check["records"]["Message"].as<int>());
  EXPECT_EQ(check["indexed"]["chunkIndexes"].as<int>(), check["records"]["Chunk"].as<int>());
  EXPECT_EQ(check["compressions"][0].as<std::string>(), "zstd");
}

TEST_F(RosbagRun, ReplayingTheRecordingOnTheOtherVendorGivesTheSameTrajectory) {
  ExpectSameTrajectory(Recording(), "replayed", "fastdds", 117);
}

TEST_F(RosbagRun, BagsTheReferenceWriterLaidOutGiveTheSameTrajectory) {
  const std::string chunked = *dir_ + "/rewritten_zstd.mcap", flat = *dir_ + "/rewritten_flat.mcap";
  RunNodeScript({SourcePath("tools/node/mcap_rewrite.mjs"), Recording(), chunked, "--compression", "zstd"});
  RunNodeScript({SourcePath("tools/node/mcap_rewrite.mjs"), Recording(), flat, "--compression", "none", "--unchunked",
                 "--no-index"});
  ExpectSameTrajectory(chunked, "rewritten_zstd", "cyclonedds", 118);
  ExpectSameTrajectory(flat, "rewritten_flat", "cyclonedds", 118);
}

// A program's output, its exit code asserted.
std::string RunTool(const std::vector<std::string>& argv) {
  ChildProcess tool(argv);
  EXPECT_EQ(tool.WaitForExit(seconds(120)), 0) << tool.output();
  return tool.output();
}

TEST_F(RosbagRun, AROS1BagPython3RosbagWroteFromTheRecordingGivesTheSameTrajectory) {
  // The recording to a ROS 1 bag by the project's writer (bz2 chunks); python3-rosbag reads it
  // whole, each message deserialized by the class genpy builds from the bag's own definition, and
  // writes it again with its own writer (lz4); the run of that bag is the recorded run.
  const std::string ours = *dir_ + "/exported.bag", theirs = *dir_ + "/rewritten.bag";
  RunTool({BinPath("ddslam_ros1_export"), Recording(), ours, "bz2"});
  const std::string listed =
      RunTool({"/usr/bin/python3", SourcePath("tests/support/ros1_bag_rewrite.py"), ours, theirs, "lz4"});
  EXPECT_NE(listed.find("/scan_raw sensor_msgs/LaserScan 90c7ef2dc6895d81024acba2ac42f369 910"), std::string::npos)
      << listed;
  EXPECT_NE(listed.find("/odom_raw nav_msgs/Odometry cd5e73d190d741a2f92e81eda573aca7"), std::string::npos) << listed;
  EXPECT_NE(listed.find("/tf_static tf2_msgs/TFMessage 94810edda583a504dfda3829e70d7eec"), std::string::npos) << listed;
  ExpectSameTrajectory(theirs, "ros1_rewritten", "cyclonedds", 119);
}

// A world with an IMU (config/sim/room_imu.yaml) recorded by `ddslam run --record`, exported to a
// ROS 1 bag and written again by python3-rosbag (the reference writer, its Imu class built from the
// bag's definition): the ROS 1 bag maps exactly as the rosbag2 recording does, its IMU included
// (the odometry process's heading from the gyro, odometry.imu.use rate).
TEST(Ros1BagRun, AWorldWithAnImuWrittenByPython3RosbagMapsAsItsRecordingDoes) {
  const std::string dir = MakeTempDir("ddslam_ros1_imu");
  std::string log;
  ASSERT_EQ(RunDdslam(SourcePath("config/sim/room_imu.yaml"), dir + "/world", "cyclonedds", 138, log, {"--record"}), 0)
      << log;
  const std::string recording = dir + "/world/run.mcap", ours = dir + "/exported.bag", theirs = dir + "/rewritten.bag";
  RunTool({BinPath("ddslam_ros1_export"), recording, ours, "bz2"});
  const std::string listed =
      RunTool({"/usr/bin/python3", SourcePath("tests/support/ros1_bag_rewrite.py"), ours, theirs, "lz4"});
  EXPECT_NE(listed.find("/imu sensor_msgs/Imu 6a62c6daae103f4ff57a132d6f95cec2 15005"), std::string::npos) << listed;
  EXPECT_NE(listed.find("/odom_raw nav_msgs/Odometry cd5e73d190d741a2f92e81eda573aca7 3001"), std::string::npos)
      << listed;
  ASSERT_EQ(RunDdslam(recording, dir + "/rosbag2", "cyclonedds", 138, log), 0) << log;
  EXPECT_NE(log.find("IMU from /imu (15005)"), std::string::npos) << log;
  EXPECT_NE(log.find("the IMU's gyro gives /odom its heading"), std::string::npos) << log;
  ASSERT_EQ(RunDdslam(theirs, dir + "/ros1", "fastdds", 139, log), 0) << log;
  EXPECT_NE(log.find("IMU from /imu (15005)"), std::string::npos) << log;
  const std::string from_rosbag2 = ReadText(dir + "/rosbag2/trajectory.tum");
  EXPECT_FALSE(from_rosbag2.empty());
  EXPECT_TRUE(ReadText(dir + "/ros1/trajectory.tum") == from_rosbag2) << "the ROS 1 bag maps otherwise";
  std::filesystem::remove_all(dir);
}

// The payloads of one topic in a recording, in order.
std::vector<std::vector<uint8_t>> Payloads(const std::string& path, const std::string& topic) {
  rosbag::McapReader reader(path);
  std::vector<std::vector<uint8_t>> out;
  while (auto m = reader.Next())
    if (reader.FindChannel(m->channel_id)->topic == topic) out.push_back(std::move(m->data));
  return out;
}

TEST_F(RosbagRun, AReplayedRecordingForwardsTheRecordedBytesUnchanged) {
  const std::string out = *dir_ + "/forwarded";
  std::string log;
  ASSERT_EQ(RunDdslam(Recording(), out, "cyclonedds", 117, log, {"--record"}), 0) << log;
  for (const std::string topic : {"/scan_raw", "/odom_raw"}) {
    const auto recorded = Payloads(Recording(), topic), forwarded = Payloads(out + "/run.mcap", topic);
    EXPECT_EQ(recorded.size(), 910u) << topic;
    EXPECT_TRUE(forwarded == recorded) << topic << ": the replay did not send the recorded bytes";
  }
}

// The recording's messages as rosbag2's sqlite3 storage (Humble's tables) keeps them.
TEST_F(RosbagRun, ASqlite3BagDirectoryGivesTheSameTrajectory) {
  const std::string bag = *dir_ + "/humble_bag";
  ASSERT_EQ(::mkdir(bag.c_str(), 0755), 0);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((bag + "/humble_bag_0.db3").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
                         "serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL);"
                         "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,"
                         "timestamp INTEGER NOT NULL,data BLOB NOT NULL);BEGIN;",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_stmt* insert = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id,timestamp,data) VALUES(?,?,?)", -1, &insert, nullptr),
            SQLITE_OK);
  rosbag::McapReader reader(Recording());
  std::set<uint16_t> written_topics;
  size_t rows = 0;
  while (auto m = reader.Next()) {
    const rosbag::mcap::Channel& c = *reader.FindChannel(m->channel_id);
    if (written_topics.insert(c.id).second) {
      const std::string sql = "INSERT INTO topics VALUES(" + std::to_string(c.id + 1) + ",'" + c.topic + "','" +
                              reader.FindSchema(c.schema_id)->name + "','cdr','')";
      ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sql;
    }
    sqlite3_bind_int(insert, 1, c.id + 1);
    sqlite3_bind_int64(insert, 2, static_cast<int64_t>(m->log_time_ns));
    sqlite3_bind_blob(insert, 3, m->data.data(), static_cast<int>(m->data.size()), SQLITE_TRANSIENT);
    ASSERT_EQ(sqlite3_step(insert), SQLITE_DONE);
    sqlite3_reset(insert);
    ++rows;
  }
  sqlite3_finalize(insert);
  ASSERT_EQ(sqlite3_exec(db, "COMMIT;", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  EXPECT_GT(rows, 1820u);
  std::ofstream(bag + "/metadata.yaml")
      << "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
         "  relative_file_paths:\n    - humble_bag_0.db3\n  compression_format: \"\"\n";
  ExpectSameTrajectory(bag, "sqlite", "cyclonedds", 119);
}

// A bag as a TurtleBot3 records it: /scan, odometry only on /tf (odom -> base_link), and a topic
// of a type ddslam does not know.
TEST_F(RosbagRun, ChoosesTheScanTopicByTypeTakesOdometryFromTfAndNamesUnknownTypes) {
  const std::string bag = *dir_ + "/robot_like.mcap";
  {
    rosbag::McapReader reader(Recording());
    rosbag::McapWriter writer(bag);
    std::map<uint16_t, uint16_t> channel_for;  // recording channel -> new channel
    const uint16_t tf_schema = writer.AddSchema("tf2_msgs/msg/TFMessage", "ros2msg", {});
    const uint16_t tf = writer.AddChannel(tf_schema, "/tf", "cdr", {});
    const uint16_t mystery = writer.AddChannel(writer.AddSchema("foo/msg/Bar", "ros2msg", {}), "/mystery", "cdr", {});
    while (auto m = reader.Next()) {
      const rosbag::mcap::Channel& c = *reader.FindChannel(m->channel_id);
      if (c.topic == "/odom_raw") {
        nav_msgs::msg::dds_::Odometry_ odom;
        ASSERT_TRUE(transport::DeserializeCdr(m->data.data(), m->data.size(), odom));
        geometry_msgs::msg::dds_::TransformStamped_ t;
        t.header(odom.header());
        t.child_frame_id(odom.child_frame_id());
        t.transform().translation().x(odom.pose().pose().position().x());
        t.transform().translation().y(odom.pose().pose().position().y());
        t.transform().rotation(odom.pose().pose().orientation());
        std::vector<uint8_t> bytes;
        transport::SerializeCdr(msgs::ToTfMessage(t), bytes);
        writer.Write(tf, m->log_time_ns, m->publish_time_ns, bytes.data(), bytes.size());
        writer.Write(mystery, m->log_time_ns, m->publish_time_ns, bytes.data(), 8);
      } else if (c.topic == "/scan_raw" || c.topic == "/tf_static") {
        auto& out = channel_for[c.id];
        if (out == 0) {
          const rosbag::mcap::Schema* s = reader.FindSchema(c.schema_id);
          out = 1 + writer.AddChannel(writer.AddSchema(s->name, s->encoding, s->data),
                                      c.topic == "/scan_raw" ? "/scan" : c.topic, "cdr", c.metadata);
        }
        writer.Write(out - 1, m->log_time_ns, m->publish_time_ns, m->data.data(), m->data.size());
      }
    }
  }
  const std::string out = *dir_ + "/robot_like";
  std::string log;
  ASSERT_EQ(RunDdslam(bag, out, "cyclonedds", 119, log), 0) << log;
  EXPECT_NE(log.find("scans from /scan (910), odometry from /tf odom -> base_link (910)"), std::string::npos) << log;
  EXPECT_NE(log.find("skipped topics of types ddslam has no IDL for: /mystery (foo/msg/Bar) x910"), std::string::npos)
      << log;
  EXPECT_TRUE(ReadText(out + "/trajectory.tum") == Trajectory());
  // A named topic that is not there, and one of the wrong type, are errors that name it.
  EXPECT_EQ(RunDdslam(bag, out, "cyclonedds", 119, log, {"--scan-topic", "/nope"}), 3);
  EXPECT_NE(log.find(bag + ": no topic /nope in the bag"), std::string::npos) << log;
  EXPECT_EQ(RunDdslam(bag, out, "cyclonedds", 119, log, {"--scan-topic", "/tf"}), 3);
  EXPECT_NE(log.find("/tf has type tf2_msgs/msg/TFMessage, expected sensor_msgs/msg/LaserScan"), std::string::npos)
      << log;
}

TEST_F(RosbagRun, ACutOffRecordingFailsWithItsOffsetOrMapsItsWholeRecordsWhenSkipping) {
  const std::string whole = ReadText(Recording());
  const std::string cut = *dir_ + "/cut.mcap";
  std::ofstream(cut, std::ios::binary) << whole.substr(0, whole.size() * 3 / 5);
  std::string log;
  EXPECT_EQ(RunDdslam(cut, *dir_ + "/cut", "cyclonedds", 119, log), 3);
  EXPECT_NE(log.find(cut + ": offset "), std::string::npos) << log;
  EXPECT_NE(log.find("truncated"), std::string::npos) << log;
  ASSERT_EQ(RunDdslam(cut, *dir_ + "/cut", "cyclonedds", 119, log, {"--skip-bad-lines"}), 0) << log;
  EXPECT_NE(log.find("the file is cut off (no footer)"), std::string::npos) << log;
  // A bag with odometry but no scan names what it has.
  const std::string no_scans = *dir_ + "/no_scans.mcap";
  {
    rosbag::McapReader reader(Recording());
    rosbag::McapWriter writer(no_scans);
    uint16_t odom = 0;
    bool added = false;
    while (auto m = reader.Next()) {
      const rosbag::mcap::Channel& c = *reader.FindChannel(m->channel_id);
      if (c.topic != "/odom_raw") continue;
      if (!added)
        odom = writer.AddChannel(writer.AddSchema("nav_msgs/msg/Odometry", "ros2msg", {}), c.topic, "cdr", {});
      added = true;
      writer.Write(odom, m->log_time_ns, m->publish_time_ns, m->data.data(), m->data.size());
    }
  }
  EXPECT_EQ(RunDdslam(no_scans, *dir_ + "/no_scans", "cyclonedds", 119, log), 3);
  EXPECT_NE(log.find(no_scans + ": no sensor_msgs/msg/LaserScan topic (the bag has /odom_raw [nav_msgs/msg/Odometry])"),
            std::string::npos)
      << log;
}

// The camera world end to end from a recording: frames, camera_info and the camera's mount on
// /tf_static come from the bag, aruco detects in the recorded pixels, fastslam maps.
// The TurtleBot3 recording ROS 1 itself wrote (tests/data/ros1, docs/datasets.md): a 25 m loop in
// Gazebo, whose odometry is the simulated world's pose, with no /tf (the Burger's base_scan sits
// 0.032 m behind base_footprint: given as the laser mount). The map's estimate must end where that
// odometry ends, within 0.1 m (measured: 0.063 m), every scan processed.
TEST(Ros1BagRun, TheTurtleBot3RecordingMapsAndEndsWhereItsOdometryEnds) {
  const std::string bag = SourcePath("tests/data/ros1/fuse_turtlebot3_sim.bag");
  const std::string dir = MakeTempDir("ddslam_ros1");
  ChildProcess run({BinPath("ddslam"), "run", bag, "--out", dir, "--laser-mount", "-0.032,0,0"},
                   {{"DDSLAM_DOMAIN_ID", "125"}});
  ASSERT_EQ(run.WaitForExit(seconds(240)), 0) << run.output();
  const std::string log = run.output() + ReadText(dir + "/processes.log");
  EXPECT_NE(log.find("457 processed of 457"), std::string::npos) << log;
  EXPECT_NE(log.find("the laser mount as given"), std::string::npos) << log;
  std::ifstream tum(dir + "/trajectory.tum");
  std::array<double, 2> first{}, last{};
  size_t poses = 0;
  for (std::string line; std::getline(tum, line);) {
    std::istringstream fields(line);
    double t, x, y;
    if (!(fields >> t >> x >> y)) continue;
    if (poses++ == 0) first = {x, y};
    last = {x, y};
  }
  // Where the recording's odometry starts and ends (read through the project's ROS 1 reader).
  auto reader = rosbag::OpenBag(bag);
  std::vector<std::array<double, 2>> odometry;
  while (auto m = reader->Next()) {
    if (m->topic->name != "/odom") continue;
    nav_msgs::msg::dds_::Odometry_ odom;
    ASSERT_TRUE(transport::DeserializeCdr(m->cdr.data(), m->cdr.size(), odom));
    odometry.push_back({odom.pose().pose().position().x(), odom.pose().pose().position().y()});
  }
  ASSERT_EQ(poses, 457u);
  ASSERT_FALSE(odometry.empty());
  EXPECT_LT(std::hypot(first[0] - odometry.front()[0], first[1] - odometry.front()[1]), 0.01);
  const double end_error_m = std::hypot(last[0] - odometry.back()[0], last[1] - odometry.back()[1]);
  EXPECT_LT(end_error_m, 0.1) << "the estimate ends " << end_error_m << " m from the odometry's end";
  std::filesystem::remove_all(dir);
}

// The share of map a's occupied cells with an occupied cell of map b within one cell (the same
// world frame): how well a's walls lie on b's.
double WallAgreement(const grid::OccupancyMap& a, const grid::OccupancyMap& b) {
  const auto occupied = [](const grid::OccupancyMap& m, int x, int y) {
    return x >= 0 && y >= 0 && x < m.width && y < m.height && m.data[static_cast<size_t>(y) * m.width + x] >= 65;
  };
  size_t walls = 0, matched = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (!occupied(a, x, y)) continue;
      ++walls;
      const int bx =
          static_cast<int>(std::floor((a.origin.x_m + (x + 0.5) * a.resolution_m - b.origin.x_m) / b.resolution_m));
      const int by =
          static_cast<int>(std::floor((a.origin.y_m + (y + 0.5) * a.resolution_m - b.origin.y_m) / b.resolution_m));
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy)
        for (int dx = -1; dx <= 1 && !near; ++dx) near = occupied(b, bx + dx, by + dy);
      matched += near;
    }
  }
  return walls > 0 ? static_cast<double>(matched) / static_cast<double>(walls) : 0.0;
}

// A 16-ring 3D lidar (config/sim/room_cloud.yaml: each scan also as an organised cloud on /points)
// through lidar_ingest's slice (`source: cloud`, the band +-0.15 m, the planar laser's beam layout):
// every sliced scan on /scan is the simulator's planar scan of the same stamp (read back from the
// run's recording), and the map and trajectory match the planar run's (measured: ATE 0.022 m sliced,
// 0.027 m planar; the matcher's random walk diverges on the last float digits, 0.015 m between them;
// the walls: 98.2 % of the sliced map's occupied cells within a cell of the planar map's, 99.0 % the
// other way). Its recording, replayed, slices to the same trajectory.
TEST(CloudRun, TheSlicedCloudIsThePlanarScanAndMapsTheRoomAsThePlanarRunDoes) {
  const std::string dir = MakeTempDir("ddslam_cloud_run");
  const std::string world = SourcePath("config/sim/room_cloud.yaml");
  ChildProcess planar({BinPath("ddslam"), "run", world, "--out", dir + "/planar"}, {{"DDSLAM_DOMAIN_ID", "154"}});
  ASSERT_EQ(planar.WaitForExit(seconds(240)), 0) << planar.output();
  std::vector<std::string> sliced_args{BinPath("ddslam"), "run", world, "--out", dir + "/cloud", "--record"};
  for (const char* set :
       {"lidar_ingest.source=cloud", "lidar_ingest.cloud.min_height_m=-0.15", "lidar_ingest.cloud.max_height_m=0.15",
        "lidar_ingest.cloud.angle_min_rad=-3.13285", "lidar_ingest.cloud.angle_max_rad=3.13285",
        "lidar_ingest.cloud.angle_increment_rad=0.0174532033", "lidar_ingest.cloud.range_min_m=0.05",
        "lidar_ingest.cloud.range_max_m=8"}) {
    sliced_args.insert(sliced_args.end(), {"--set", set});
  }
  ChildProcess sliced(sliced_args, {{"DDSLAM_DOMAIN_ID", "159"}});
  ASSERT_EQ(sliced.WaitForExit(seconds(240)), 0) << sliced.output() << ReadText(dir + "/cloud/processes.log");
  EXPECT_NE(ReadText(dir + "/cloud/processes.log").find("slicing /points"), std::string::npos);

  // The recording holds the replay's planar /scan_raw and lidar_ingest's sliced /scan.
  std::map<int64_t, sensor_msgs::msg::dds_::LaserScan_> planar_scans, sliced_scans;
  auto reader = rosbag::OpenBag(dir + "/cloud/run.mcap");
  size_t clouds = 0;
  while (auto m = reader->Next()) {
    clouds += m->topic->name == "/points";
    if (m->topic->name != "/scan_raw" && m->topic->name != "/scan") continue;
    sensor_msgs::msg::dds_::LaserScan_ scan;
    ASSERT_TRUE(transport::DeserializeCdr(m->cdr.data(), m->cdr.size(), scan));
    const int64_t stamp_ns = int64_t{scan.header().stamp().sec()} * 1000000000 + scan.header().stamp().nanosec();
    (m->topic->name == "/scan" ? sliced_scans : planar_scans)[stamp_ns] = scan;
  }
  EXPECT_EQ(clouds, 751u);
  ASSERT_EQ(sliced_scans.size(), 751u);
  ASSERT_EQ(planar_scans.size(), 751u);
  size_t compared = 0;
  for (const auto& [stamp_ns, scan] : sliced_scans) {
    const auto& truth = planar_scans.at(stamp_ns);
    ASSERT_EQ(scan.ranges().size(), truth.ranges().size());
    for (size_t i = 0; i < scan.ranges().size(); ++i) {
      const float r = truth.ranges()[i];
      // No return in the planar scan, at its range limits, or beyond the +-1 degree rings' 3D reach.
      if (!(r > 0.06f && r < 7.99f)) continue;
      ASSERT_NEAR(scan.ranges()[i], r, 1e-4) << "stamp " << stamp_ns << " beam " << i;
      ++compared;
    }
  }
  EXPECT_GT(compared, 751u * 300);
  const std::string planar_metrics = ReadText(dir + "/planar/metrics.json");
  const std::string sliced_metrics = ReadText(dir + "/cloud/metrics.json");
  const auto ate_of = [](const std::string& metrics) {
    const size_t at = metrics.find("\"rmse_m\": ", metrics.find("\"ate\""));
    return std::stod(metrics.substr(at + 10));
  };
  EXPECT_LT(ate_of(sliced_metrics), 1.25 * ate_of(planar_metrics)) << sliced_metrics;
  EXPECT_LT(ate_of(sliced_metrics), 0.027) << sliced_metrics;  // 1.2 x the 0.022 m measured
  // The maps' walls lie on each other: each map's occupied cells have the other's within one cell.
  const grid::OccupancyMap planar_map = grid::LoadMap(dir + "/planar/map.yaml");
  const grid::OccupancyMap sliced_map = grid::LoadMap(dir + "/cloud/map.yaml");
  const double sliced_on_planar = WallAgreement(sliced_map, planar_map);
  const double planar_on_sliced = WallAgreement(planar_map, sliced_map);
  std::printf("walls: %.4f of the sliced map's on the planar map's, %.4f the other way\n", sliced_on_planar,
              planar_on_sliced);
  EXPECT_GT(sliced_on_planar, 0.95);
  EXPECT_GT(planar_on_sliced, 0.95);

  // The recording replayed: its clouds go out on /points as recorded and are sliced again to the
  // same trajectory.
  std::vector<std::string> again_args{BinPath("ddslam"), "run", dir + "/cloud/run.mcap", "--out", dir + "/again"};
  for (size_t i = 6; i < sliced_args.size(); ++i) again_args.push_back(sliced_args[i]);  // the --set pairs
  ChildProcess again(again_args, {{"DDSLAM_DOMAIN_ID", "159"}});
  ASSERT_EQ(again.WaitForExit(seconds(240)), 0) << again.output() << ReadText(dir + "/again/processes.log");
  EXPECT_NE(again.output().find("point clouds from /points (751)"), std::string::npos) << again.output();
  EXPECT_TRUE(ReadText(dir + "/again/trajectory.tum") == ReadText(dir + "/cloud/trajectory.tum"));
  std::filesystem::remove_all(dir);
}

TEST(RosbagCamera, AFastSlamRunFromPixelsReplaysFromItsRecordingToTheSameTrajectory) {
  const std::string dir = MakeTempDir("ddslam_rosbag_camera");
  std::string log;
  ASSERT_EQ(RunDdslam(SourcePath("config/sim/room_camera.yaml"), dir + "/recorded", "cyclonedds", 124, log,
                      {"--backend", "fastslam", "--record"}),
            0)
      << log;
  ASSERT_EQ(RunDdslam(dir + "/recorded/run.mcap", dir + "/replayed", "fastdds", 124, log, {"--backend", "fastslam"}), 0)
      << log;
  EXPECT_NE(log.find("camera frames from /camera/image_raw ("), std::string::npos) << log;
  EXPECT_NE(log.find(") with /camera/camera_info"), std::string::npos) << log;
  const std::string recorded = ReadText(dir + "/recorded/trajectory.tum");
  EXPECT_GT(recorded.size(), 1000u);
  EXPECT_TRUE(ReadText(dir + "/replayed/trajectory.tum") == recorded);
  EXPECT_TRUE(ReadText(dir + "/replayed/landmarks.csv") == ReadText(dir + "/recorded/landmarks.csv"));
  std::filesystem::remove_all(dir);  // the recording holds every frame (about 125 MB)
}

// `ddslam record` of a lossless replay, stopped with Ctrl-C: every sent sample, a complete file.
TEST(RecordCli, CtrlCLeavesACompleteFileWithEverySampleOfALosslessReplay) {
  const std::string dir = MakeTempDir("ddslam_record");
  const std::string path = dir + "/room.mcap";
  const std::map<std::string, std::string> env{{"DDSLAM_DOMAIN_ID", "113"}};
  ChildProcess recorder(
      {BinPath("ddslam"), "record", path, "/scan_raw", "/odom_raw", "--set", "dds.discovery=localhost"}, env);
  ASSERT_NE(recorder.WaitForLine("recording the named topics", seconds(20)), "") << recorder.output();
  ChildProcess replay({BinPath("ddslam"), "replay", SourcePath("config/sim/room.yaml"), "--lossless", "--duration",
                       "20", "--wait-for", "/scan_raw,/odom_raw", "--quiet", "--set", "dds.discovery=localhost"},
                      env);
  ASSERT_EQ(replay.WaitForExit(seconds(120)), 0) << replay.output();
  const size_t at = replay.output().find("sent /scan_raw ");
  ASSERT_NE(at, std::string::npos) << replay.output();
  const int sent_scans = std::stoi(replay.output().substr(at + 15));
  const int sent_odom = std::stoi(replay.output().substr(replay.output().find("/odom_raw ", at) + 10));
  recorder.Signal(SIGINT);
  ASSERT_EQ(recorder.WaitForExit(seconds(30)), 0) << recorder.output();
  EXPECT_NE(recorder.output().find("recorded " + std::to_string(sent_scans + sent_odom) + " messages on 2 topics"),
            std::string::npos)
      << recorder.output() << replay.output();
  const YAML::Node check = RunNodeScript({SourcePath("tools/node/mcap_check.mjs"), path});
  ASSERT_TRUE(check.IsMap());
  EXPECT_TRUE(check["crcs"]["ok"].as<bool>());
  EXPECT_EQ(check["topics"]["/scan_raw"]["messages"].as<int>(), sent_scans);
  EXPECT_EQ(check["topics"]["/odom_raw"]["messages"].as<int>(), sent_odom);
  EXPECT_GT(sent_scans, 80);  // 20 s of a 5 Hz scanner
}

}  // namespace
}  // namespace ddslam::testing
