// ROS 1 messages: MD5 (RFC 1321's vectors), definitions and their md5sums, and the conversion of
// ROS 1 bytes into ROS 2 CDR and back.
#include "rosbag/ros1_message.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "../src/md5.hpp"
#include "rosbag/ros1_bag_writer.hpp"

namespace ddslam::rosbag {
namespace {

TEST(Md5, GivesRfc1321sTestSuite) {
  EXPECT_EQ(Md5Hex(""), "d41d8cd98f00b204e9800998ecf8427e");
  EXPECT_EQ(Md5Hex("a"), "0cc175b9c0f1b6a831c399e269772661");
  EXPECT_EQ(Md5Hex("abc"), "900150983cd24fb0d6963f7d28e17f72");
  EXPECT_EQ(Md5Hex("message digest"), "f96b697d7cb7938d525a2f31aaf161d0");
  EXPECT_EQ(Md5Hex("abcdefghijklmnopqrstuvwxyz"), "c3fcd3d76192e4007dfb496cca67e13b");
  EXPECT_EQ(Md5Hex("12345678901234567890123456789012345678901234567890123456789012345678901234567890"),
            "57edf4a22be3c955ac49da2e2107b67a");
}

TEST(Ros1Definition, TheWrittenDefinitionsGiveRos1sMd5Sums) {
  for (const auto& [type, md5] : KnownRos1Md5s()) {
    const std::string text = Ros1DefinitionText(type);
    ASSERT_FALSE(text.empty()) << type;
    EXPECT_EQ(Ros1Definition::Parse(type, text).Md5(), md5) << type;
  }
  EXPECT_EQ(Ros1Definition::Parse("std_msgs/Header", "uint32 seq\ntime stamp\nstring frame_id\n").Md5(),
            "2176decaecbce78abc3b96ef049fabed");
}

TEST(Ros1Definition, CommentsConstantsAndUnqualifiedTypesReadAsGenmsgReadsThem) {
  const Ros1Definition d =
      Ros1Definition::Parse("pkg/Thing",
                            "# a comment line\n"
                            "uint8 RED = 1  # a constant's comment\n"
                            "string NAME=a # kept: a string constant runs to the end of the line\n"
                            "Header header   # the std_msgs one\n"
                            "Part[3] parts\n"
                            "float32[] values\n"
                            "===\n"
                            "MSG: pkg/Part\n"
                            "int16 x\n"
                            "================================================================================\n"
                            "MSG: std_msgs/Header\n"
                            "uint32 seq\ntime stamp\nstring frame_id\n");
  ASSERT_EQ(d.main().constants.size(), 2u);
  EXPECT_EQ(d.main().constants[0].value, "1");
  EXPECT_EQ(d.main().constants[1].value, "a # kept: a string constant runs to the end of the line");
  ASSERT_EQ(d.main().fields.size(), 3u);
  EXPECT_EQ(d.main().fields[0].base_type, "std_msgs/Header");
  EXPECT_EQ(d.main().fields[1].base_type, "pkg/Part");
  EXPECT_EQ(*d.main().fields[1].fixed_length, 3u);
  EXPECT_TRUE(d.main().fields[2].is_array);
  EXPECT_FALSE(d.main().fields[2].fixed_length);
}

TEST(Ros1Definition, ErrorsNameTheLineOrTheMissingType) {
  EXPECT_THROW(Ros1Definition::Parse("pkg/A", "float32\n"), Ros1Error);
  EXPECT_THROW(Ros1Definition::Parse("pkg/A", "Missing m\n"), Ros1Error);
  EXPECT_THROW(Ros1Definition::Parse("pkg/A", "int8[x] a\n"), Ros1Error);
  EXPECT_THROW(Ros1Definition::Parse("pkg/A", "B b\n===\nMSG: pkg/B\nA a\n===\nMSG: pkg/A\nint8 z\n"), Ros1Error);
  try {
    Ros1Definition::Parse("pkg/A", "int8 a\nint8 b c\n");
    FAIL();
  } catch (const Ros1Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  // A definition that uses itself (a hostile bag): refused, not recursed into.
  EXPECT_THROW(Ros1Definition::Parse("pkg/A", "A inner\n"), Ros1Error);
}

// ROS 1 bytes of a LaserScan: seq 7, stamp 12.5 s, frame "laser", two ranges, no intensities.
std::vector<uint8_t> Ros1Scan() {
  std::vector<uint8_t> b;
  const auto u32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
  };
  const auto f32 = [&](float f) {
    uint32_t v;
    std::memcpy(&v, &f, 4);
    u32(v);
  };
  u32(7);
  u32(12);
  u32(500000000);
  u32(5);
  for (char c : std::string("laser")) b.push_back(static_cast<uint8_t>(c));
  for (float f : {-1.5f, 1.5f, 0.5f, 0.0f, 0.2f, 0.1f, 10.0f}) f32(f);
  u32(2);
  f32(1.0f);
  f32(2.0f);
  u32(0);
  return b;
}

TEST(Ros1ToCdr, ALaserScanBecomesTheRos2LayoutWithoutSeqAlignedAndNulTerminated) {
  const Ros1Definition d = Ros1Definition::Parse("sensor_msgs/LaserScan", Ros1DefinitionText("sensor_msgs/LaserScan"));
  const std::vector<uint8_t> ros1 = Ros1Scan();
  const std::vector<uint8_t> cdr = Ros1ToCdr(d, ros1.data(), ros1.size());
  std::vector<uint8_t> expected = {0,    1, 0, 0, 12, 0,   0,   0,   0x00, 0x65, 0xcd,
                                   0x1d, 6, 0, 0, 0,  'l', 'a', 's', 'e',  'r',  0};
  expected.push_back(0);  // padding: the next float32 starts at a multiple of 4 from the payload
  expected.push_back(0);
  // the seven float32 fields, the two ranges with their count, no intensities: as ROS 1 wrote them
  expected.insert(expected.end(), ros1.begin() + 4 + 8 + 4 + 5, ros1.end());
  EXPECT_EQ(cdr, expected);
  EXPECT_EQ(CdrToRos1(d, cdr.data(), cdr.size(), 7), ros1);  // and back, seq given
}

TEST(Ros1ToCdr, TruncatedOrTrailingBytesAreNamed) {
  const Ros1Definition d = Ros1Definition::Parse("sensor_msgs/LaserScan", Ros1DefinitionText("sensor_msgs/LaserScan"));
  std::vector<uint8_t> ros1 = Ros1Scan();
  std::vector<uint8_t> cut(ros1.begin(), ros1.end() - 5);
  try {
    Ros1ToCdr(d, cut.data(), cut.size());
    FAIL();
  } catch (const Ros1Error& e) {
    EXPECT_NE(std::string(e.what()).find("sensor_msgs/LaserScan.ranges"), std::string::npos) << e.what();
  }
  ros1.push_back(0);
  EXPECT_THROW(Ros1ToCdr(d, ros1.data(), ros1.size()), Ros1Error);
  // A count far beyond the bytes left fails before looping over it.
  const Ros1Definition tf = Ros1Definition::Parse("tf2_msgs/TFMessage", Ros1DefinitionText("tf2_msgs/TFMessage"));
  const std::vector<uint8_t> huge = {0xff, 0xff, 0xff, 0x7f};
  EXPECT_THROW(Ros1ToCdr(tf, huge.data(), huge.size()), Ros1Error);
}

TEST(Ros2TypeName, RenamesTfMessageAndAddsMsg) {
  EXPECT_EQ(Ros2TypeName("tf/tfMessage"), "tf2_msgs/msg/TFMessage");
  EXPECT_EQ(Ros2TypeName("sensor_msgs/LaserScan"), "sensor_msgs/msg/LaserScan");
}

}  // namespace
}  // namespace ddslam::rosbag
