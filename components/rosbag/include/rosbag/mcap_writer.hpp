#pragma once
// Writes MCAP files as rosbag2 and Foxglove expect them: chunked (optionally zstd or lz4), a CRC on
// every chunk, the data section and the summary, a message index after each chunk, and a summary
// (schemas, channels, statistics, chunk indexes) with its offsets, so readers open it instantly.
// Each finished chunk is flushed to the file, so a process killed mid-recording loses at most the
// chunk being filled; Close() (or the destructor) completes the file.
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "rosbag/mcap_records.hpp"

namespace ddslam::rosbag {

// What the writer produces.
struct McapWriterOptions {
  std::string profile = "ros2";
  std::string library = "ddslam";
  std::string compression = "zstd";      // "", "zstd" or "lz4"
  size_t chunk_bytes = size_t{1} << 20;  // uncompressed chunk size that closes a chunk
};

class McapWriter {
 public:
  // Creates (truncates) `path` and writes the magic and header; throws std::runtime_error naming the file.
  McapWriter(const std::string& path, McapWriterOptions options = {});
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Registers a schema (ids start at 1); the record goes into the data section at once.
  uint16_t AddSchema(const std::string& name, const std::string& encoding, const std::vector<uint8_t>& data);
  // Registers a channel of a schema (ids start at 0).
  uint16_t AddChannel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                      const std::map<std::string, std::string>& metadata);
  // Appends one message to the open chunk (closing it when full). Times in ns since the epoch.
  void Write(uint16_t channel_id, uint64_t log_time_ns, uint64_t publish_time_ns, const uint8_t* data, size_t size);
  // Finishes the last chunk, the data end, summary, summary offsets and footer. Idempotent.
  void Close();

  uint64_t message_count() const { return message_count_; }
  const std::string& path() const { return path_; }

 private:
  void Append(const uint8_t* data, size_t size);  // to the file, updating the section CRC and offset
  void AppendRecord(uint8_t opcode, const std::vector<uint8_t>& content);
  void FlushChunk();

  // Where a finished chunk is, for the summary's chunk index.
  struct ChunkIndexEntry {
    uint64_t start_ns = 0, end_ns = 0;
    uint64_t offset = 0, length = 0;
    std::map<uint16_t, uint64_t> message_index_offsets;
    uint64_t message_index_length = 0;
    uint64_t compressed_bytes = 0, uncompressed_bytes = 0;
  };

  std::string path_;
  McapWriterOptions options_;
  std::FILE* file_ = nullptr;
  uint64_t offset_ = 0;       // bytes written so far
  uint32_t section_crc_ = 0;  // of the data section, then of the summary
  bool closed_ = false;
  std::vector<mcap::Schema> schemas_;
  std::vector<mcap::Channel> channels_;
  std::vector<ChunkIndexEntry> chunk_indexes_;
  std::map<uint16_t, uint64_t> channel_message_counts_;
  uint64_t message_count_ = 0;
  uint64_t first_ns_ = UINT64_MAX, last_ns_ = 0;
  // The chunk being filled: its uncompressed records and, per channel, (log time, offset) pairs.
  std::vector<uint8_t> chunk_;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_index_;
  uint64_t chunk_start_ns_ = UINT64_MAX, chunk_end_ns_ = 0;
  std::vector<uint8_t> compressed_;
};

}  // namespace ddslam::rosbag
