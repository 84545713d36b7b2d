#pragma once
// Reads an MCAP file front to back, indexed or not: schemas, channels and messages in file order,
// inside chunks (none, zstd, lz4) or not. Checks what the format lets a reader check: the magic at
// both ends, every record's length against the file, each chunk's CRC, the data section's CRC and
// the summary's CRC. Sizes read from the file are checked against what is there before anything is
// allocated. Errors name the file and the byte offset of the record.
#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rosbag/mcap_records.hpp"

namespace ddslam::rosbag {

// A malformed or unreadable bag: what() is "FILE: offset N: what is wrong" (or "FILE: row N: ...").
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One message record.
struct McapMessage {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time_ns = 0;
  uint64_t publish_time_ns = 0;
  std::vector<uint8_t> data;
};

// What the reader checked, for the user.
struct McapReadStats {
  size_t chunks = 0;
  size_t crcs_checked = 0;  // chunk, data section and summary CRCs that were present and matched
  bool has_summary = false;
};

class McapReader {
 public:
  // Opens the file and reads the magic and header; throws BagError.
  explicit McapReader(const std::string& path);

  // The next message in file order, or nullopt after the footer and trailing magic. A file cut
  // short (a recorder killed mid-chunk) throws BagError naming the offset; with `allow_truncated`
  // it ends at the last whole record instead and truncated() says so.
  std::optional<McapMessage> Next();

  const std::string& profile() const { return profile_; }
  const std::string& path() const { return path_; }
  const mcap::Channel* FindChannel(uint16_t id) const;
  const mcap::Schema* FindSchema(uint16_t id) const;
  const std::map<uint16_t, mcap::Channel>& channels() const { return channels_; }
  const McapReadStats& stats() const { return stats_; }
  void set_allow_truncated(bool allow) { allow_truncated_ = allow; }
  bool truncated() const { return truncated_; }

 private:
  [[noreturn]] void Fail(uint64_t offset, const std::string& what) const;
  // Reads `n` bytes at the current position into `out`; false at a short read.
  bool ReadBytes(size_t n, std::vector<uint8_t>& out);
  // Handles one record of the data section (or of a chunk); a message is returned.
  std::optional<McapMessage> Handle(uint8_t opcode, const uint8_t* content, size_t size, uint64_t offset,
                                    bool in_chunk);
  void ReadChunk(const std::vector<uint8_t>& content, uint64_t offset);

  std::string path_;
  std::ifstream in_;
  uint64_t file_size_ = 0;
  uint64_t position_ = 0;
  std::string profile_;
  std::map<uint16_t, mcap::Schema> schemas_;
  std::map<uint16_t, mcap::Channel> channels_;
  McapReadStats stats_;
  uint32_t section_crc_ = 0;  // running CRC of the data section, then of the summary
  bool in_summary_ = false;
  uint64_t summary_start_ = 0;
  bool done_ = false;
  bool allow_truncated_ = false;
  bool truncated_ = false;
  // The records of the chunk being read (uncompressed) and where the next one starts.
  std::vector<uint8_t> chunk_;
  size_t chunk_pos_ = 0;
  uint64_t chunk_offset_ = 0;
  std::vector<uint8_t> record_;
};

// Whether the file starts with the MCAP magic.
bool IsMcapFile(const std::string& path);

}  // namespace ddslam::rosbag
