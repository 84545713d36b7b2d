#pragma once
// What a declared key reads its value through: the configuration layers of one component's section,
// type-checked, with errors that name where the value came from. The config library implements it
// over YAML (common/key_loader.hpp); the declarations themselves need no YAML.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace ddslam::keys {

// Typed reads of keys below one section; each Read leaves the value alone when the key is unset.
class Reader {
 public:
  virtual ~Reader() = default;
  virtual bool Has(const std::string& key) const = 0;
  virtual void Read(const std::string& key, bool& value) const = 0;
  virtual void Read(const std::string& key, double& value) const = 0;   // a number, NaN refused
  virtual void Read(const std::string& key, int64_t& value) const = 0;  // a whole number
  virtual void Read(const std::string& key, std::string& value) const = 0;
  virtual void Read(const std::string& key, std::vector<double>& value) const = 0;  // finite numbers
  virtual void Read(const std::string& key, std::vector<std::string>& value) const = 0;
  // A map of names to numbers or words: `key: {}` or `key: {name: value, ...}`.
  virtual void Read(const std::string& key, std::map<std::string, double>& value) const = 0;
  virtual void Read(const std::string& key, std::map<std::string, std::string>& value) const = 0;
  // Throws the configuration error: where `key` was set, its full path, and `reason`.
  [[noreturn]] virtual void Fail(const std::string& key, const std::string& reason) const = 0;
};

}  // namespace ddslam::keys
