// Byte-exact serialization against the ROS 2 CDR test vectors (tests/data/cdr-vectors, produced
// by Fast DDS 2.9 from ROS-2-layout IDL), and the run-time schema's reading of the same bytes.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "child_process.hpp"
#include "nav_msgs.h"
#include "sensor_msgs.h"
#include "transport/cdr.hpp"
#include "transport/cdr_walker.hpp"
#include "transport/type_name.hpp"

namespace ddslam {
namespace {

using Bytes = std::vector<uint8_t>;

// "Name len=N encaps=0x0001" followed by hex lines, per message.
std::map<std::string, std::pair<size_t, Bytes>> LoadVectors() {
  std::ifstream in(testing::SourcePath("tests/data/cdr-vectors/fastdds_xcdr1_dumps.txt"));
  EXPECT_TRUE(in.good());
  std::map<std::string, std::pair<size_t, Bytes>> vectors;
  std::string line, current;
  while (std::getline(in, line)) {
    const size_t len_at = line.find(" len=");
    if (len_at != std::string::npos) {
      current = line.substr(0, len_at);
      vectors[current].first = std::stoul(line.substr(len_at + 5));
      continue;
    }
    std::istringstream hex(line);
    std::string byte;
    while (hex >> byte) vectors[current].second.push_back(static_cast<uint8_t>(std::stoul(byte, nullptr, 16)));
  }
  return vectors;
}

template <typename Message>
Bytes Serialize(const Message& m) {
  Bytes out;
  transport::SerializeCdr(m, out);
  return out;
}

TEST(CdrVectors, OccupancyGridMatchesExactly) {
  nav_msgs::msg::dds_::OccupancyGrid_ grid;
  grid.header().stamp().sec(1);
  grid.header().stamp().nanosec(2);
  grid.header().frame_id("map");
  grid.info().map_load_time().sec(3);
  grid.info().resolution(0.05f);
  grid.info().width(2);
  grid.info().height(1);
  grid.info().origin().position().x(-1.0);
  grid.info().origin().orientation().w(1.0);
  grid.data({0, 100, -1});
  const auto vectors = LoadVectors();
  const auto& [length, bytes] = vectors.at("OccupancyGrid");
  EXPECT_EQ(length, 107u);
  EXPECT_EQ(Serialize(grid), bytes);
}

TEST(CdrVectors, LaserScanMatchesExactly) {
  sensor_msgs::msg::dds_::LaserScan_ scan;
  scan.header().frame_id("laser");
  scan.angle_min(-1.5f);
  scan.angle_max(1.5f);
  scan.angle_increment(1.5f);
  scan.range_min(0.1f);
  scan.range_max(10.0f);
  scan.ranges({1.0f, 2.0f, 3.0f});
  const auto vectors = LoadVectors();
  EXPECT_EQ(Serialize(scan), vectors.at("LaserScan").second);
}

TEST(CdrVectors, OdometryMatchesPrefixAndLength) {
  nav_msgs::msg::dds_::Odometry_ odom;
  odom.header().frame_id("odom");
  odom.child_frame_id("base_link");
  odom.pose().pose().orientation().w(1.0);
  const auto vectors = LoadVectors();
  const auto& [length, prefix] = vectors.at("Odometry(prefix)");
  const Bytes bytes = Serialize(odom);
  ASSERT_EQ(bytes.size(), length);
  ASSERT_LE(prefix.size(), bytes.size());
  EXPECT_TRUE(std::equal(prefix.begin(), prefix.end(), bytes.begin()));
}

TEST(CdrVectors, SchemaWalkerReadsTheVectorsAsTheirTypes) {
  const auto vectors = LoadVectors();
  const auto& schema = idl::Schema::Builtin();
  const auto& grid = vectors.at("OccupancyGrid").second;
  std::string yaml;
  const auto result =
      idl::DecodeToYaml(*schema.Find("nav_msgs::msg::dds_::OccupancyGrid_"), grid.data(), grid.size(), {}, yaml);
  ASSERT_TRUE(result.ok) << result.Describe();
  EXPECT_NE(yaml.find("  frame_id: map\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  resolution: 0.05\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("data:\n- 0\n- 100\n- -1\n"), std::string::npos) << yaml;
}

}  // namespace
}  // namespace ddslam
