#pragma once
// Reads a component's declared keys (keys/key_set.hpp) from the configuration layers: one generic
// loader for every component, so no component writes a loader or a Validate of its own.
#include <map>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "keys/key_set.hpp"

namespace ddslam {

// keys::Reader over one section of a ConfigTree; errors name the value's source and full key.
class SectionReader : public keys::Reader {
 public:
  SectionReader(const ConfigTree& tree, const std::string& section) : tree_(tree), section_(tree, section) {}

  bool Has(const std::string& key) const override { return tree_.Has(section_.Key(key)); }
  void Read(const std::string& key, bool& value) const override { section_.Get(key, value); }
  void Read(const std::string& key, double& value) const override { section_.Get(key, value); }
  void Read(const std::string& key, int64_t& value) const override { section_.Get(key, value); }
  void Read(const std::string& key, std::string& value) const override { section_.Get(key, value); }
  void Read(const std::string& key, std::vector<double>& value) const override { section_.Get(key, value); }
  void Read(const std::string& key, std::vector<std::string>& value) const override { section_.Get(key, value); }
  void Read(const std::string& key, std::map<std::string, double>& value) const override;
  void Read(const std::string& key, std::map<std::string, std::string>& value) const override;
  [[noreturn]] void Fail(const std::string& key, const std::string& reason) const override {
    section_.Fail(key, reason);
  }

 private:
  // The names below `key` (each one level down), after checking `key` itself is no value but `{}`.
  std::vector<std::string> MapNames(const std::string& key, const std::string& shape) const;

  const ConfigTree& tree_;
  ConfigSection section_;
};

// A Config read from `section` of `tree` by its declarations; throws ConfigError naming the key.
template <typename C>
C LoadKeys(const keys::KeySet<C>& keys, const ConfigTree& tree, const std::string& section) {
  C config{};
  keys.Read(config, SectionReader(tree, section));
  return config;
}

}  // namespace ddslam
