// Declared keys read from the configuration layers (see key_loader.hpp).
#include "common/key_loader.hpp"

namespace ddslam {

std::vector<std::string> SectionReader::MapNames(const std::string& key, const std::string& shape) const {
  const std::string full = section_.Key(key);
  if (const YAML::Node* leaf = tree_.Find(full); leaf && !(leaf->IsMap() && leaf->size() == 0)) {
    Fail(key, "expected a map of " + shape);
  }
  std::vector<std::string> names;
  for (const std::string& below : tree_.KeysUnder(full)) {
    const std::string name = below.substr(full.size() + 1);
    if (name.find('.') != std::string::npos) Fail(key + "." + name, "expected a map of " + shape + ", one level deep");
    names.push_back(name);
  }
  return names;
}

void SectionReader::Read(const std::string& key, std::map<std::string, double>& value) const {
  for (const std::string& name : MapNames(key, "names to numbers")) {
    double v = 0;
    section_.Get(key + "." + name, v);
    value[name] = v;
  }
}

void SectionReader::Read(const std::string& key, std::map<std::string, std::string>& value) const {
  for (const std::string& name : MapNames(key, "names to words")) {
    std::string v;
    section_.Get(key + "." + name, v);
    value[name] = v;
  }
}

}  // namespace ddslam
