#pragma once
// Walks plain-CDR (XCDR1) bytes of a message against its IDL struct: checks that every length,
// string and alignment is consistent with the buffer (so a malformed sample can never make the
// deserializer read past the end or allocate gigabytes), and optionally renders the message as the
// YAML that `ros2 topic echo` prints.
#include <cstddef>
#include <cstdint>
#include <string>

#include "transport/idl_schema.hpp"

namespace ddslam::idl {

// Rendering options for DecodeToYaml.
struct YamlOptions {
  size_t max_array_elements = 32;  // 0 = print every element
};

// Outcome of a walk: ok, or the byte offset, field path and reason of the first problem.
struct WalkResult {
  bool ok = true;
  size_t offset = 0;
  std::string field;
  std::string error;

  std::string Describe() const;
};

// Checks `size` bytes (starting with the 4-byte encapsulation header) against `type`.
// Up to 3 trailing padding bytes are accepted, as CDR writers may pad to a multiple of 4.
WalkResult ValidateCdr(const StructDef& type, const uint8_t* data, size_t size);

// As ValidateCdr, and appends the message as YAML to `out` (nothing is appended on error).
WalkResult DecodeToYaml(const StructDef& type, const uint8_t* data, size_t size, const YamlOptions& options,
                        std::string& out);

}  // namespace ddslam::idl
