// CDR (XCDR1) structural validation and YAML rendering driven by the run-time IDL schema.
#include "transport/cdr_walker.hpp"

#include <charconv>
#include <cstring>
#include <vector>

namespace ddslam::idl {
namespace {

constexpr size_t kHeaderBytes = 4;

// Thrown inside the walk; turned into a WalkResult at the API boundary.
struct WalkFailure {
  size_t offset;
  std::string what;
};

std::string FormatFloat(double value, bool is_float32) {
  char buf[64];
  const auto res = is_float32 ? std::to_chars(buf, buf + sizeof buf, static_cast<float>(value))
                              : std::to_chars(buf, buf + sizeof buf, value);
  std::string text(buf, res.ptr);
  if (text == "inf") return ".inf";
  if (text == "-inf") return "-.inf";
  if (text == "nan" || text == "-nan") return ".nan";
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string QuoteString(const std::string& s) {
  const bool plain = !s.empty() && s.find_first_of(":#'\"{}[],&*!|>%@`\n") == std::string::npos && s.front() != ' ' &&
                     s.back() != ' ' && s.front() != '-';
  if (plain) return s;
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "''";
    else if (c == '\n')
      q += "\\n";
    else
      q += c;
  }
  return q + "'";
}

// The walk over one buffer; `out` is null when only validating.
class Walker {
 public:
  Walker(const uint8_t* data, size_t size, bool little_endian, std::string* out, const YamlOptions& options)
      : data_(data), size_(size), little_endian_(little_endian), out_(out), options_(options) {}

  size_t position() const { return pos_; }

  void Struct(const StructDef& def, size_t indent, const std::string& first_prefix) {
    bool first = true;
    for (const Field& f : def.fields) {
      path_.push_back(f.name);
      const std::string prefix = first ? first_prefix : std::string(indent, ' ');
      first = false;
      if (f.array_size > 0) {
        List(f.type, f.array_size, indent, prefix + f.name);
      } else if (f.type.kind == TypeKind::kSequence) {
        const uint32_t count = ReadCount(*f.type.element);
        List(*f.type.element, count, indent, prefix + f.name);
      } else if (f.type.kind == TypeKind::kStruct) {
        if (out_) *out_ += prefix + f.name + ":\n";
        Struct(*f.type.struct_def, indent + 2, std::string(indent + 2, ' '));
      } else {
        const std::string value = Scalar(f.type.kind);
        if (out_) *out_ += prefix + f.name + ": " + value + "\n";
      }
      path_.pop_back();
    }
  }

  std::string Path() const {
    std::string p;
    for (const auto& part : path_) p += (p.empty() ? "" : ".") + part;
    return p;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const { throw WalkFailure{pos_ + kHeaderBytes, what}; }

  void Align(size_t n) {
    pos_ = (pos_ + n - 1) & ~(n - 1);
    if (pos_ > size_) Fail("buffer ends inside alignment padding");
  }

  void Need(size_t n) const {
    if (n > size_ - pos_) Fail("needs " + std::to_string(n) + " bytes, " + std::to_string(size_ - pos_) + " left");
  }

  template <typename T>
  T Read() {
    Align(sizeof(T));
    Need(sizeof(T));
    uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, data_ + pos_, sizeof(T));
    if (!little_endian_) {
      for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
    pos_ += sizeof(T);
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

  // A sequence length, bounded by what the rest of the buffer could hold.
  uint32_t ReadCount(const TypeRef& element) {
    const uint32_t count = Read<uint32_t>();
    size_t min_element = element.kind == TypeKind::kStruct   ? element.struct_def->min_serialized_size
                         : element.kind == TypeKind::kString ? 5
                                                             : PrimitiveSize(element.kind);
    if (static_cast<uint64_t>(count) * min_element > size_ - pos_) {
      Fail("sequence length " + std::to_string(count) + " exceeds the " + std::to_string(size_ - pos_) + " bytes left");
    }
    return count;
  }

  std::string String() {
    const uint32_t length = Read<uint32_t>();
    if (length == 0) Fail("string length 0 (a CDR string holds at least its NUL)");
    Need(length);
    if (data_[pos_ + length - 1] != 0) Fail("string is not NUL-terminated");
    std::string s(reinterpret_cast<const char*>(data_ + pos_), length - 1);
    pos_ += length;
    return s;
  }

  std::string Scalar(TypeKind kind) {
    switch (kind) {
      case TypeKind::kBool: {
        const auto v = Read<uint8_t>();
        if (v > 1) Fail("boolean byte " + std::to_string(v) + " is neither 0 nor 1");
        return v ? "true" : "false";
      }
      case TypeKind::kChar: return std::to_string(Read<int8_t>());
      case TypeKind::kInt8: return std::to_string(Read<int8_t>());
      case TypeKind::kUint8: return std::to_string(Read<uint8_t>());
      case TypeKind::kInt16: return std::to_string(Read<int16_t>());
      case TypeKind::kUint16: return std::to_string(Read<uint16_t>());
      case TypeKind::kInt32: return std::to_string(Read<int32_t>());
      case TypeKind::kUint32: return std::to_string(Read<uint32_t>());
      case TypeKind::kInt64: return std::to_string(Read<int64_t>());
      case TypeKind::kUint64: return std::to_string(Read<uint64_t>());
      case TypeKind::kFloat32: return FormatFloat(Read<float>(), true);
      case TypeKind::kFloat64: return FormatFloat(Read<double>(), false);
      case TypeKind::kString: {
        const std::string s = String();
        return out_ ? QuoteString(s) : std::string();
      }
      default: Fail("internal: not a scalar");
    }
  }

  // `count` elements of `element`, printed as a YAML block list under `label`.
  void List(const TypeRef& element, uint32_t count, size_t indent, const std::string& label) {
    const bool fixed =
        element.kind != TypeKind::kString && element.kind != TypeKind::kStruct && element.kind != TypeKind::kSequence;
    if (!out_ && fixed) {  // fast path: skip a block of primitives at once
      if (count == 0) return;
      const size_t width = PrimitiveSize(element.kind);
      Align(width);
      Need(static_cast<size_t>(count) * width);
      pos_ += static_cast<size_t>(count) * width;
      return;
    }
    if (out_) *out_ += label + (count == 0 ? ": []\n" : ":\n");
    const size_t limit = options_.max_array_elements == 0 ? count : options_.max_array_elements;
    const std::string dash = std::string(indent, ' ') + "- ";
    for (uint32_t i = 0; i < count; ++i) {
      std::string* saved = out_;
      if (out_ && i >= limit) out_ = nullptr;  // still walked and validated, not printed
      if (element.kind == TypeKind::kStruct) {
        Struct(*element.struct_def, indent + 2, dash);
      } else {
        const std::string value = Scalar(element.kind);
        if (out_) *out_ += dash + value + "\n";
      }
      out_ = saved;
    }
    if (out_ && count > limit) {
      *out_ += std::string(indent, ' ') + "# ... " + std::to_string(count - limit) + " more elements\n";
    }
  }

  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
  bool little_endian_;
  std::string* out_;
  const YamlOptions& options_;
  std::vector<std::string> path_;
};

WalkResult Walk(const StructDef& type, const uint8_t* data, size_t size, std::string* out, const YamlOptions& options) {
  WalkResult result;
  if (size < kHeaderBytes) {
    result.ok = false;
    result.error = "only " + std::to_string(size) + " bytes, shorter than the 4-byte CDR header";
    return result;
  }
  const uint16_t representation = static_cast<uint16_t>((data[0] << 8) | data[1]);
  if (representation != 0x0000 && representation != 0x0001) {
    result.ok = false;
    result.error = "encapsulation 0x" + std::to_string(representation) +
                   " is not plain CDR (XCDR1); only CDR_BE (0) and CDR_LE (1) are accepted";
    return result;
  }
  std::string rendered;
  Walker walker(data + kHeaderBytes, size - kHeaderBytes, representation == 0x0001, out ? &rendered : nullptr, options);
  try {
    walker.Struct(type, 0, "");
    const size_t trailing = size - kHeaderBytes - walker.position();
    if (trailing > 3) {
      throw WalkFailure{kHeaderBytes + walker.position(), std::to_string(trailing) + " unexpected trailing bytes"};
    }
  } catch (const WalkFailure& failure) {
    result.ok = false;
    result.offset = failure.offset;
    result.field = walker.Path();
    result.error = failure.what;
    return result;
  }
  if (out) *out += rendered;
  return result;
}

}  // namespace

std::string WalkResult::Describe() const {
  if (ok) return "ok";
  std::string text = error;
  if (!field.empty()) text = "field '" + field + "': " + text;
  return text + " (at byte " + std::to_string(offset) + ")";
}

WalkResult ValidateCdr(const StructDef& type, const uint8_t* data, size_t size) {
  return Walk(type, data, size, nullptr, YamlOptions{});
}

WalkResult DecodeToYaml(const StructDef& type, const uint8_t* data, size_t size, const YamlOptions& options,
                        std::string& out) {
  return Walk(type, data, size, &out, options);
}

}  // namespace ddslam::idl
