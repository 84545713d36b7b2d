// ROS 1 bag files: the bag ROS itself recorded (tests/data/ros1, bz2 chunks), bags this project
// writes (none, bz2, lz4) read back, and hostile bags refused naming the record.
#include "rosbag/ros1_bag.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <map>

#include "rosbag/ros1_bag_writer.hpp"
#include "rosbag/ros1_message.hpp"

namespace ddslam::rosbag {
namespace {

const std::string kFuseBag = "tests/data/ros1/fuse_turtlebot3_sim.bag";

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_" + name;
}

std::string Contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void Store(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

std::string ErrorOf(const std::string& path, const BagOptions& options = {}) {
  try {
    auto bag = OpenBag(path, options);
    while (bag->Next()) {
    }
  } catch (const BagError& e) {
    return e.what();
  }
  return "";
}

TEST(Ros1Bag, TheBagRosRecordedReadsWithEveryTopicInRos2sSpelling) {
  ASSERT_TRUE(IsRosbag(kFuseBag));
  auto bag = OpenBag(kFuseBag);
  std::map<std::string, int> counts;
  std::map<std::string, std::string> types;
  int64_t first_ns = -1;
  int64_t last_ns = 0;
  bool in_order = true;
  while (auto m = bag->Next()) {
    ++counts[m->topic->name];
    types[m->topic->name] = m->topic->type;
    EXPECT_GE(m->cdr.size(), 4u);
    EXPECT_EQ(m->cdr[1], 1);  // CDR little endian
    if (first_ns < 0) first_ns = m->log_time_ns;
    in_order = in_order && m->log_time_ns >= last_ns;
    last_ns = m->log_time_ns;
  }
  EXPECT_EQ(types["/scan"], "sensor_msgs/msg/LaserScan");
  EXPECT_EQ(types["/odom"], "nav_msgs/msg/Odometry");
  EXPECT_EQ(types["/imu"], "sensor_msgs/msg/Imu");
  // 91 s at 5 Hz scans, 30 Hz odometry and 25 Hz IMU (the recording's own rates).
  EXPECT_NEAR(counts["/scan"], 91 * 5, 25);
  EXPECT_NEAR(counts["/odom"], 91 * 30, 150);
  EXPECT_NEAR(counts["/imu"], 91 * 25, 150);
  EXPECT_NEAR((last_ns - first_ns) * 1e-9, 91, 3);
  EXPECT_TRUE(in_order);
  EXPECT_EQ(bag->Notes(), "");
}

TEST(Ros1Bag, TheFirstScanOfTheRecordingConvertsToTheCdrOfItsRos1Bytes) {
  auto bag = OpenBag(kFuseBag);
  std::optional<BagMessage> scan;
  while ((scan = bag->Next()) && scan->topic->name != "/scan") {
  }
  ASSERT_TRUE(scan);
  const Ros1Definition d = Ros1Definition::Parse("sensor_msgs/LaserScan", Ros1DefinitionText("sensor_msgs/LaserScan"));
  const std::vector<uint8_t> ros1 = CdrToRos1(d, scan->cdr.data(), scan->cdr.size());
  EXPECT_EQ(Ros1ToCdr(d, ros1.data(), ros1.size()), scan->cdr);
  // 360 beams: frame id "base_scan", then the seven floats, then the count.
  const size_t frame_length_at = 4 + 8;
  ASSERT_GT(ros1.size(), frame_length_at + 4 + 9 + 28 + 4);
  EXPECT_EQ(std::string(ros1.begin() + frame_length_at + 4, ros1.begin() + frame_length_at + 4 + 9), "base_scan");
  uint32_t beams = 0;
  std::memcpy(&beams, ros1.data() + frame_length_at + 4 + 9 + 28, 4);
  EXPECT_EQ(beams, 360u);
}

// Writes `per_topic` scans and odometry messages with the project's writer.
std::string WriteBag(const std::string& name, const std::string& compression, int per_topic, uint32_t chunk_bytes) {
  const std::string path = TempPath(name);
  Ros1BagWriter w(path, compression, chunk_bytes);
  const Ros1Definition scan_def =
      Ros1Definition::Parse("sensor_msgs/LaserScan", Ros1DefinitionText("sensor_msgs/LaserScan"));
  const Ros1Definition tf_def = Ros1Definition::Parse("tf/tfMessage", Ros1DefinitionText("tf/tfMessage"));
  const uint32_t scans =
      w.AddConnection({"/scan", "sensor_msgs/LaserScan", scan_def.Md5(), Ros1DefinitionText("sensor_msgs/LaserScan")});
  const uint32_t tf =
      w.AddConnection({"/tf_static", "tf/tfMessage", tf_def.Md5(), Ros1DefinitionText("tf/tfMessage"), true});
  std::vector<uint8_t> tf_bytes(4, 0);  // no transforms
  w.Write(tf, 1000000000, tf_bytes);
  for (int i = 0; i < per_topic; ++i) {
    std::vector<uint8_t> b;
    const auto u32 = [&](uint32_t v) {
      for (int k = 0; k < 4; ++k) b.push_back(static_cast<uint8_t>(v >> (8 * k)));
    };
    u32(static_cast<uint32_t>(i));
    u32(1 + static_cast<uint32_t>(i / 10));
    u32(static_cast<uint32_t>(i % 10) * 100000000u);
    u32(1);
    b.push_back('l');
    for (int f = 0; f < 7; ++f) u32(0);
    u32(100);
    for (int r = 0; r < 100; ++r) u32(0x3f800000u + static_cast<uint32_t>(i));  // 1.0f and a little more
    u32(0);
    w.Write(scans, 1000000000 + i * 100000000LL, b);
  }
  w.Close();
  return path;
}

TEST(Ros1Bag, BagsThisProjectWritesReadBackWithEachCompression) {
  for (const std::string compression : {"none", "bz2", "lz4"}) {
    auto bag = OpenBag(WriteBag("written_" + compression + ".bag", compression, 250, 16 * 1024));
    int scans = 0;
    bool latched = false;
    while (auto m = bag->Next()) {
      if (m->topic->name == "/scan") {
        EXPECT_EQ(m->log_time_ns, 1000000000 + scans * 100000000LL) << compression;
        ++scans;
      } else {
        EXPECT_EQ(m->topic->type, "tf2_msgs/msg/TFMessage");
        latched = m->topic->qos.transient_local;
      }
    }
    EXPECT_EQ(scans, 250) << compression;
    EXPECT_TRUE(latched) << compression;
  }
}

// The byte offset of the first occurrence of `needle` at or after `from`.
size_t Find(const std::string& bytes, const std::string& needle, size_t from = 0) {
  const size_t at = bytes.find(needle, from);
  EXPECT_NE(at, std::string::npos) << needle;
  return at;
}

TEST(Ros1Bag, AHostileBagIsRefusedNamingTheRecord) {
  const std::string good = Contents(WriteBag("good.bag", "bz2", 200, 8 * 1024));
  // A truncated chunk: the file cut inside its first chunk.
  const std::string cut_path = TempPath("cut.bag");
  Store(cut_path, good.substr(0, 4096 + 13 + 300));
  std::string error = ErrorOf(cut_path);
  EXPECT_NE(error.find("cut.bag"), std::string::npos) << error;
  EXPECT_NE(error.find("index at offset"), std::string::npos) << error;
  // ... read in order with allow_truncated, up to the last whole chunk.
  EXPECT_EQ(ErrorOf(cut_path, BagOptions{true}), "");
  // An unknown compression.
  std::string bad = good;
  bad.replace(Find(bad, "compression=bz2"), 15, "compression=xz2");
  Store(TempPath("xz.bag"), bad);
  error = ErrorOf(TempPath("xz.bag"));
  EXPECT_NE(error.find("unknown compression 'xz2'"), std::string::npos) << error;
  EXPECT_NE(error.find("record at offset 4109"), std::string::npos) << error;
  // A bad index: a chunk info pointing at the bag header.
  bad = good;
  const size_t chunk_pos = Find(bad, "chunk_pos=") + 10;
  bad.replace(chunk_pos, 8, std::string("\x0d\0\0\0\0\0\0\0", 8));
  Store(TempPath("index.bag"), bad);
  error = ErrorOf(TempPath("index.bag"));
  EXPECT_NE(error.find("bad index"), std::string::npos) << error;
  // An index entry count that disagrees with the chunk.
  bad = good;
  const size_t count_at = Find(bad, "count=", Find(bad, std::string("op=\x04", 4))) + 6;
  bad[count_at] = static_cast<char>(bad[count_at] + 1);
  Store(TempPath("count.bag"), bad);
  error = ErrorOf(TempPath("count.bag"));
  EXPECT_NE(error.find("bad index"), std::string::npos) << error;
  // A LaserScan whose md5sum is not ROS 1's.
  bad = good;
  const size_t md5_at = Find(bad, "md5sum=90c7ef2d") + 7;
  bad[md5_at] = '0';
  Store(TempPath("md5.bag"), bad);
  error = ErrorOf(TempPath("md5.bag"));
  EXPECT_NE(error.find("/scan (sensor_msgs/LaserScan)"), std::string::npos) << error;
  // A chunk that claims 4 GiB uncompressed: refused before anything is decompressed.
  bad = good;
  const size_t size_at = Find(bad, "size=", Find(bad, "compression=bz2")) + 5;
  bad.replace(size_at, 4, std::string("\xff\xff\xff\xff", 4));
  Store(TempPath("huge.bag"), bad);
  error = ErrorOf(TempPath("huge.bag"));
  EXPECT_NE(error.find("more than 256 MiB"), std::string::npos) << error;
  // Not a bag of format 2.0.
  Store(TempPath("v12.bag"), "#ROSBAG V1.2\n" + good.substr(13));
  error = ErrorOf(TempPath("v12.bag"));
  EXPECT_NE(error.find("format 2.0"), std::string::npos) << error;
}

}  // namespace
}  // namespace ddslam::rosbag
