#pragma once
// A run-time model of the project's IDL (the subset it uses: modules, @final structs, primitives,
// strings, fixed arrays, unbounded sequences, constants), parsed from the embedded IDL text. It lets
// the transport validate received CDR bytes before deserializing and lets tools print any message.
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ddslam::idl {

// The kind of one IDL type.
enum class TypeKind {
  kBool,
  kChar,
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kFloat32,
  kFloat64,
  kString,
  kSequence,
  kStruct
};

struct StructDef;

// A use of a type in a member declaration.
struct TypeRef {
  TypeKind kind = TypeKind::kInt32;
  std::string struct_name;                // kStruct: fully scoped name
  const StructDef* struct_def = nullptr;  // kStruct: resolved after parsing
  std::shared_ptr<TypeRef> element;       // kSequence: element type
};

// One struct member: `type name[array_size];` (array_size 0 means not an array).
struct Field {
  std::string name;
  TypeRef type;
  uint32_t array_size = 0;
};

// One struct with its fully scoped name, e.g. sensor_msgs::msg::dds_::LaserScan_.
struct StructDef {
  std::string full_name;
  std::vector<Field> fields;
  size_t min_serialized_size = 0;  // lower bound of its CDR size, used to bound sequence counts
};

// A constant declared in a module: `const TYPE NAME = VALUE;` (ROS 2 puts a message's constants in
// the module `pkg::msg::Type_Constants`).
struct Constant {
  std::string type;  // IDL spelling, e.g. int32
  std::string name;
  std::string value;  // as written
};

// Thrown for IDL text the parser does not accept; names the file and line.
class IdlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A set of parsed structs, looked up by DDS type name.
class Schema {
 public:
  // Parses the files (each name + text); throws IdlError on a syntax error or unknown type.
  static Schema Parse(const std::vector<std::pair<std::string, std::string>>& files);
  // The schema of the project's own idl/ directory (parsed once, thread-safe).
  static const Schema& Builtin();

  const StructDef* Find(std::string_view full_name) const;
  std::vector<std::string> TypeNames() const;
  // The constants of a module scope, e.g. "visualization_msgs::msg::Marker_Constants::" (empty if none).
  const std::vector<Constant>& ConstantsIn(const std::string& scope) const;

 private:
  std::map<std::string, std::unique_ptr<StructDef>, std::less<>> structs_;
  std::map<std::string, std::vector<Constant>> constants_;  // by module scope
  friend class SchemaParser;
};

// Size and alignment in CDR of a primitive kind (strings and sequences: 4, the length prefix).
size_t PrimitiveSize(TypeKind kind);

// "sensor_msgs::msg::dds_::LaserScan_" -> "sensor_msgs/msg/LaserScan" (ROS 2 spelling), else unchanged.
std::string RosTypeName(std::string_view dds_type_name);
// The inverse: "sensor_msgs/msg/LaserScan" -> "sensor_msgs::msg::dds_::LaserScan_", else unchanged.
std::string DdsTypeNameOf(std::string_view ros_type_name);

}  // namespace ddslam::idl
