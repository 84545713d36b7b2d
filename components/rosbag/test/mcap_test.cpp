// MCAP writer and reader: round trips in every compression, the CRCs and the records the spec
// requires, and damaged files (truncated, flipped bytes, false sizes) failing with the offset.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>

#include "rosbag/chunk_codec.hpp"
#include "rosbag/mcap_reader.hpp"
#include "rosbag/mcap_writer.hpp"

namespace ddslam::rosbag {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_" + name;
}

std::vector<uint8_t> ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

void WriteAll(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// Writes `count` messages on two channels with payloads made from a seeded generator.
std::vector<std::vector<uint8_t>> WriteSample(const std::string& path, const std::string& compression, size_t count,
                                              size_t chunk_bytes = 4096) {
  McapWriterOptions options;
  options.compression = compression;
  options.chunk_bytes = chunk_bytes;
  McapWriter writer(path, options);
  const uint16_t schema = writer.AddSchema("sensor_msgs/msg/LaserScan", "ros2msg", {'a', 'b'});
  const uint16_t scan =
      writer.AddChannel(schema, "/scan", "cdr", {{"offered_qos_profiles", "- reliability: reliable"}});
  const uint16_t odom = writer.AddChannel(schema, "/odom", "cdr", {});
  std::mt19937 random(7);
  std::vector<std::vector<uint8_t>> payloads;
  for (size_t i = 0; i < count; ++i) {
    std::vector<uint8_t> payload(50 + random() % 700);
    for (auto& b : payload) b = static_cast<uint8_t>(random() % 16);  // compressible
    writer.Write(i % 3 == 0 ? odom : scan, 1000 + i, 999 + i, payload.data(), payload.size());
    payloads.push_back(std::move(payload));
  }
  writer.Close();
  return payloads;
}

class McapRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(McapRoundTrip, EveryMessageComesBackWithItsChannelAndEveryCrcIsChecked) {
  const std::string path = TempPath("round_trip_" + GetParam() + ".mcap");
  const auto payloads = WriteSample(path, GetParam(), 300);
  McapReader reader(path);
  EXPECT_EQ(reader.profile(), "ros2");
  size_t i = 0;
  while (auto m = reader.Next()) {
    ASSERT_LT(i, payloads.size());
    EXPECT_EQ(m->data, payloads[i]) << "message " << i;
    EXPECT_EQ(m->log_time_ns, 1000 + i);
    EXPECT_EQ(m->publish_time_ns, 999 + i);
    const mcap::Channel* channel = reader.FindChannel(m->channel_id);
    ASSERT_NE(channel, nullptr);
    EXPECT_EQ(channel->topic, i % 3 == 0 ? "/odom" : "/scan");
    ++i;
  }
  EXPECT_EQ(i, payloads.size());
  EXPECT_TRUE(reader.stats().has_summary);
  EXPECT_GT(reader.stats().chunks, 10u);
  EXPECT_EQ(reader.stats().crcs_checked, reader.stats().chunks + 2);  // every chunk, data section, summary
  EXPECT_EQ(reader.FindChannel(0)->metadata.at("offered_qos_profiles"), "- reliability: reliable");
  EXPECT_EQ(reader.FindSchema(1)->name, "sensor_msgs/msg/LaserScan");
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapRoundTrip, ::testing::Values("", "zstd", "lz4"),
                         [](const auto& p) { return p.param.empty() ? std::string("none") : p.param; });

TEST(McapWriter, LaysOutMagicHeaderFooterAndSummaryAsTheSpecSays) {
  const std::string path = TempPath("layout.mcap");
  WriteSample(path, "zstd", 20);
  const std::vector<uint8_t> bytes = ReadAll(path);
  ASSERT_GT(bytes.size(), 2 * sizeof mcap::kMagic + 29);
  EXPECT_TRUE(std::equal(std::begin(mcap::kMagic), std::end(mcap::kMagic), bytes.begin()));
  EXPECT_TRUE(std::equal(std::begin(mcap::kMagic), std::end(mcap::kMagic), bytes.end() - 8));
  EXPECT_EQ(bytes[8], mcap::kHeader);
  const size_t footer = bytes.size() - 8 - 29;
  ASSERT_EQ(bytes[footer], mcap::kFooter);
  mcap::RecordParser f(bytes.data() + footer + 9, 20);
  const uint64_t summary_start = f.U64("summary_start");
  const uint64_t summary_offset_start = f.U64("summary_offset_start");
  const uint32_t summary_crc = f.U32("summary_crc");
  ASSERT_LT(summary_start, summary_offset_start);
  // The summary starts with the schema group; the record before it is the data end.
  EXPECT_EQ(bytes[summary_start], mcap::kSchema);
  EXPECT_EQ(bytes[summary_start - 13], mcap::kDataEnd);
  EXPECT_EQ(bytes[summary_offset_start], mcap::kSummaryOffset);
  EXPECT_EQ(summary_crc, Crc32(bytes.data() + summary_start, footer + 9 + 16 - summary_start));
  mcap::RecordParser data_end(bytes.data() + summary_start - 4, 4);
  EXPECT_EQ(data_end.U32("crc"), Crc32(bytes.data(), summary_start - 13));
}

TEST(McapReader, ACutOffFileFailsWithItsOffsetOrReadsItsWholeRecordsWhenAllowed) {
  const std::string path = TempPath("cut.mcap");
  const auto payloads = WriteSample(path, "zstd", 300);
  std::vector<uint8_t> bytes = ReadAll(path);
  bytes.resize(bytes.size() / 2);
  const std::string cut = TempPath("cut_half.mcap");
  WriteAll(cut, bytes);
  {
    McapReader reader(cut);
    try {
      while (reader.Next()) {
      }
      FAIL() << "a cut-off file was read to its end";
    } catch (const BagError& e) {
      EXPECT_NE(std::string(e.what()).find(cut + ": offset "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    }
  }
  McapReader reader(cut);
  reader.set_allow_truncated(true);
  size_t n = 0;
  while (auto m = reader.Next()) {
    ASSERT_EQ(m->data, payloads[n]);
    ++n;
  }
  EXPECT_TRUE(reader.truncated());
  EXPECT_GT(n, 50u);
  EXPECT_LT(n, payloads.size());
}

TEST(McapReader, AFlippedByteInAChunkIsACrcMismatch) {
  const std::string path = TempPath("flip.mcap");
  WriteSample(path, "", 40, 1 << 20);  // one uncompressed chunk
  std::vector<uint8_t> bytes = ReadAll(path);
  // Inside the first message's payload (the chunk starts after the header, schema and channel records).
  bytes[bytes.size() / 3] ^= 0x01;
  const std::string bad = TempPath("flip_bad.mcap");
  WriteAll(bad, bytes);
  McapReader reader(bad);
  try {
    while (reader.Next()) {
    }
    FAIL() << "a corrupt chunk was accepted";
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("CRC mismatch"), std::string::npos) << e.what();
  }
}

TEST(McapReader, RefusesWhatIsNotMcapAndHugeClaimsWithoutAllocatingThem) {
  const std::string text = TempPath("not.mcap");
  WriteAll(text, {'h', 'e', 'l', 'l', 'o'});
  EXPECT_THROW(McapReader{text}, BagError);
  EXPECT_FALSE(IsMcapFile(text));
  // A header record claiming 2^60 bytes.
  mcap::RecordBuilder b;
  b.Raw(mcap::kMagic, 8).U8(mcap::kHeader).U64(uint64_t{1} << 60);
  const std::string huge = TempPath("huge.mcap");
  WriteAll(huge, b.bytes());
  try {
    McapReader reader(huge);
    FAIL() << "a header of 2^60 bytes was accepted";
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated header"), std::string::npos) << e.what();
  }
}

TEST(ChunkCodec, DecompressionRefusesFalseSizesAndUnknownCodecs) {
  std::vector<uint8_t> data(10000, 7), packed, out;
  for (const std::string codec : {"zstd", "lz4"}) {
    Compress(codec, data.data(), data.size(), packed);
    Decompress(codec, packed.data(), packed.size(), data.size(), out);
    EXPECT_EQ(out, data) << codec;
    EXPECT_THROW(Decompress(codec, packed.data(), packed.size(), data.size() - 1, out), CodecError) << codec;
    EXPECT_THROW(Decompress(codec, packed.data(), packed.size(), uint64_t{1} << 40, out), CodecError) << codec;
    EXPECT_THROW(Decompress(codec, packed.data(), packed.size() / 2, data.size(), out), CodecError) << codec;
  }
  EXPECT_THROW(Decompress("brotli", packed.data(), packed.size(), 1, out), CodecError);
  EXPECT_EQ(Crc32(reinterpret_cast<const uint8_t*>("123456789"), 9), 0xCBF43926u);  // the CRC-32 check value
}

}  // namespace
}  // namespace ddslam::rosbag
