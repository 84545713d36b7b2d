// Fuzz target: the IDL schema walker, the check every sample from a peer passes before it is read.
// The input is a ROS 2 type name (any struct of idl/, e.g. sensor_msgs/msg/LaserScan), a newline,
// then the sample's CDR bytes.
// A walk must end in ok or an error, never read past the buffer, and a sample it accepts must also
// render as YAML (what `ddslam topic echo` prints).
#include <cstdlib>
#include <cstring>
#include <string>

#include "fuzz_support.hpp"
#include "transport/cdr_walker.hpp"
#include "transport/idl_schema.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ddslam::idl;
  static const Schema& schema = Schema::Builtin();
  const uint8_t* newline = static_cast<const uint8_t*>(std::memchr(data, '\n', size));
  if (newline == nullptr) return 0;
  const std::string ros_type(reinterpret_cast<const char*>(data), static_cast<size_t>(newline - data));
  const StructDef* type = schema.Find(DdsTypeNameOf(ros_type));
  if (type == nullptr) return 0;
  const uint8_t* cdr = newline + 1;
  const size_t cdr_size = size - static_cast<size_t>(newline + 1 - data);
  const WalkResult checked = ValidateCdr(*type, cdr, cdr_size);
  std::string yaml;
  const WalkResult rendered = DecodeToYaml(*type, cdr, cdr_size, YamlOptions{}, yaml);
  if (checked.ok != rendered.ok) std::abort();  // the check and the rendering must agree
  if (!checked.ok && (checked.error.empty() || !yaml.empty())) std::abort();
  return 0;
}
