#pragma once
// The MCAP container format (https://mcap.dev/spec, major version 0): magic, record opcodes and the
// little-endian primitives records are made of, shared by the reader and the writer.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace ddslam::rosbag::mcap {

// Leading and trailing magic: 0x89 "MCAP" '0' "\r\n".
constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

// Record opcodes (spec "Records").
enum Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Opcode byte + uint64 content length.
constexpr size_t kRecordPrefixBytes = 9;
// Footer content: summary_start, summary_offset_start (uint64), summary_crc (uint32).
constexpr size_t kFooterContentBytes = 20;

// A schema: how a channel's messages are described (ros2: name "pkg/msg/Type", encoding "ros2msg").
struct Schema {
  uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::vector<uint8_t> data;
};

// A channel: one topic with its schema and message encoding ("cdr") and metadata
// (ros2: "offered_qos_profiles").
struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
};

// Appends little-endian primitives, strings (uint32 length + bytes) and maps to a record buffer.
class RecordBuilder {
 public:
  RecordBuilder& U8(uint8_t v) {
    bytes_.push_back(v);
    return *this;
  }
  RecordBuilder& U16(uint16_t v) { return Le(v, 2); }
  RecordBuilder& U32(uint32_t v) { return Le(v, 4); }
  RecordBuilder& U64(uint64_t v) { return Le(v, 8); }
  RecordBuilder& String(const std::string& s);
  RecordBuilder& Bytes32(const std::vector<uint8_t>& b);  // uint32 length-prefixed
  RecordBuilder& Raw(const uint8_t* data, size_t size);
  RecordBuilder& StringMap(const std::map<std::string, std::string>& map);
  const std::vector<uint8_t>& bytes() const { return bytes_; }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  RecordBuilder& Le(uint64_t v, int n);
  std::vector<uint8_t> bytes_;
};

// Reads the same primitives from a record's content; every read is bounded by the content and a
// short read throws std::out_of_range naming the field.
class RecordParser {
 public:
  RecordParser(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint8_t U8(const char* field) { return static_cast<uint8_t>(Le(1, field)); }
  uint16_t U16(const char* field) { return static_cast<uint16_t>(Le(2, field)); }
  uint32_t U32(const char* field) { return static_cast<uint32_t>(Le(4, field)); }
  uint64_t U64(const char* field) { return Le(8, field); }
  std::string String(const char* field);
  std::vector<uint8_t> Bytes32(const char* field);
  std::map<std::string, std::string> StringMap(const char* field);
  // Skips a uint32 byte-length-prefixed field (maps, arrays).
  void SkipPrefixed32(const char* field);
  // The unread rest, without copying.
  const uint8_t* rest() const { return data_ + pos_; }
  size_t remaining() const { return size_ - pos_; }
  void Skip(size_t n, const char* field);

 private:
  uint64_t Le(int n, const char* field);
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace ddslam::rosbag::mcap
