// MCAP reader (see mcap_reader.hpp).
#include "rosbag/mcap_reader.hpp"

#include <cstring>

#include "rosbag/chunk_codec.hpp"

namespace ddslam::rosbag {

using mcap::RecordParser;

bool IsMcapFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[sizeof mcap::kMagic] = {};
  return in.read(magic, sizeof magic) && std::memcmp(magic, mcap::kMagic, sizeof magic) == 0;
}

McapReader::McapReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw BagError(path + ": cannot open");
  in_.seekg(0, std::ios::end);
  file_size_ = static_cast<uint64_t>(in_.tellg());
  in_.seekg(0);
  std::vector<uint8_t> bytes;
  if (!ReadBytes(sizeof mcap::kMagic, bytes) || std::memcmp(bytes.data(), mcap::kMagic, sizeof mcap::kMagic) != 0)
    Fail(0, "not an MCAP file (no leading magic)");
  if (!ReadBytes(mcap::kRecordPrefixBytes, bytes)) Fail(position_, "truncated: no header record");
  RecordParser prefix(bytes.data(), bytes.size());
  const uint8_t opcode = prefix.U8("opcode");
  const uint64_t length = prefix.U64("length");
  if (opcode != mcap::kHeader) Fail(sizeof mcap::kMagic, "the first record is not a header");
  if (length > file_size_ - position_ || !ReadBytes(length, bytes)) Fail(sizeof mcap::kMagic, "truncated header");
  try {
    RecordParser header(bytes.data(), bytes.size());
    profile_ = header.String("header.profile");
  } catch (const std::out_of_range& e) {
    Fail(sizeof mcap::kMagic, e.what());
  }
}

void McapReader::Fail(uint64_t offset, const std::string& what) const {
  throw BagError(path_ + ": offset " + std::to_string(offset) + ": " + what);
}

bool McapReader::ReadBytes(size_t n, std::vector<uint8_t>& out) {
  if (n > file_size_ - position_) return false;  // checked before allocating
  out.resize(n);
  if (n > 0 && !in_.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(n))) return false;
  section_crc_ = Crc32(out.data(), n, section_crc_);
  position_ += n;
  return true;
}

const mcap::Channel* McapReader::FindChannel(uint16_t id) const {
  const auto it = channels_.find(id);
  return it == channels_.end() ? nullptr : &it->second;
}

const mcap::Schema* McapReader::FindSchema(uint16_t id) const {
  const auto it = schemas_.find(id);
  return it == schemas_.end() ? nullptr : &it->second;
}

std::optional<McapMessage> McapReader::Next() {
  while (!done_) {
    // Records left in the current chunk first.
    while (chunk_pos_ < chunk_.size()) {
      const uint64_t at = chunk_offset_;
      if (chunk_.size() - chunk_pos_ < mcap::kRecordPrefixBytes) Fail(at, "chunk: a record prefix is cut off");
      RecordParser prefix(chunk_.data() + chunk_pos_, mcap::kRecordPrefixBytes);
      const uint8_t opcode = prefix.U8("opcode");
      const uint64_t length = prefix.U64("length");
      const size_t start = chunk_pos_ + mcap::kRecordPrefixBytes;
      if (length > chunk_.size() - start)
        Fail(at, "chunk: a record at " + std::to_string(chunk_pos_) + " claims " + std::to_string(length) +
                     " bytes, the chunk has " + std::to_string(chunk_.size() - start) + " left");
      chunk_pos_ = start + length;
      if (auto message = Handle(opcode, chunk_.data() + start, length, at, true)) return message;
    }
    const uint64_t offset = position_;
    const uint32_t crc_before = section_crc_;
    std::vector<uint8_t> prefix_bytes;
    if (!ReadBytes(mcap::kRecordPrefixBytes, prefix_bytes)) {
      if (allow_truncated_ && !in_summary_) {
        truncated_ = done_ = true;
        return std::nullopt;
      }
      Fail(offset, "truncated: the file ends without a footer");
    }
    RecordParser prefix(prefix_bytes.data(), prefix_bytes.size());
    const uint8_t opcode = prefix.U8("opcode");
    const uint64_t length = prefix.U64("length");
    if (opcode == mcap::kDataEnd && !in_summary_) {
      // The data section's CRC covers everything before this record.
      if (!ReadBytes(length, record_) || length < 4) Fail(offset, "truncated data end record");
      const uint32_t declared = RecordParser(record_.data(), record_.size()).U32("data_section_crc");
      if (declared != 0) {
        if (declared != crc_before) Fail(offset, "data section CRC mismatch (the file is corrupt)");
        ++stats_.crcs_checked;
      }
      in_summary_ = true;
      summary_start_ = position_;
      section_crc_ = 0;
      continue;
    }
    if (opcode == mcap::kFooter) {
      if (length != mcap::kFooterContentBytes || !ReadBytes(length, record_)) Fail(offset, "truncated or bad footer");
      // The summary CRC covers the summary up to the footer's summary_offset_start field.
      const uint32_t through_footer =
          Crc32(record_.data(), 16, Crc32(prefix_bytes.data(), prefix_bytes.size(), crc_before));
      RecordParser footer(record_.data(), record_.size());
      const uint64_t summary_start = footer.U64("summary_start");
      footer.U64("summary_offset_start");
      const uint32_t declared = footer.U32("summary_crc");
      stats_.has_summary = summary_start != 0;
      if (declared != 0 && summary_start != 0) {
        if (summary_start != summary_start_) Fail(offset, "footer: summary_start does not point at the summary");
        if (declared != through_footer) Fail(offset, "summary CRC mismatch (the file is corrupt)");
        ++stats_.crcs_checked;
      }
      std::vector<uint8_t> magic;
      if (!ReadBytes(sizeof mcap::kMagic, magic) || std::memcmp(magic.data(), mcap::kMagic, sizeof mcap::kMagic) != 0)
        Fail(position_, "no trailing magic after the footer");
      done_ = true;
      return std::nullopt;
    }
    if (!ReadBytes(length, record_)) {
      if (allow_truncated_ && !in_summary_) {
        truncated_ = done_ = true;
        return std::nullopt;
      }
      Fail(offset, "truncated: a record claims " + std::to_string(length) + " bytes, the file has " +
                       std::to_string(file_size_ - position_) + " left");
    }
    if (opcode == 0) Fail(offset, "opcode 0 is reserved (not an MCAP record)");
    if (in_summary_) continue;  // schemas and channels repeat what the data section said
    if (opcode == mcap::kChunk) {
      ReadChunk(record_, offset);
      continue;
    }
    if (auto message = Handle(opcode, record_.data(), record_.size(), offset, false)) return message;
  }
  return std::nullopt;
}

std::optional<McapMessage> McapReader::Handle(uint8_t opcode, const uint8_t* content, size_t size, uint64_t offset,
                                              bool in_chunk) {
  try {
    RecordParser r(content, size);
    if (opcode == mcap::kSchema) {
      mcap::Schema s;
      s.id = r.U16("schema.id");
      s.name = r.String("schema.name");
      s.encoding = r.String("schema.encoding");
      s.data = r.Bytes32("schema.data");
      if (s.id == 0) Fail(offset, "schema id 0 is reserved");
      schemas_[s.id] = std::move(s);
    } else if (opcode == mcap::kChannel) {
      mcap::Channel c;
      c.id = r.U16("channel.id");
      c.schema_id = r.U16("channel.schema_id");
      c.topic = r.String("channel.topic");
      c.message_encoding = r.String("channel.message_encoding");
      c.metadata = r.StringMap("channel.metadata");
      if (c.schema_id != 0 && schemas_.count(c.schema_id) == 0)
        Fail(offset,
             "channel " + c.topic + " names schema " + std::to_string(c.schema_id) + ", which comes nowhere before it");
      channels_[c.id] = std::move(c);
    } else if (opcode == mcap::kMessage) {
      McapMessage m;
      m.channel_id = r.U16("message.channel_id");
      m.sequence = r.U32("message.sequence");
      m.log_time_ns = r.U64("message.log_time");
      m.publish_time_ns = r.U64("message.publish_time");
      m.data.assign(r.rest(), r.rest() + r.remaining());
      if (channels_.count(m.channel_id) == 0)
        Fail(offset, "a message of channel " + std::to_string(m.channel_id) + ", which comes nowhere before it");
      return m;
    } else if (opcode == mcap::kChunk && in_chunk) {
      Fail(offset, "a chunk inside a chunk");
    }
    // Other records (indexes, attachments, metadata, statistics, unknown opcodes) carry no messages.
  } catch (const std::out_of_range& e) {
    Fail(offset, std::string(in_chunk ? "chunk: " : "") + e.what());
  }
  return std::nullopt;
}

void McapReader::ReadChunk(const std::vector<uint8_t>& content, uint64_t offset) {
  std::string compression;
  uint64_t uncompressed_size = 0;
  uint32_t crc = 0;
  const uint8_t* records = nullptr;
  uint64_t records_size = 0;
  try {
    RecordParser r(content.data(), content.size());
    r.U64("chunk.message_start_time");
    r.U64("chunk.message_end_time");
    uncompressed_size = r.U64("chunk.uncompressed_size");
    crc = r.U32("chunk.uncompressed_crc");
    compression = r.String("chunk.compression");
    records_size = r.U64("chunk.records length");
    if (records_size > r.remaining())
      Fail(offset, "chunk: records claim " + std::to_string(records_size) + " bytes, the record has " +
                       std::to_string(r.remaining()));
    records = r.rest();
  } catch (const std::out_of_range& e) {
    Fail(offset, std::string("chunk: ") + e.what());
  }
  if (!KnownCompression(compression))
    Fail(offset, "chunk compression '" + compression + "' is not supported (zstd, lz4 or none)");
  try {
    Decompress(compression, records, records_size, uncompressed_size, chunk_);
  } catch (const CodecError& e) {
    Fail(offset, std::string("chunk: ") + e.what());
  }
  if (crc != 0) {
    if (Crc32(chunk_.data(), chunk_.size()) != crc) Fail(offset, "chunk CRC mismatch (the chunk is corrupt)");
    ++stats_.crcs_checked;
  }
  ++stats_.chunks;
  chunk_pos_ = 0;
  chunk_offset_ = offset;
}

}  // namespace ddslam::rosbag
