#pragma once
// ROS 1 messages: the definition text a bag's connection carries (the main type's fields, then each
// type it uses after a "MSG: pkg/Type" line), its MD5 sum as ROS 1 computes it (genmsg's md5 text:
// constants, then builtin fields as written and message fields by their own MD5), and the
// conversion of ROS 1 serialized bytes into the ROS 2 CDR of the same message (docs/rosbag.md).
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ddslam::rosbag {

// Message definitions (and messages) nested deeper than this are refused (a recursive definition).
inline constexpr int kRos1MaxNesting = 32;

// A malformed definition or message; what() names the type, field and byte offset.
class Ros1Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One field of a ROS 1 message.
struct Ros1Field {
  std::string name;
  std::string written_type;  // as the definition spells it, e.g. "float64[36]", "Header"
  std::string base_type;     // a builtin ("float32", "time", "string") or "pkg/Type"
  bool is_array = false;
  std::optional<uint32_t> fixed_length;  // T[N]; nullopt with is_array: T[] (a uint32 count first)
};

// One constant (`uint8 INT8=1`): serialized nowhere, but part of the MD5 text.
struct Ros1Constant {
  std::string type;
  std::string name;
  std::string value;
};

// One message type of a definition.
struct Ros1Type {
  std::string full_name;  // pkg/Type
  std::vector<Ros1Constant> constants;
  std::vector<Ros1Field> fields;
};

// A connection's message definition: the main type and every type it uses.
class Ros1Definition {
 public:
  // Parses `text` as the definition of `main_type` (pkg/Type); throws Ros1Error naming the line.
  static Ros1Definition Parse(const std::string& main_type, const std::string& text);

  const Ros1Type& main() const { return types_.at(main_name_); }
  // The type named pkg/Type, or nullptr.
  const Ros1Type* Find(const std::string& full_name) const;
  // ROS 1's MD5 sum of the main type (what a connection's md5sum must say).
  std::string Md5() const;

 private:
  std::string TypeMd5(const std::string& full_name, int depth) const;
  std::string main_name_;
  std::map<std::string, Ros1Type> types_;
};

// Whether `type` is one of ROS 1's builtin field types (primitives, string, time, duration).
bool IsRos1Builtin(const std::string& type);
// Bytes of a fixed-size builtin in both serializations (0 for string, time and duration).
size_t Ros1PrimitiveBytes(const std::string& type);

// The ROS 2 name of a ROS 1 type: pkg/Type -> pkg/msg/Type, and tf/tfMessage -> tf2_msgs/msg/TFMessage
// (the message ROS 2's tf2 took its place with, the same fields).
std::string Ros2TypeName(const std::string& ros1_type);

// The ROS 1 MD5 sums of the messages ddslam reads from ROS 1 bags, by ROS 1 type; a connection of
// one of these types whose md5sum differs is refused.
const std::map<std::string, std::string>& KnownRos1Md5s();

// Converts one ROS 1 serialized message of `definition`'s main type into ROS 2 CDR (XCDR1 little
// endian, with its 4-byte encapsulation header): std_msgs/Header loses its seq, time and duration
// become builtin_interfaces' (sec, nanosec). Every byte must be used. Throws Ros1Error naming the
// field and the offset.
std::vector<uint8_t> Ros1ToCdr(const Ros1Definition& definition, const uint8_t* data, size_t size);

// The inverse: ROS 2 CDR of `definition`'s main type into ROS 1 bytes, std_msgs/Header given `seq`.
// Throws Ros1Error naming the field and the offset.
std::vector<uint8_t> CdrToRos1(const Ros1Definition& definition, const uint8_t* cdr, size_t size, uint32_t seq = 0);

}  // namespace ddslam::rosbag
