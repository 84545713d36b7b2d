// ROS 1 message definitions and their MD5 sums (see ros1_message.hpp).
#include <algorithm>
#include <sstream>

#include "md5.hpp"
#include "rosbag/ros1_message.hpp"

namespace ddslam::rosbag {
namespace {

std::string Trim(const std::string& s) {
  const size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

bool IsSeparator(const std::string& line) {
  const std::string t = Trim(line);
  return t.size() >= 3 && t.find_first_not_of('=') == std::string::npos;
}

std::string PackageOf(const std::string& full_name) { return full_name.substr(0, full_name.find('/')); }

// A field's base type resolved as ROS 1 resolves it: builtins stay, Header is std_msgs/Header, a
// name without a package is of the containing type's package.
std::string ResolveType(const std::string& base, const std::string& containing_type) {
  if (IsRos1Builtin(base)) return base;
  if (base == "Header") return "std_msgs/Header";
  if (base.find('/') != std::string::npos) return base;
  return PackageOf(containing_type) + "/" + base;
}

Ros1Field ParseField(const std::string& type_token, const std::string& name, const std::string& containing,
                     const std::string& where) {
  Ros1Field f;
  f.name = name;
  f.written_type = type_token;
  const size_t bracket = type_token.find('[');
  std::string base = type_token.substr(0, bracket);
  if (bracket != std::string::npos) {
    if (type_token.back() != ']') throw Ros1Error(where + ": '" + type_token + "' is not T[] or T[N]");
    f.is_array = true;
    const std::string length = type_token.substr(bracket + 1, type_token.size() - bracket - 2);
    if (!length.empty()) {
      if (length.find_first_not_of("0123456789") != std::string::npos || length.size() > 9)
        throw Ros1Error(where + ": array length '" + length + "' is not a number");
      f.fixed_length = static_cast<uint32_t>(std::stoul(length));
    }
  }
  if (base.empty()) throw Ros1Error(where + ": a field without a type");
  f.base_type = ResolveType(base, containing);
  return f;
}

// One line of a type's section: a field, a constant, or nothing (blank, comment).
void ParseLine(const std::string& raw, Ros1Type& type, const std::string& where) {
  std::string line = raw;
  const size_t equals = line.find('=');
  const size_t hash = line.find('#');
  const bool is_constant = equals != std::string::npos && (hash == std::string::npos || equals < hash);
  std::istringstream head(is_constant ? line.substr(0, equals) : line.substr(0, hash));
  std::string type_token;
  std::string name;
  if (!(head >> type_token)) return;  // blank or comment only
  if (!(head >> name)) throw Ros1Error(where + ": '" + Trim(raw) + "' has a type but no name");
  std::string extra;
  if (head >> extra) throw Ros1Error(where + ": '" + Trim(raw) + "': more than a type and a name");
  if (is_constant) {
    // A string constant's value is the rest of the line, '#' included; others end at a comment.
    std::string value = line.substr(equals + 1);
    if (type_token != "string") value = value.substr(0, value.find('#'));
    type.constants.push_back({type_token, name, Trim(value)});
    return;
  }
  type.fields.push_back(ParseField(type_token, name, type.full_name, where));
}

}  // namespace

bool IsRos1Builtin(const std::string& type) {
  static const char* kBuiltins[] = {"bool",   "int8",    "uint8",   "int16",  "uint16", "int32",    "uint32", "int64",
                                    "uint64", "float32", "float64", "string", "time",   "duration", "byte",   "char"};
  return std::find(std::begin(kBuiltins), std::end(kBuiltins), type) != std::end(kBuiltins);
}

size_t Ros1PrimitiveBytes(const std::string& type) {
  if (type == "bool" || type == "int8" || type == "uint8" || type == "byte" || type == "char") return 1;
  if (type == "int16" || type == "uint16") return 2;
  if (type == "int32" || type == "uint32" || type == "float32") return 4;
  if (type == "int64" || type == "uint64" || type == "float64") return 8;
  return 0;
}

std::string Ros2TypeName(const std::string& ros1_type) {
  if (ros1_type == "tf/tfMessage") return "tf2_msgs/msg/TFMessage";
  const size_t slash = ros1_type.find('/');
  if (slash == std::string::npos) return ros1_type;
  return ros1_type.substr(0, slash) + "/msg/" + ros1_type.substr(slash + 1);
}

const std::map<std::string, std::string>& KnownRos1Md5s() {
  static const std::map<std::string, std::string> known = {
      {"sensor_msgs/LaserScan", "90c7ef2dc6895d81024acba2ac42f369"},
      {"nav_msgs/Odometry", "cd5e73d190d741a2f92e81eda573aca7"},
      {"tf/tfMessage", "94810edda583a504dfda3829e70d7eec"},
      {"tf2_msgs/TFMessage", "94810edda583a504dfda3829e70d7eec"},
      {"sensor_msgs/Imu", "6a62c6daae103f4ff57a132d6f95cec2"},
      {"sensor_msgs/PointCloud2", "1158d486dd51d683ce2f1be655c3c181"},
  };
  return known;
}

Ros1Definition Ros1Definition::Parse(const std::string& main_type, const std::string& text) {
  if (main_type.find('/') == std::string::npos) throw Ros1Error("message type '" + main_type + "' is not pkg/Type");
  Ros1Definition d;
  d.main_name_ = main_type;
  Ros1Type* current = &d.types_[main_type];
  current->full_name = main_type;
  bool expect_name = false;  // after a separator: the "MSG: pkg/Type" line
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = main_type + " definition line " + std::to_string(number);
    if (IsSeparator(line)) {
      expect_name = true;
      continue;
    }
    if (expect_name) {
      const std::string t = Trim(line);
      if (t.empty()) continue;
      if (t.rfind("MSG:", 0) != 0) throw Ros1Error(where + ": expected 'MSG: pkg/Type' after a separator");
      const std::string name = Trim(t.substr(4));
      if (name.find('/') == std::string::npos) throw Ros1Error(where + ": '" + name + "' is not pkg/Type");
      if (d.types_.count(name) > 0) throw Ros1Error(where + ": " + name + " is defined twice");
      current = &d.types_[name];
      current->full_name = name;
      expect_name = false;
      continue;
    }
    ParseLine(line, *current, where);
  }
  for (const auto& [name, type] : d.types_) {
    for (const Ros1Field& f : type.fields) {
      if (!IsRos1Builtin(f.base_type) && d.types_.count(f.base_type) == 0)
        throw Ros1Error(main_type + " definition: " + name + "." + f.name + " uses " + f.base_type +
                        ", which the definition does not define");
    }
  }
  d.Md5();  // refuses recursive definitions now rather than at the first message
  return d;
}

const Ros1Type* Ros1Definition::Find(const std::string& full_name) const {
  const auto it = types_.find(full_name);
  return it == types_.end() ? nullptr : &it->second;
}

std::string Ros1Definition::Md5() const { return TypeMd5(main_name_, 0); }

std::string Ros1Definition::TypeMd5(const std::string& full_name, int depth) const {
  if (depth > kRos1MaxNesting) throw Ros1Error(main_name_ + " definition: nested deeper than 32 (recursive?)");
  const Ros1Type& type = types_.at(full_name);
  std::string text;
  for (const Ros1Constant& c : type.constants) text += c.type + " " + c.name + "=" + c.value + "\n";
  for (const Ros1Field& f : type.fields) {
    if (IsRos1Builtin(f.base_type)) {
      text += f.written_type + " " + f.name + "\n";
    } else {
      text += TypeMd5(f.base_type, depth + 1) + " " + f.name + "\n";
    }
  }
  return Md5Hex(Trim(text.substr(0, text.empty() ? 0 : text.size() - 1)));
}

}  // namespace ddslam::rosbag
