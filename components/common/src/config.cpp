// Layered configuration (see config.hpp).
#include "common/config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace ddslam {
namespace {

std::string Describe(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

}  // namespace

void ConfigTree::LoadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the configuration file");
  std::stringstream text;
  text << in.rdbuf();
  LoadText(text.str(), path);
}

void ConfigTree::LoadText(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (root.IsNull()) return;  // an empty layer is allowed
  if (!root.IsMap()) throw ConfigError(source + ": the top level must be a map of sections, got " + Describe(root));
  Merge(root, "", source);
}

void ConfigTree::Merge(const YAML::Node& node, const std::string& prefix, const std::string& file) {
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) {
      throw ConfigError(file + ":" + std::to_string(entry.first.Mark().line + 1) + ": " +
                        (prefix.empty() ? std::string("a section") : prefix) + ": a key must be a plain name, got " +
                        Describe(entry.first));
    }
    const std::string name = entry.first.as<std::string>();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    const YAML::Node& value = entry.second;
    if (value.IsMap() && value.size() > 0) {
      Merge(value, key, file);
      continue;
    }
    const int line = value.Mark().line >= 0 ? value.Mark().line + 1 : entry.first.Mark().line + 1;
    // A later layer replaces the whole subtree of a key it sets.
    for (auto it = leaves_.lower_bound(key + "."); it != leaves_.end() && it->first.rfind(key + ".", 0) == 0;) {
      it = leaves_.erase(it);
    }
    leaves_[key] = Leaf{YAML::Clone(value), file + ":" + std::to_string(line)};
  }
}

void ConfigTree::Set(const std::string& assignment, const std::string& source) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(source + " '" + assignment + "': expected key.path=value");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + " '" + assignment + "': invalid value: " + e.msg);
  }
  if (value.IsMap()) throw ConfigError(source + " '" + assignment + "': set one key at a time, not a map");
  for (auto it = leaves_.lower_bound(key + "."); it != leaves_.end() && it->first.rfind(key + ".", 0) == 0;) {
    it = leaves_.erase(it);
  }
  leaves_[key] = Leaf{value, source + " " + key};
}

const YAML::Node* ConfigTree::Find(const std::string& key, std::string* source) const {
  auto it = leaves_.find(key);
  if (it == leaves_.end()) return nullptr;
  used_.insert(key);
  if (source) *source = it->second.source;
  return &it->second.value;
}

std::string ConfigTree::SourceOf(const std::string& key) const {
  auto it = leaves_.find(key);
  return it == leaves_.end() ? "(default)" : it->second.source;
}

void ConfigTree::RejectUnknown() const {
  std::string unknown;
  for (const auto& [key, leaf] : leaves_) {
    if (used_.count(key) == 0) unknown += "\n  " + leaf.source + ": unknown key '" + key + "'";
  }
  if (!unknown.empty()) throw ConfigError("configuration has keys this component does not know:" + unknown);
}

std::vector<std::string> ConfigTree::KeysUnder(const std::string& prefix) const {
  std::vector<std::string> keys;
  const std::string dotted = prefix.empty() ? "" : prefix + ".";
  for (auto it = leaves_.lower_bound(dotted); it != leaves_.end() && it->first.rfind(dotted, 0) == 0; ++it) {
    keys.push_back(it->first);
  }
  return keys;
}

void ConfigSection::Fail(const std::string& name, const std::string& reason) const {
  throw ConfigError(tree_.SourceOf(Key(name)) + ": " + Key(name) + ": " + reason);
}

void ConfigSection::Get(const std::string& name, bool& value) const {
  const YAML::Node* node = tree_.Find(Key(name));
  if (!node) return;
  if (node->IsScalar()) {
    const std::string& s = node->Scalar();
    if (s == "true" || s == "True" || s == "yes" || s == "on") {
      value = true;
      return;
    }
    if (s == "false" || s == "False" || s == "no" || s == "off") {
      value = false;
      return;
    }
  }
  Fail(name, "expected true or false, got " + Describe(*node));
}

void ConfigSection::Get(const std::string& name, std::string& value) const {
  const YAML::Node* node = tree_.Find(Key(name));
  if (!node) return;
  if (node->IsNull()) {  // `key:` in a file or `--set key=`: empty text
    value.clear();
    return;
  }
  if (!node->IsScalar()) Fail(name, "expected text, got " + Describe(*node));
  value = node->Scalar();
}

void ConfigSection::Get(const std::string& name, double& value, double min, double max) const {
  const YAML::Node* node = tree_.Find(Key(name));
  if (!node) return;
  double v = 0;
  if (!node->IsScalar() || !YAML::convert<double>::decode(*node, v) || std::isnan(v)) {
    Fail(name, "expected a number, got " + Describe(*node));
  }
  if (v < min || v > max) {
    std::ostringstream r;
    r << "must be in [" << min << ", " << max << "], got " << node->Scalar();
    Fail(name, r.str());
  }
  value = v;
}

void ConfigSection::Get(const std::string& name, int64_t& value, int64_t min, int64_t max) const {
  const YAML::Node* node = tree_.Find(Key(name));
  if (!node) return;
  int64_t v = 0;
  if (!node->IsScalar() || !YAML::convert<int64_t>::decode(*node, v)) {
    Fail(name, "expected a whole number, got " + Describe(*node));
  }
  if (v < min || v > max) {
    Fail(name, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + node->Scalar());
  }
  value = v;
}

void ConfigSection::Get(const std::string& name, std::vector<double>& value, size_t size) const {
  const YAML::Node* node = tree_.Find(Key(name));
  if (!node) return;
  if (!node->IsSequence()) Fail(name, "expected a list of numbers, got " + Describe(*node));
  std::vector<double> values;
  for (const auto& item : *node) {
    double v = 0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v)) {
      Fail(name, "expected a list of finite numbers, found " + Describe(item));
    }
    values.push_back(v);
  }
  if (size != 0 && values.size() != size) {
    Fail(name, "expected " + std::to_string(size) + " numbers, got " + std::to_string(values.size()));
  }
  value = std::move(values);
}

void ConfigSection::Get(const std::string& name, std::vector<std::string>& value) const {
  const YAML::Node* node = tree_.Find(Key(name));
  if (!node) return;
  if (!node->IsSequence()) Fail(name, "expected a list, got " + Describe(*node));
  std::vector<std::string> values;
  for (const auto& item : *node) {
    if (!item.IsScalar()) Fail(name, "expected a list of words, found " + Describe(item));
    values.push_back(item.Scalar());
  }
  value = std::move(values);
}

}  // namespace ddslam
