// ROS 1 bag files written as rosbag record writes them (see ros1_bag_writer.hpp).
#include "rosbag/ros1_bag_writer.hpp"

#include <cstring>

#include "ros1_records.hpp"
#include "rosbag/chunk_codec.hpp"
#include "rosbag/mcap_reader.hpp"

namespace ddslam::rosbag {
namespace {

constexpr size_t kBagHeaderRecordBytes = 4096;  // rosbag pads the bag header record to this

void PutU32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

std::string U32Bytes(uint32_t v) {
  std::vector<uint8_t> b;
  PutU32(b, v);
  return std::string(b.begin(), b.end());
}

std::string U64Bytes(uint64_t v) {
  return U32Bytes(static_cast<uint32_t>(v)) + U32Bytes(static_cast<uint32_t>(v >> 32));
}

// A time as ROS 1 writes it: uint32 sec, uint32 nsec.
std::string TimeBytes(int64_t ns) {
  return U32Bytes(static_cast<uint32_t>(ns / 1000000000)) + U32Bytes(static_cast<uint32_t>(ns % 1000000000));
}

std::string Op(uint8_t op) { return std::string(1, static_cast<char>(op)); }

std::vector<uint8_t> FieldBytes(const std::vector<std::pair<std::string, std::string>>& fields) {
  std::vector<uint8_t> out;
  for (const auto& [name, value] : fields) {
    PutU32(out, static_cast<uint32_t>(name.size() + 1 + value.size()));
    out.insert(out.end(), name.begin(), name.end());
    out.push_back('=');
    out.insert(out.end(), value.begin(), value.end());
  }
  return out;
}

std::string CodecOf(const std::string& compression) {
  if (compression == "none") return "";
  if (compression == "bz2" || compression == "lz4") return compression;
  throw BagError("unknown ROS 1 bag compression '" + compression + "' (none, bz2 or lz4)");
}

}  // namespace

Ros1BagWriter::Ros1BagWriter(const std::string& path, const std::string& compression, uint32_t chunk_threshold_bytes)
    : path_(path), compression_(compression), chunk_threshold_(chunk_threshold_bytes) {
  CodecOf(compression);
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw BagError(path + ": cannot be written");
  out_.write(ros1::kMagic, ros1::kMagicSize);
  out_.write(std::string(kBagHeaderRecordBytes, '\0').data(), kBagHeaderRecordBytes);  // filled in by Close()
}

Ros1BagWriter::~Ros1BagWriter() {
  try {
    Close();
  } catch (const std::exception&) {  // a destructor must not throw; Close() reports
  }
}

void Ros1BagWriter::WriteRecord(std::vector<uint8_t>& out,
                                const std::vector<std::pair<std::string, std::string>>& fields,
                                const std::vector<uint8_t>& data) {
  const std::vector<uint8_t> header = FieldBytes(fields);
  PutU32(out, static_cast<uint32_t>(header.size()));
  out.insert(out.end(), header.begin(), header.end());
  PutU32(out, static_cast<uint32_t>(data.size()));
  out.insert(out.end(), data.begin(), data.end());
}

uint32_t Ros1BagWriter::AddConnection(const Ros1ConnectionInfo& connection) {
  connections_.push_back(connection);
  in_chunk_file_.push_back(false);
  return static_cast<uint32_t>(connections_.size() - 1);
}

void Ros1BagWriter::Write(uint32_t connection, int64_t time_ns, const std::vector<uint8_t>& ros1_bytes) {
  if (connection >= connections_.size()) throw BagError(path_ + ": no connection " + std::to_string(connection));
  const Ros1ConnectionInfo& c = connections_[connection];
  if (!in_chunk_file_[connection]) {  // rosbag writes a connection's record before its first message
    std::vector<std::pair<std::string, std::string>> header = {
        {"topic", c.topic}, {"type", c.type}, {"md5sum", c.md5sum}, {"message_definition", c.definition}};
    if (c.latching) header.emplace_back("latching", "1");
    WriteRecord(chunk_, {{"op", Op(0x07)}, {"conn", U32Bytes(connection)}, {"topic", c.topic}}, FieldBytes(header));
    in_chunk_file_[connection] = true;
  }
  if (chunk_index_.empty()) chunk_start_ns_ = chunk_end_ns_ = time_ns;
  chunk_start_ns_ = std::min(chunk_start_ns_, time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, time_ns);
  chunk_index_[connection].push_back({time_ns, static_cast<uint32_t>(chunk_.size())});
  WriteRecord(chunk_, {{"op", Op(0x02)}, {"conn", U32Bytes(connection)}, {"time", TimeBytes(time_ns)}}, ros1_bytes);
  if (chunk_.size() >= chunk_threshold_) FlushChunk();
}

void Ros1BagWriter::FlushChunk() {
  if (chunk_index_.empty()) return;
  std::vector<uint8_t> compressed;
  Compress(CodecOf(compression_), chunk_.data(), chunk_.size(), compressed);
  std::vector<uint8_t> record;
  WriteRecord(
      record,
      {{"op", Op(0x05)}, {"compression", compression_}, {"size", U32Bytes(static_cast<uint32_t>(chunk_.size()))}},
      compressed);
  ChunkRecordInfo info{static_cast<uint64_t>(out_.tellp()), chunk_start_ns_, chunk_end_ns_, {}};
  for (const auto& [id, entries] : chunk_index_) {
    std::vector<uint8_t> data;
    for (const IndexEntry& e : entries) {
      const std::string t = TimeBytes(e.time_ns);
      data.insert(data.end(), t.begin(), t.end());
      PutU32(data, e.offset);
    }
    WriteRecord(record,
                {{"op", Op(0x04)},
                 {"ver", U32Bytes(1)},
                 {"conn", U32Bytes(id)},
                 {"count", U32Bytes(static_cast<uint32_t>(entries.size()))}},
                data);
    info.counts[id] = static_cast<uint32_t>(entries.size());
  }
  out_.write(reinterpret_cast<const char*>(record.data()), static_cast<std::streamsize>(record.size()));
  chunks_.push_back(std::move(info));
  chunk_.clear();
  chunk_index_.clear();
}

void Ros1BagWriter::Close() {
  if (closed_) return;
  closed_ = true;
  FlushChunk();
  const uint64_t index_pos = static_cast<uint64_t>(out_.tellp());
  std::vector<uint8_t> index;
  for (uint32_t id = 0; id < connections_.size(); ++id) {
    const Ros1ConnectionInfo& c = connections_[id];
    std::vector<std::pair<std::string, std::string>> header = {
        {"topic", c.topic}, {"type", c.type}, {"md5sum", c.md5sum}, {"message_definition", c.definition}};
    if (c.latching) header.emplace_back("latching", "1");
    WriteRecord(index, {{"op", Op(0x07)}, {"conn", U32Bytes(id)}, {"topic", c.topic}}, FieldBytes(header));
  }
  for (const ChunkRecordInfo& chunk : chunks_) {
    std::vector<uint8_t> data;
    for (const auto& [id, count] : chunk.counts) {
      PutU32(data, id);
      PutU32(data, count);
    }
    WriteRecord(index,
                {{"op", Op(0x06)},
                 {"ver", U32Bytes(1)},
                 {"chunk_pos", U64Bytes(chunk.position)},
                 {"start_time", TimeBytes(chunk.start_ns)},
                 {"end_time", TimeBytes(chunk.end_ns)},
                 {"count", U32Bytes(static_cast<uint32_t>(chunk.counts.size()))}},
                data);
  }
  out_.write(reinterpret_cast<const char*>(index.data()), static_cast<std::streamsize>(index.size()));
  // The bag header, padded with spaces in its data to 4096 bytes in all, as rosbag pads it.
  const std::vector<uint8_t> fields = FieldBytes({{"op", Op(0x03)},
                                                  {"index_pos", U64Bytes(index_pos)},
                                                  {"conn_count", U32Bytes(static_cast<uint32_t>(connections_.size()))},
                                                  {"chunk_count", U32Bytes(static_cast<uint32_t>(chunks_.size()))}});
  std::vector<uint8_t> header;
  PutU32(header, static_cast<uint32_t>(fields.size()));
  header.insert(header.end(), fields.begin(), fields.end());
  const uint32_t padding = static_cast<uint32_t>(kBagHeaderRecordBytes - header.size() - 4);
  PutU32(header, padding);
  header.insert(header.end(), padding, ' ');
  out_.seekp(static_cast<std::streamoff>(ros1::kMagicSize));
  out_.write(reinterpret_cast<const char*>(header.data()), static_cast<std::streamsize>(header.size()));
  out_.close();
  if (!out_) throw BagError(path_ + ": could not be written in full");
}

}  // namespace ddslam::rosbag
