// .msg text from the run-time IDL schema (see ros2msg.hpp).
#include "transport/ros2msg.hpp"

#include <set>
#include <vector>

namespace ddslam::idl {
namespace {

// "sensor_msgs::msg::dds_::LaserScan_" -> "sensor_msgs/LaserScan" (how .msg files name other types).
std::string MsgTypeName(const std::string& dds_type_name) {
  const std::string ros = RosTypeName(dds_type_name);  // sensor_msgs/msg/LaserScan
  const size_t first = ros.find('/'), last = ros.rfind('/');
  return first == last ? ros : ros.substr(0, first) + ros.substr(last);
}

std::string PrimitiveName(TypeKind kind) {
  switch (kind) {
    case TypeKind::kBool: return "bool";
    case TypeKind::kChar: return "char";
    case TypeKind::kInt8: return "int8";
    case TypeKind::kUint8: return "uint8";
    case TypeKind::kInt16: return "int16";
    case TypeKind::kUint16: return "uint16";
    case TypeKind::kInt32: return "int32";
    case TypeKind::kUint32: return "uint32";
    case TypeKind::kInt64: return "int64";
    case TypeKind::kUint64: return "uint64";
    case TypeKind::kFloat32: return "float32";
    case TypeKind::kFloat64: return "float64";
    case TypeKind::kString: return "string";
    case TypeKind::kSequence:
    case TypeKind::kStruct: break;
  }
  return "?";
}

std::string TypeText(const TypeRef& type) {
  if (type.kind == TypeKind::kStruct) return MsgTypeName(type.struct_name);
  if (type.kind == TypeKind::kSequence) return TypeText(*type.element) + "[]";
  return PrimitiveName(type.kind);
}

// IDL constant types in .msg spelling (the IDL writes int32 etc. as the .msg does).
std::string ConstantType(const std::string& idl_type) {
  if (idl_type == "double") return "float64";
  if (idl_type == "float") return "float32";
  if (idl_type == "octet") return "byte";
  if (idl_type == "boolean") return "bool";
  return idl_type;
}

const StructDef& Require(const Schema& schema, const std::string& name) {
  const StructDef* def = schema.Find(name);
  if (def == nullptr) throw IdlError(name + ": not a type of the schema");
  return *def;
}

void CollectDependencies(const Schema& schema, const StructDef& def, std::set<std::string>& seen,
                         std::vector<const StructDef*>& order) {
  for (const Field& f : def.fields) {
    const TypeRef* t = &f.type;
    if (t->kind == TypeKind::kSequence) t = t->element.get();
    if (t->kind != TypeKind::kStruct || !seen.insert(t->struct_name).second) continue;
    const StructDef& dep = Require(schema, t->struct_name);
    order.push_back(&dep);
    CollectDependencies(schema, dep, seen, order);
  }
}

}  // namespace

std::string MsgDefinition(const Schema& schema, const std::string& dds_type_name) {
  const StructDef& def = Require(schema, dds_type_name);
  std::string text;
  // pkg::msg::dds_::Type_ keeps its constants in pkg::msg::Type_Constants.
  const size_t dds = dds_type_name.find("::dds_::");
  if (dds != std::string::npos) {
    const std::string scope = dds_type_name.substr(0, dds) + "::" + dds_type_name.substr(dds + 8) + "Constants::";
    for (const Constant& c : schema.ConstantsIn(scope))
      text += ConstantType(c.type) + " " + c.name + "=" + c.value + "\n";
  }
  for (const Field& f : def.fields) {
    // IDL fixed arrays are T name[N]; .msg writes T[N] name.
    text += TypeText(f.type) + (f.array_size > 0 ? "[" + std::to_string(f.array_size) + "]" : "") + " " + f.name + "\n";
  }
  return text;
}

std::string Ros2MsgSchema(const Schema& schema, const std::string& dds_type_name) {
  std::string text = MsgDefinition(schema, dds_type_name);
  std::set<std::string> seen{dds_type_name};
  std::vector<const StructDef*> order;
  CollectDependencies(schema, Require(schema, dds_type_name), seen, order);
  for (const StructDef* dep : order) {
    text +=
        std::string(80, '=') + "\nMSG: " + MsgTypeName(dep->full_name) + "\n" + MsgDefinition(schema, dep->full_name);
  }
  return text;
}

}  // namespace ddslam::idl
