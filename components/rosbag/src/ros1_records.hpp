#pragma once
// The records of a ROS 1 bag (format 2.0): a uint32 header length, the header (fields, each a uint32
// length then "name=value" with a binary value), a uint32 data length, the data.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

namespace ddslam::rosbag::ros1 {

// The file's first line.
inline constexpr char kMagic[] = "#ROSBAG V2.0\n";
inline constexpr size_t kMagicSize = sizeof(kMagic) - 1;

// Record kinds (the header's "op" field).
enum class Op : uint8_t {
  kMessageData = 0x02,
  kBagHeader = 0x03,
  kIndexData = 0x04,
  kChunk = 0x05,
  kChunkInfo = 0x06,
  kConnection = 0x07,
};

// One record: its header fields and where its data lies in the buffer it was read from.
struct Record {
  uint64_t offset = 0;  // of its header length, in the file or the chunk it was read from
  std::string where;    // "FILE: record at offset N" (errors start with it)
  std::map<std::string, std::string> fields;
  const uint8_t* data = nullptr;
  uint32_t data_size = 0;

  Op op() const;
  uint32_t U32(const std::string& name) const;
  uint64_t U64(const std::string& name) const;
  // A time field (uint32 sec, uint32 nsec) in nanoseconds.
  int64_t TimeNs(const std::string& name) const;
  const std::string& Text(const std::string& name) const;
  bool Has(const std::string& name) const { return fields.count(name) > 0; }
};

// Parses "name=value" fields from `size` bytes; throws BagError naming `where`.
std::map<std::string, std::string> ParseFields(const uint8_t* bytes, size_t size, const std::string& where);

// Reads the record at `pos` of an in-memory buffer; `next` is set past it. Errors name the record
// as `where_prefix` "record at offset" `base_offset + pos`. Throws BagError.
Record RecordAt(const uint8_t* buffer, size_t size, size_t pos, size_t& next, const std::string& where_prefix,
                uint64_t base_offset = 0);

// Reads a uint32 / uint64 little endian.
uint32_t LoadU32(const uint8_t* p);
uint64_t LoadU64(const uint8_t* p);

}  // namespace ddslam::rosbag::ros1
