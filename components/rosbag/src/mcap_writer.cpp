// MCAP writer (see mcap_writer.hpp). Record layouts follow the spec's "Records" section.
#include "rosbag/mcap_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <tuple>

#include "rosbag/chunk_codec.hpp"

namespace ddslam::rosbag {

using mcap::RecordBuilder;

McapWriter::McapWriter(const std::string& path, McapWriterOptions options) : path_(path), options_(std::move(options)) {
  if (!KnownCompression(options_.compression))
    throw std::runtime_error(path + ": unknown compression '" + options_.compression + "' (none, zstd or lz4)");
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  Append(mcap::kMagic, sizeof mcap::kMagic);
  AppendRecord(mcap::kHeader, RecordBuilder().String(options_.profile).String(options_.library).bytes());
}

McapWriter::~McapWriter() {
  try {
    Close();
  } catch (const std::exception&) {
    // A destructor cannot report; Close() called explicitly does.
  }
}

void McapWriter::Append(const uint8_t* data, size_t size) {
  if (std::fwrite(data, 1, size, file_) != size)
    throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
  section_crc_ = Crc32(data, size, section_crc_);
  offset_ += size;
}

void McapWriter::AppendRecord(uint8_t opcode, const std::vector<uint8_t>& content) {
  RecordBuilder prefix;
  prefix.U8(opcode).U64(content.size());
  Append(prefix.bytes().data(), prefix.bytes().size());
  Append(content.data(), content.size());
}

namespace {

std::vector<uint8_t> SchemaRecord(const mcap::Schema& s) {
  return RecordBuilder().U16(s.id).String(s.name).String(s.encoding).Bytes32(s.data).bytes();
}

std::vector<uint8_t> ChannelRecord(const mcap::Channel& c) {
  return RecordBuilder()
      .U16(c.id)
      .U16(c.schema_id)
      .String(c.topic)
      .String(c.message_encoding)
      .StringMap(c.metadata)
      .bytes();
}

}  // namespace

uint16_t McapWriter::AddSchema(const std::string& name, const std::string& encoding, const std::vector<uint8_t>& data) {
  if (schemas_.size() >= 65534) throw std::runtime_error(path_ + ": too many schemas");
  mcap::Schema s{static_cast<uint16_t>(schemas_.size() + 1), name, encoding, data};
  AppendRecord(mcap::kSchema, SchemaRecord(s));
  schemas_.push_back(std::move(s));
  return schemas_.back().id;
}

uint16_t McapWriter::AddChannel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                                const std::map<std::string, std::string>& metadata) {
  if (channels_.size() >= 65535) throw std::runtime_error(path_ + ": too many channels");
  mcap::Channel c{static_cast<uint16_t>(channels_.size()), schema_id, topic, message_encoding, metadata};
  AppendRecord(mcap::kChannel, ChannelRecord(c));
  channels_.push_back(std::move(c));
  return channels_.back().id;
}

void McapWriter::Write(uint16_t channel_id, uint64_t log_time_ns, uint64_t publish_time_ns, const uint8_t* data,
                       size_t size) {
  if (closed_) throw std::runtime_error(path_ + ": write after close");
  if (channel_id >= channels_.size())
    throw std::runtime_error(path_ + ": unknown channel " + std::to_string(channel_id));
  const uint32_t sequence = static_cast<uint32_t>(channel_message_counts_[channel_id]);
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  RecordBuilder record;
  record.U8(mcap::kMessage)
      .U64(2 + 4 + 8 + 8 + size)
      .U16(channel_id)
      .U32(sequence)
      .U64(log_time_ns)
      .U64(publish_time_ns);
  chunk_.insert(chunk_.end(), record.bytes().begin(), record.bytes().end());
  chunk_.insert(chunk_.end(), data, data + size);
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  first_ns_ = std::min(first_ns_, log_time_ns);
  last_ns_ = std::max(last_ns_, log_time_ns);
  ++channel_message_counts_[channel_id];
  ++message_count_;
  if (chunk_.size() >= options_.chunk_bytes) FlushChunk();
}

void McapWriter::FlushChunk() {
  if (chunk_.empty()) return;
  Compress(options_.compression, chunk_.data(), chunk_.size(), compressed_);
  ChunkIndexEntry entry;
  entry.start_ns = chunk_start_ns_;
  entry.end_ns = chunk_end_ns_;
  entry.offset = offset_;
  entry.compressed_bytes = compressed_.size();
  entry.uncompressed_bytes = chunk_.size();
  RecordBuilder chunk;
  chunk.U64(chunk_start_ns_)
      .U64(chunk_end_ns_)
      .U64(chunk_.size())
      .U32(Crc32(chunk_.data(), chunk_.size()))
      .String(options_.compression)
      .U64(compressed_.size());
  RecordBuilder prefix;
  prefix.U8(mcap::kChunk).U64(chunk.bytes().size() + compressed_.size());
  Append(prefix.bytes().data(), prefix.bytes().size());
  Append(chunk.bytes().data(), chunk.bytes().size());
  Append(compressed_.data(), compressed_.size());
  entry.length = offset_ - entry.offset;
  const uint64_t index_start = offset_;
  for (const auto& [channel, pairs] : chunk_index_) {
    RecordBuilder index;
    index.U16(channel).U32(static_cast<uint32_t>(pairs.size() * 16));
    for (const auto& [time_ns, at] : pairs) index.U64(time_ns).U64(at);
    entry.message_index_offsets[channel] = offset_;
    AppendRecord(mcap::kMessageIndex, index.bytes());
  }
  entry.message_index_length = offset_ - index_start;
  chunk_indexes_.push_back(std::move(entry));
  chunk_.clear();
  chunk_index_.clear();
  chunk_start_ns_ = UINT64_MAX;
  chunk_end_ns_ = 0;
  if (std::fflush(file_) != 0) throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
}

void McapWriter::Close() {
  if (closed_) return;
  closed_ = true;
  FlushChunk();
  AppendRecord(mcap::kDataEnd, RecordBuilder().U32(section_crc_).bytes());
  // The summary: groups of one opcode each, with a summary offset record per group.
  const uint64_t summary_start = offset_;
  section_crc_ = 0;                                             // from here: the summary's CRC
  std::vector<std::tuple<uint8_t, uint64_t, uint64_t>> groups;  // opcode, start, length
  const auto group = [&](uint8_t opcode, const std::vector<std::vector<uint8_t>>& records) {
    if (records.empty()) return;
    const uint64_t start = offset_;
    for (const auto& r : records) AppendRecord(opcode, r);
    groups.emplace_back(opcode, start, offset_ - start);
  };
  std::vector<std::vector<uint8_t>> records;
  for (const auto& s : schemas_) records.push_back(SchemaRecord(s));
  group(mcap::kSchema, records);
  records.clear();
  for (const auto& c : channels_) records.push_back(ChannelRecord(c));
  group(mcap::kChannel, records);
  RecordBuilder stats;
  stats.U64(message_count_)
      .U16(static_cast<uint16_t>(schemas_.size()))
      .U32(static_cast<uint32_t>(channels_.size()))
      .U32(0)
      .U32(0)
      .U32(static_cast<uint32_t>(chunk_indexes_.size()))
      .U64(message_count_ ? first_ns_ : 0)
      .U64(message_count_ ? last_ns_ : 0);
  RecordBuilder counts;
  for (const auto& [channel, count] : channel_message_counts_) counts.U16(channel).U64(count);
  stats.U32(static_cast<uint32_t>(counts.bytes().size())).Raw(counts.bytes().data(), counts.bytes().size());
  group(mcap::kStatistics, {stats.bytes()});
  records.clear();
  for (const auto& e : chunk_indexes_) {
    RecordBuilder index;
    index.U64(e.start_ns).U64(e.end_ns).U64(e.offset).U64(e.length);
    RecordBuilder offsets;
    for (const auto& [channel, at] : e.message_index_offsets) offsets.U16(channel).U64(at);
    index.U32(static_cast<uint32_t>(offsets.bytes().size())).Raw(offsets.bytes().data(), offsets.bytes().size());
    index.U64(e.message_index_length).String(options_.compression).U64(e.compressed_bytes).U64(e.uncompressed_bytes);
    records.push_back(index.bytes());
  }
  group(mcap::kChunkIndex, records);
  const uint64_t summary_offset_start = offset_;
  for (const auto& [opcode, start, length] : groups)
    AppendRecord(mcap::kSummaryOffset, RecordBuilder().U8(opcode).U64(start).U64(length).bytes());
  RecordBuilder footer;
  footer.U8(mcap::kFooter).U64(mcap::kFooterContentBytes).U64(summary_start).U64(summary_offset_start);
  Append(footer.bytes().data(), footer.bytes().size());
  const uint32_t summary_crc = section_crc_;  // through summary_offset_start, as the spec says
  RecordBuilder crc;
  crc.U32(summary_crc);
  Append(crc.bytes().data(), crc.bytes().size());
  Append(mcap::kMagic, sizeof mcap::kMagic);
  const bool flushed = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
}

}  // namespace ddslam::rosbag
