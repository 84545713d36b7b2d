// A CARMEN log's relations file (see relations_file.hpp).
#include "datasets/relations_file.hpp"

#include <dirent.h>
#include <unistd.h>

#include <algorithm>
#include <vector>

namespace ddslam::datasets {
namespace {

bool EndsWith(const std::string& s, const std::string& ending) {
  return s.size() > ending.size() && s.compare(s.size() - ending.size(), ending.size(), ending) == 0;
}

// The one *.relations(.gz) file in `dir`; "" if there is none, or several (and `why` names them).
std::string OnlyRelationsFileIn(const std::string& dir, std::string& why) {
  std::vector<std::string> found;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* entry = readdir(d)) {
      const std::string name = entry->d_name;
      if (EndsWith(name, ".relations") || EndsWith(name, ".relations.gz")) found.push_back(dir + "/" + name);
    }
    closedir(d);
  }
  if (found.size() == 1) return found.front();
  if (found.size() > 1) {
    std::sort(found.begin(), found.end());
    why = "the log has no relations of its own name and " + std::to_string(found.size()) + " others lie beside it (" +
          found.front() + ", ...): none taken";
  }
  return "";
}

}  // namespace

std::string FindRelations(const std::string& dataset, std::string& why) {
  std::string stem = dataset;
  for (const std::string ending : {".gz", ".clf", ".log"}) {
    if (EndsWith(stem, ending)) stem.resize(stem.size() - ending.size());
  }
  std::string found;
  for (const std::string& candidate : {stem + ".relations", stem + ".relations.gz"}) {
    if (found.empty() && access(candidate.c_str(), R_OK) == 0) found = candidate;
  }
  if (found.empty()) {
    const size_t slash = dataset.rfind('/');
    found = OnlyRelationsFileIn(slash == std::string::npos ? "." : dataset.substr(0, slash), why);
  }
  return found;
}

}  // namespace ddslam::datasets
