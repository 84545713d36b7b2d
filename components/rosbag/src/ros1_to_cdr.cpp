// ROS 1 serialized messages into ROS 2 CDR (see ros1_message.hpp). ROS 1 writes fields packed
// (little endian, no alignment; strings and T[] as a uint32 length then the items; T[N] without
// one); CDR aligns each primitive to its size from the payload's start and ends strings with NUL.
#include <cstring>

#include "byte_cursor.hpp"
#include "rosbag/ros1_message.hpp"

namespace ddslam::rosbag {
namespace {

constexpr uint32_t kMaxItemsOfEmptyType = 1u << 16;  // T[] of a type that takes no bytes
constexpr int64_t kNanosecondsPerSecond = 1000000000;

// Writes XCDR1 little endian after the 4-byte encapsulation header.
class CdrOutput {
 public:
  CdrOutput() { bytes_ = {0x00, 0x01, 0x00, 0x00}; }
  void Align(size_t n) {
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back(0);
  }
  void Append(const uint8_t* p, size_t n) { bytes_.insert(bytes_.end(), p, p + n); }
  void U32(uint32_t v) {
    Align(4);
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void I32(int32_t v) { U32(static_cast<uint32_t>(v)); }
  std::vector<uint8_t> Release() { return std::move(bytes_); }

 private:
  std::vector<uint8_t> bytes_;
};

class Converter {
 public:
  Converter(const Ros1Definition& d, const uint8_t* data, size_t size) : definition_(d), in_(data, size, 0) {}

  std::vector<uint8_t> Run() {
    Message(definition_.main(), 0);
    if (in_.left() != 0)
      throw Ros1Error(definition_.main().full_name + ": " + std::to_string(in_.left()) +
                      " bytes after the last field (offset " + std::to_string(in_.pos()) + ")");
    return out_.Release();
  }

 private:
  void Message(const Ros1Type& type, int depth) {
    if (depth > kRos1MaxNesting) throw Ros1Error(type.full_name + ": nested deeper than 32");
    for (const Ros1Field& field : type.fields) {
      const std::string what = type.full_name + "." + field.name;
      if (type.full_name == "std_msgs/Header" && field.name == "seq") {
        in_.Take(4, 1, what);  // ROS 2's Header has no sequence number
        continue;
      }
      if (!field.is_array) {
        Value(field.base_type, what, depth);
        continue;
      }
      uint32_t count = 0;
      if (field.fixed_length) {
        count = *field.fixed_length;
      } else {
        count = in_.U32(1, what + " length");
        out_.U32(count);
      }
      Items(field.base_type, count, what, depth);
    }
  }

  void Items(const std::string& type, uint32_t count, const std::string& what, int depth) {
    const size_t size = Ros1PrimitiveBytes(type);
    if (size > 0) {  // packed in ROS 1, naturally aligned and contiguous in CDR
      const uint8_t* p = in_.Take(static_cast<size_t>(count) * size, 1, what);
      if (count > 0) out_.Align(size);
      out_.Append(p, static_cast<size_t>(count) * size);
      return;
    }
    const size_t min_bytes = MinBytes(type, depth);
    if ((min_bytes > 0 && count > in_.left() / min_bytes) || (min_bytes == 0 && count > kMaxItemsOfEmptyType))
      throw Ros1Error(what + ": " + std::to_string(count) + " items claimed at offset " + std::to_string(in_.pos()) +
                      ", " + std::to_string(in_.left()) + " bytes left");
    for (uint32_t i = 0; i < count; ++i) Value(type, what + "[" + std::to_string(i) + "]", depth);
  }

  void Value(const std::string& type, const std::string& what, int depth) {
    if (const size_t size = Ros1PrimitiveBytes(type); size > 0) {
      const uint8_t* p = in_.Take(size, 1, what);
      out_.Align(size);
      out_.Append(p, size);
    } else if (type == "string") {
      const uint32_t length = in_.U32(1, what + " length");
      const uint8_t* p = in_.Take(length, 1, what);
      out_.U32(length + 1);
      out_.Append(p, length);
      const uint8_t nul = 0;
      out_.Append(&nul, 1);
    } else if (type == "time" || type == "duration") {
      Stamp(type == "time", what);
    } else {
      Message(*definition_.Find(type), depth + 1);
    }
  }

  // time (uint32 sec, uint32 nsec) and duration (int32, int32) as builtin_interfaces' (int32 sec,
  // uint32 nanosec), the nanoseconds carried into the seconds.
  void Stamp(bool is_time, const std::string& what) {
    const uint32_t raw_sec = in_.U32(1, what + " sec");
    const uint32_t raw_nsec = in_.U32(1, what + " nsec");
    const int64_t sec = is_time ? static_cast<int64_t>(raw_sec) : static_cast<int32_t>(raw_sec);
    const int64_t nsec = is_time ? static_cast<int64_t>(raw_nsec) : static_cast<int32_t>(raw_nsec);
    const int64_t total = sec * kNanosecondsPerSecond + nsec;
    int64_t out_sec = total / kNanosecondsPerSecond;
    int64_t out_nsec = total % kNanosecondsPerSecond;
    if (out_nsec < 0) {
      out_nsec += kNanosecondsPerSecond;
      --out_sec;
    }
    if (out_sec > INT32_MAX || out_sec < INT32_MIN)
      throw Ros1Error(what + ": " + std::to_string(out_sec) + " s does not fit ROS 2's int32 seconds");
    out_.I32(static_cast<int32_t>(out_sec));
    out_.U32(static_cast<uint32_t>(out_nsec));
  }

  // The fewest ROS 1 bytes a value of `type` takes (bounds item counts before looping over them).
  size_t MinBytes(const std::string& type, int depth) const {
    if (const size_t size = Ros1PrimitiveBytes(type); size > 0) return size;
    if (type == "string") return 4;
    if (type == "time" || type == "duration") return 8;
    if (depth > kRos1MaxNesting) return 0;
    size_t total = 0;
    for (const Ros1Field& f : definition_.Find(type)->fields) {
      if (!f.is_array) {
        total += MinBytes(f.base_type, depth + 1);
      } else if (!f.fixed_length) {
        total += 4;
      } else {
        total += static_cast<size_t>(*f.fixed_length) * MinBytes(f.base_type, depth + 1);
      }
    }
    return total;
  }

  const Ros1Definition& definition_;
  ByteCursor in_;  // ROS 1 bytes: packed, never aligned
  CdrOutput out_;
};

}  // namespace

std::vector<uint8_t> Ros1ToCdr(const Ros1Definition& definition, const uint8_t* data, size_t size) {
  return Converter(definition, data, size).Run();
}

}  // namespace ddslam::rosbag
