// ROS 1 bag records (see ros1_records.hpp).
#include "ros1_records.hpp"

#include "rosbag/mcap_reader.hpp"

namespace ddslam::rosbag::ros1 {

uint32_t LoadU32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}

uint64_t LoadU64(const uint8_t* p) {
  return static_cast<uint64_t>(LoadU32(p)) | static_cast<uint64_t>(LoadU32(p + 4)) << 32;
}

std::map<std::string, std::string> ParseFields(const uint8_t* bytes, size_t size, const std::string& where) {
  std::map<std::string, std::string> fields;
  size_t pos = 0;
  while (pos < size) {
    if (size - pos < 4) throw BagError(where + ": a header field's length is cut off");
    const uint32_t length = LoadU32(bytes + pos);
    pos += 4;
    if (length > size - pos)
      throw BagError(where + ": a header field of " + std::to_string(length) + " bytes, " + std::to_string(size - pos) +
                     " left in the header");
    const std::string field(reinterpret_cast<const char*>(bytes + pos), length);
    pos += length;
    const size_t equals = field.find('=');
    if (equals == std::string::npos || equals == 0) throw BagError(where + ": a header field without 'name='");
    fields[field.substr(0, equals)] = field.substr(equals + 1);
  }
  return fields;
}

Record RecordAt(const uint8_t* buffer, size_t size, size_t pos, size_t& next, const std::string& where_prefix,
                uint64_t base_offset) {
  Record r;
  r.offset = base_offset + pos;
  r.where = where_prefix + "record at offset " + std::to_string(r.offset);
  if (size - pos < 4) throw BagError(r.where + ": cut off before its header length");
  const uint32_t header_size = LoadU32(buffer + pos);
  if (header_size > size - pos - 4)
    throw BagError(r.where + ": a header of " + std::to_string(header_size) + " bytes, " +
                   std::to_string(size - pos - 4) + " left");
  r.fields = ParseFields(buffer + pos + 4, header_size, r.where);
  const size_t data_length_at = pos + 4 + header_size;
  if (size - data_length_at < 4) throw BagError(r.where + ": cut off before its data length");
  r.data_size = LoadU32(buffer + data_length_at);
  if (r.data_size > size - data_length_at - 4)
    throw BagError(r.where + ": data of " + std::to_string(r.data_size) + " bytes, " +
                   std::to_string(size - data_length_at - 4) + " left");
  r.data = buffer + data_length_at + 4;
  next = data_length_at + 4 + r.data_size;
  return r;
}

Op Record::op() const {
  const std::string& value = Text("op");
  if (value.size() != 1) throw BagError(where + ": field 'op' of " + std::to_string(value.size()) + " bytes, not 1");
  return static_cast<Op>(static_cast<uint8_t>(value[0]));
}

const std::string& Record::Text(const std::string& name) const {
  const auto it = fields.find(name);
  if (it == fields.end()) throw BagError(where + ": no header field '" + name + "'");
  return it->second;
}

uint32_t Record::U32(const std::string& name) const {
  const std::string& value = Text(name);
  if (value.size() != 4)
    throw BagError(where + ": field '" + name + "' of " + std::to_string(value.size()) + " bytes, not 4");
  return LoadU32(reinterpret_cast<const uint8_t*>(value.data()));
}

uint64_t Record::U64(const std::string& name) const {
  const std::string& value = Text(name);
  if (value.size() != 8)
    throw BagError(where + ": field '" + name + "' of " + std::to_string(value.size()) + " bytes, not 8");
  return LoadU64(reinterpret_cast<const uint8_t*>(value.data()));
}

int64_t Record::TimeNs(const std::string& name) const {
  const uint64_t raw = U64(name);
  return static_cast<int64_t>(raw & 0xffffffffu) * 1000000000 + static_cast<int64_t>(raw >> 32);
}

}  // namespace ddslam::rosbag::ros1
