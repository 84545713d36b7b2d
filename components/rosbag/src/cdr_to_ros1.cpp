// ROS 2 CDR into ROS 1 serialized messages (see ros1_message.hpp), the inverse of Ros1ToCdr.
#include <cstring>

#include "byte_cursor.hpp"
#include "rosbag/ros1_message.hpp"

namespace ddslam::rosbag {
namespace {

// Checks the encapsulation header: XCDR1 little endian (00 01).
const uint8_t* PlainCdr(const uint8_t* data, size_t size) {
  if (size < 4 || data[0] != 0x00 || data[1] != 0x01)
    throw Ros1Error("not little-endian plain CDR (the encapsulation header is not 00 01)");
  return data;
}

class ToRos1 {
 public:
  ToRos1(const Ros1Definition& d, const uint8_t* data, size_t size, uint32_t seq)
      : definition_(d), in_(PlainCdr(data, size), size, 4), seq_(seq) {}

  std::vector<uint8_t> Run() {
    Message(definition_.main(), 0);
    if (in_.left() > 3)  // CDR may end with padding to 4 bytes
      throw Ros1Error(definition_.main().full_name + ": " + std::to_string(in_.left()) +
                      " CDR bytes after the last field");
    return std::move(out_);
  }

 private:
  void U32(uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }

  void Message(const Ros1Type& type, int depth) {
    if (depth > kRos1MaxNesting) throw Ros1Error(type.full_name + ": nested deeper than 32");
    for (const Ros1Field& field : type.fields) {
      const std::string what = type.full_name + "." + field.name;
      if (type.full_name == "std_msgs/Header" && field.name == "seq") {
        U32(seq_);  // ROS 2 has none: the writer's count
        continue;
      }
      if (!field.is_array) {
        Value(field.base_type, what, depth);
        continue;
      }
      uint32_t count = field.fixed_length ? *field.fixed_length : in_.U32(4, what + " length");
      if (!field.fixed_length) U32(count);
      if (const size_t size = Ros1PrimitiveBytes(field.base_type); size > 0) {
        const uint8_t* p = in_.Take(static_cast<size_t>(count) * size, count > 0 ? size : 1, what);
        out_.insert(out_.end(), p, p + static_cast<size_t>(count) * size);
        continue;
      }
      if (count > in_.left())
        throw Ros1Error(what + ": " + std::to_string(count) + " items claimed, " + std::to_string(in_.left()) +
                        " bytes left");
      for (uint32_t i = 0; i < count; ++i) Value(field.base_type, what + "[" + std::to_string(i) + "]", depth);
    }
  }

  void Value(const std::string& type, const std::string& what, int depth) {
    if (const size_t size = Ros1PrimitiveBytes(type); size > 0) {
      const uint8_t* p = in_.Take(size, size, what);
      out_.insert(out_.end(), p, p + size);
    } else if (type == "string") {
      const uint32_t length = in_.U32(4, what + " length");
      const uint8_t* p = in_.Take(length, 1, what);
      if (length == 0 || p[length - 1] != 0) throw Ros1Error(what + ": a CDR string without its NUL");
      U32(length - 1);
      out_.insert(out_.end(), p, p + length - 1);
    } else if (type == "time" || type == "duration") {
      U32(in_.U32(4, what + " sec"));
      U32(in_.U32(4, what + " nanosec"));
    } else {
      Message(*definition_.Find(type), depth + 1);
    }
  }

  const Ros1Definition& definition_;
  ByteCursor in_;  // CDR: aligned from after the encapsulation header
  uint32_t seq_;
  std::vector<uint8_t> out_;
};

}  // namespace

std::vector<uint8_t> CdrToRos1(const Ros1Definition& definition, const uint8_t* cdr, size_t size, uint32_t seq) {
  return ToRos1(definition, cdr, size, seq).Run();
}

}  // namespace ddslam::rosbag
