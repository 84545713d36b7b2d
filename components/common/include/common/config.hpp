#pragma once
// Layered YAML configuration: files (component defaults, then launch overrides), then environment,
// then `--set key=value`, later layers winning. Values are read into plain Config structs in one
// place per component; every error names where the value came from (file:line, --set, env), the
// full key path and the reason. Keys nobody read are rejected.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ddslam {

namespace keys {
template <typename C>
class KeySet;
}  // namespace keys

// A configuration problem a user can act on; processes exit with code 2 on it.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// All configuration layers of one process, flattened to dotted key paths.
class ConfigTree {
 public:
  // Adds a YAML file as the next layer. Throws ConfigError for a missing file or bad YAML.
  void LoadFile(const std::string& path);
  // Adds YAML text as the next layer; `source` names it in errors.
  void LoadText(const std::string& text, const std::string& source);
  // Applies "key.path=value" (value parsed as YAML, so 0.5, true, [1, 2] and text all work).
  void Set(const std::string& assignment, const std::string& source = "--set");

  bool Has(const std::string& key) const { return leaves_.count(key) > 0; }
  // The leaf at `key` (and marks it used), or nullptr.
  const YAML::Node* Find(const std::string& key, std::string* source = nullptr) const;
  // Where the value of `key` came from, e.g. "config/tinyslam.yaml:12".
  std::string SourceOf(const std::string& key) const;

  // Throws ConfigError listing every key that was set but never read.
  void RejectUnknown() const;

  // Leaf keys under `prefix.` (all keys when empty), for sections with free-form entries.
  std::vector<std::string> KeysUnder(const std::string& prefix) const;

 private:
  struct Leaf {
    YAML::Node value;
    std::string source;
  };
  void Merge(const YAML::Node& node, const std::string& prefix, const std::string& file);

  std::map<std::string, Leaf> leaves_;
  mutable std::set<std::string> used_;
};

// What a process is besides its class: declared once in its node_config.cpp, beside its keys.
template <typename Config>
struct ProcessInfo {
  const char* name;                          // the executable's name and log tag, e.g. "tinyslam"
  const char* summary;                       // one line for --help
  Config (*load_config)(const ConfigTree&);  // reads + validates its keys; throws ConfigError
  // Its declared keys: in a namespace (dds.namespace) the process's topic keys resolve in it
  // (scan: /robot2/scan) and its frame keys take it as a prefix (robot2/map) before it starts.
  const keys::KeySet<Config>& (*keys)() = nullptr;
};

// Reads typed values under one key prefix; each Get leaves the default in place when the key is
// absent and throws ConfigError on a wrong type or a value out of range.
class ConfigSection {
 public:
  ConfigSection(const ConfigTree& tree, std::string prefix) : tree_(tree), prefix_(std::move(prefix)) {}

  ConfigSection Sub(const std::string& name) const { return ConfigSection(tree_, Key(name)); }
  std::string Key(const std::string& name) const { return prefix_.empty() ? name : prefix_ + "." + name; }

  void Get(const std::string& name, bool& value) const;
  void Get(const std::string& name, std::string& value) const;
  void Get(const std::string& name, double& value, double min = -std::numeric_limits<double>::infinity(),
           double max = std::numeric_limits<double>::infinity()) const;
  void Get(const std::string& name, int64_t& value, int64_t min = std::numeric_limits<int64_t>::min(),
           int64_t max = std::numeric_limits<int64_t>::max()) const;
  void Get(const std::string& name, std::vector<double>& value, size_t size = 0) const;
  void Get(const std::string& name, std::vector<std::string>& value) const;

  // Integer of any width, range-checked into [min, max].
  template <typename Int>
  void GetInt(const std::string& name, Int& value, int64_t min = std::numeric_limits<Int>::min(),
              int64_t max = static_cast<int64_t>(std::numeric_limits<Int>::max())) const {
    int64_t v = static_cast<int64_t>(value);
    Get(name, v, min, max);
    value = static_cast<Int>(v);
  }
  // A floating value of either width.
  void GetFloat(const std::string& name, float& value, double min, double max) const {
    double v = value;
    Get(name, v, min, max);
    value = static_cast<float>(v);
  }

  // One of a fixed set of words, mapped to an enum value.
  template <typename Enum>
  void GetEnum(const std::string& name, Enum& value, const std::vector<std::pair<std::string, Enum>>& choices) const {
    std::string text;
    if (!tree_.Has(Key(name))) return;
    Get(name, text);
    std::string allowed;
    for (const auto& [word, e] : choices) {
      if (word == text) {
        value = e;
        return;
      }
      allowed += (allowed.empty() ? "" : ", ") + word;
    }
    Fail(name, "expected one of " + allowed + ", got '" + text + "'");
  }

  // Throws ConfigError naming this key's source and path.
  [[noreturn]] void Fail(const std::string& name, const std::string& reason) const;

 private:
  const ConfigTree& tree_;
  std::string prefix_;
};

}  // namespace ddslam
