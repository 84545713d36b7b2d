// Parser for the IDL subset the project uses (see idl_schema.hpp).
#include "transport/idl_schema.hpp"

#include <algorithm>
#include <cctype>
#include <functional>

#include "transport/embedded_files.hpp"

namespace ddslam::idl {
namespace {

// One lexical token with the line it started on.
struct Token {
  std::string text;
  int line = 0;
};

// Splits IDL text into identifiers (scoped names kept whole), numbers and punctuation; drops
// comments and preprocessor lines.
std::vector<Token> Tokenize(const std::string& file, const std::string& text) {
  std::vector<Token> tokens;
  int line = 1;
  size_t i = 0;
  bool line_start = true;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
      line_start = true;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (line_start && c == '#') {  // preprocessor directive: include guards, #include
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    line_start = false;
    if (text.compare(i, 2, "//") == 0) {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    if (text.compare(i, 2, "/*") == 0) {
      const size_t end = text.find("*/", i + 2);
      if (end == std::string::npos) throw IdlError(file + ":" + std::to_string(line) + ": unterminated comment");
      line += static_cast<int>(
          std::count(text.begin() + static_cast<long>(i), text.begin() + static_cast<long>(end), '\n'));
      i = end + 2;
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':') {
      size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_' || text[j] == ':'))
        ++j;
      tokens.push_back({text.substr(i, j - i), line});
      i = j;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.') {
      size_t j = i + 1;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '.')) ++j;
      tokens.push_back({text.substr(i, j - i), line});
      i = j;
      continue;
    }
    if (c == '"') {
      size_t j = text.find('"', i + 1);
      if (j == std::string::npos) throw IdlError(file + ":" + std::to_string(line) + ": unterminated string");
      tokens.push_back({text.substr(i, j - i + 1), line});
      i = j + 1;
      continue;
    }
    tokens.push_back({std::string(1, c), line});
    ++i;
  }
  return tokens;
}

const std::map<std::string, TypeKind, std::less<>>& PrimitiveNames() {
  static const std::map<std::string, TypeKind, std::less<>> names = {
      {"boolean", TypeKind::kBool},  {"char", TypeKind::kChar},     {"int8", TypeKind::kInt8},
      {"uint8", TypeKind::kUint8},   {"octet", TypeKind::kUint8},   {"int16", TypeKind::kInt16},
      {"short", TypeKind::kInt16},   {"uint16", TypeKind::kUint16}, {"int32", TypeKind::kInt32},
      {"long", TypeKind::kInt32},    {"uint32", TypeKind::kUint32}, {"int64", TypeKind::kInt64},
      {"uint64", TypeKind::kUint64}, {"float", TypeKind::kFloat32}, {"double", TypeKind::kFloat64},
      {"string", TypeKind::kString}};
  return names;
}

}  // namespace

// Recursive-descent parser over the token list of one file.
class SchemaParser {
 public:
  SchemaParser(Schema& schema, std::string file, std::vector<Token> tokens)
      : schema_(schema), file_(std::move(file)), tokens_(std::move(tokens)) {}

  void ParseFile() {
    while (!AtEnd()) ParseDefinition();
  }

 private:
  bool AtEnd() const { return pos_ >= tokens_.size(); }
  const Token& Peek() const {
    if (AtEnd()) Fail("unexpected end of file");
    return tokens_[pos_];
  }
  std::string Next() { return tokens_.at(pos_++).text; }
  [[noreturn]] void Fail(const std::string& what) const {
    const int line = tokens_.empty() ? 0 : tokens_[std::min(pos_, tokens_.size() - 1)].line;
    throw IdlError(file_ + ":" + std::to_string(line) + ": " + what);
  }
  void Expect(const std::string& text) {
    if (Peek().text != text) Fail("expected '" + text + "', found '" + Peek().text + "'");
    ++pos_;
  }
  std::string Scope() const {
    std::string scope;
    for (const auto& m : modules_) scope += m + "::";
    return scope;
  }

  void SkipAnnotation() {
    Expect("@");
    Next();  // annotation name
    if (!AtEnd() && Peek().text == "(") {
      while (Next() != ")") {
      }
    }
  }

  void ParseDefinition() {
    const std::string& word = Peek().text;
    if (word == "@") {
      SkipAnnotation();
    } else if (word == "module") {
      ++pos_;
      modules_.push_back(Next());
      Expect("{");
      while (Peek().text != "}") ParseDefinition();
      Expect("}");
      Expect(";");
      modules_.pop_back();
    } else if (word == "struct") {
      ++pos_;
      ParseStruct();
    } else if (word == "const") {  // const TYPE NAME = VALUE ;
      ++pos_;
      std::vector<std::string> words;
      while (Peek().text != ";") words.push_back(Next());
      Expect(";");
      const auto equals = std::find(words.begin(), words.end(), "=");
      if (equals == words.end() || equals - words.begin() < 2 || equals + 1 == words.end())
        Fail("expected const TYPE NAME = VALUE;");
      Constant c;
      for (auto it = words.begin(); it != equals - 1; ++it) c.type += (c.type.empty() ? "" : " ") + *it;
      c.name = *(equals - 1);
      for (auto it = equals + 1; it != words.end(); ++it) c.value += *it;
      schema_.constants_[Scope()].push_back(std::move(c));
    } else {
      Fail("expected module, struct, const or an annotation, found '" + word + "'");
    }
  }

  TypeRef ParseType() {
    const std::string name = Next();
    TypeRef ref;
    if (name == "sequence") {
      Expect("<");
      ref.kind = TypeKind::kSequence;
      ref.element = std::make_shared<TypeRef>(ParseType());
      if (ref.element->kind == TypeKind::kSequence) Fail("nested sequences have no ROS 2 message equivalent");
      if (Peek().text == ",") Fail("bounded sequences are not part of the ROS 2 layouts used here");
      Expect(">");
      return ref;
    }
    if (name == "unsigned") {
      const std::string next = Next();
      if (next == "short")
        ref.kind = TypeKind::kUint16;
      else if (next == "long")
        ref.kind = TypeKind::kUint32;
      else
        Fail("unsupported type 'unsigned " + next + "'");
      return ref;
    }
    const auto it = PrimitiveNames().find(name);
    if (it != PrimitiveNames().end()) {
      ref.kind = it->second;
      return ref;
    }
    ref.kind = TypeKind::kStruct;
    ref.struct_name = name.rfind("::", 0) == 0 ? name.substr(2) : name;
    return ref;
  }

  void ParseStruct() {
    auto def = std::make_unique<StructDef>();
    def->full_name = Scope() + Next();
    Expect("{");
    while (Peek().text != "}") {
      if (Peek().text == "@") {
        SkipAnnotation();
        continue;
      }
      Field field;
      field.type = ParseType();
      field.name = Next();
      if (Peek().text == "[") {
        ++pos_;
        const std::string size_text = Next();
        try {
          field.array_size = static_cast<uint32_t>(std::stoul(size_text));
        } catch (const std::exception&) {
          Fail("array size '" + size_text + "' is not a number");
        }
        if (field.array_size == 0) Fail("zero-length array '" + field.name + "'");
        if (field.type.kind == TypeKind::kSequence) Fail("arrays of sequences have no ROS 2 message equivalent");
        Expect("]");
        if (Peek().text == "[") Fail("multi-dimensional arrays are not supported");
      }
      Expect(";");
      def->fields.push_back(std::move(field));
    }
    Expect("}");
    Expect(";");
    if (def->fields.empty()) Fail("struct " + def->full_name + " has no members");
    const std::string name = def->full_name;
    auto* raw = def.get();
    schema_.structs_[name] = std::move(def);
    pending_.push_back(raw);
  }

 public:
  // Resolves struct references of this file against everything parsed so far.
  void Resolve() {
    for (StructDef* def : pending_) {
      for (Field& f : def->fields) ResolveRef(def->full_name, f.type);
    }
  }

 private:
  void ResolveRef(const std::string& owner, TypeRef& ref) {
    if (ref.kind == TypeKind::kSequence) {
      ResolveRef(owner, *ref.element);
      return;
    }
    if (ref.kind != TypeKind::kStruct || ref.struct_def != nullptr) return;
    // Try the owner's scopes from the innermost outwards, then the name as written.
    std::string scope = owner.substr(0, owner.rfind("::") == std::string::npos ? 0 : owner.rfind("::") + 2);
    while (true) {
      const StructDef* found = schema_.Find(scope + ref.struct_name);
      if (found != nullptr) {
        ref.struct_name = found->full_name;
        ref.struct_def = found;
        return;
      }
      if (scope.empty()) break;
      scope.resize(scope.size() - 2);
      const size_t cut = scope.rfind("::");
      scope.resize(cut == std::string::npos ? 0 : cut + 2);
    }
    throw IdlError(file_ + ": " + owner + " uses unknown type '" + ref.struct_name + "'");
  }

  Schema& schema_;
  std::string file_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  std::vector<std::string> modules_;
  std::vector<StructDef*> pending_;
};

namespace {

size_t MinSize(const TypeRef& ref);

size_t MinStructSize(const StructDef& def) {
  size_t total = 0;
  for (const Field& f : def.fields) total += MinSize(f.type) * std::max<uint32_t>(f.array_size, 1);
  return std::max<size_t>(total, 1);
}

size_t MinSize(const TypeRef& ref) {
  switch (ref.kind) {
    case TypeKind::kString: return 5;  // length + NUL
    case TypeKind::kSequence: return 4;
    case TypeKind::kStruct: return MinStructSize(*ref.struct_def);
    default: return PrimitiveSize(ref.kind);
  }
}

}  // namespace

Schema Schema::Parse(const std::vector<std::pair<std::string, std::string>>& files) {
  Schema schema;
  // Files may reference each other in any order: parse all, then resolve.
  std::vector<SchemaParser> parsers;
  parsers.reserve(files.size());
  for (const auto& [name, text] : files) {
    parsers.emplace_back(schema, name, Tokenize(name, text));
    parsers.back().ParseFile();
  }
  for (auto& p : parsers) p.Resolve();
  // Dependencies first: a struct's size bound needs its members' bounds; recursion is shallow.
  for (auto& [name, def] : schema.structs_) def->min_serialized_size = MinStructSize(*def);
  return schema;
}

const Schema& Schema::Builtin() {
  static const Schema schema = [] {
    std::vector<std::pair<std::string, std::string>> files;
    for (const embedded::File& f : embedded::IdlFiles()) files.emplace_back(std::string(f.name), std::string(f.text));
    return Parse(files);
  }();
  return schema;
}

const StructDef* Schema::Find(std::string_view full_name) const {
  const auto it = structs_.find(full_name);
  return it == structs_.end() ? nullptr : it->second.get();
}

std::vector<std::string> Schema::TypeNames() const {
  std::vector<std::string> names;
  for (const auto& entry : structs_) names.push_back(entry.first);
  return names;
}

const std::vector<Constant>& Schema::ConstantsIn(const std::string& scope) const {
  static const std::vector<Constant> none;
  const auto it = constants_.find(scope);
  return it == constants_.end() ? none : it->second;
}

size_t PrimitiveSize(TypeKind kind) {
  switch (kind) {
    case TypeKind::kBool:
    case TypeKind::kChar:
    case TypeKind::kInt8:
    case TypeKind::kUint8: return 1;
    case TypeKind::kInt16:
    case TypeKind::kUint16: return 2;
    case TypeKind::kInt64:
    case TypeKind::kUint64:
    case TypeKind::kFloat64: return 8;
    default: return 4;
  }
}

std::string RosTypeName(std::string_view dds_type_name) {
  // pkg::msg::dds_::Type_ -> pkg/msg/Type
  const std::string_view marker = "::msg::dds_::";
  const size_t at = dds_type_name.find(marker);
  if (at == std::string_view::npos || dds_type_name.empty() || dds_type_name.back() != '_') {
    return std::string(dds_type_name);
  }
  std::string_view type = dds_type_name.substr(at + marker.size());
  type.remove_suffix(1);
  return std::string(dds_type_name.substr(0, at)) + "/msg/" + std::string(type);
}

std::string DdsTypeNameOf(std::string_view ros_type_name) {
  // pkg/msg/Type -> pkg::msg::dds_::Type_
  const size_t first = ros_type_name.find('/'), last = ros_type_name.rfind('/');
  if (first == std::string_view::npos || first == last) return std::string(ros_type_name);
  return std::string(ros_type_name.substr(0, first)) +
         "::" + std::string(ros_type_name.substr(first + 1, last - first - 1)) +
         "::dds_::" + std::string(ros_type_name.substr(last + 1)) + "_";
}

}  // namespace ddslam::idl
