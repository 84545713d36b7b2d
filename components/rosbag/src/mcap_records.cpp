// Little-endian record building and bounded parsing (see mcap_records.hpp).
#include "rosbag/mcap_records.hpp"

#include <stdexcept>

namespace ddslam::rosbag::mcap {

RecordBuilder& RecordBuilder::Le(uint64_t v, int n) {
  for (int i = 0; i < n; ++i) bytes_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  return *this;
}

RecordBuilder& RecordBuilder::Raw(const uint8_t* data, size_t size) {
  bytes_.insert(bytes_.end(), data, data + size);
  return *this;
}

RecordBuilder& RecordBuilder::String(const std::string& s) {
  U32(static_cast<uint32_t>(s.size()));
  return Raw(reinterpret_cast<const uint8_t*>(s.data()), s.size());
}

RecordBuilder& RecordBuilder::Bytes32(const std::vector<uint8_t>& b) {
  U32(static_cast<uint32_t>(b.size()));
  return Raw(b.data(), b.size());
}

RecordBuilder& RecordBuilder::StringMap(const std::map<std::string, std::string>& map) {
  RecordBuilder entries;
  for (const auto& [key, value] : map) entries.String(key).String(value);
  U32(static_cast<uint32_t>(entries.bytes().size()));
  return Raw(entries.bytes().data(), entries.bytes().size());
}

uint64_t RecordParser::Le(int n, const char* field) {
  if (remaining() < static_cast<size_t>(n))
    throw std::out_of_range(std::string(field) + ": record ends after " + std::to_string(pos_) + " bytes");
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<uint64_t>(data_[pos_ + i]) << (8 * i);
  pos_ += n;
  return v;
}

void RecordParser::Skip(size_t n, const char* field) {
  if (remaining() < n)
    throw std::out_of_range(std::string(field) + ": " + std::to_string(n) + " bytes claimed, " +
                            std::to_string(remaining()) + " left in the record");
  pos_ += n;
}

std::string RecordParser::String(const char* field) {
  const size_t n = U32(field);
  const size_t at = pos_;
  Skip(n, field);
  return std::string(reinterpret_cast<const char*>(data_ + at), n);
}

std::vector<uint8_t> RecordParser::Bytes32(const char* field) {
  const size_t n = U32(field);
  const size_t at = pos_;
  Skip(n, field);
  return std::vector<uint8_t>(data_ + at, data_ + at + n);
}

void RecordParser::SkipPrefixed32(const char* field) { Skip(U32(field), field); }

std::map<std::string, std::string> RecordParser::StringMap(const char* field) {
  const size_t n = U32(field);
  if (remaining() < n) Skip(n, field);  // throws with the sizes
  RecordParser entries(data_ + pos_, n);
  pos_ += n;
  std::map<std::string, std::string> out;
  while (entries.remaining() > 0) {
    std::string key = entries.String(field);
    out[key] = entries.String(field);
  }
  return out;
}

}  // namespace ddslam::rosbag::mcap
