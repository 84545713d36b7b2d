// Every declared key of every process is whole: a meaning, a unit its name agrees with, a default
// inside its own range, and no name declared twice.
#include "declared_keys.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ddslam::cli {
namespace {

bool EndsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

// The unit a name's suffix promises (units in names), or nullptr when it promises none.
const char* UnitOfName(const std::string& name) {
  static const std::vector<std::pair<std::string, const char*>> suffixes = {
      {"_per_m2", "1/m^2"}, {"_per_rad2", "1/rad^2"}, {"_per_m", "/m"}, {"_per_rad", "/rad"}, {"_mps", "m/s"},
      {"_m2", "m^2"},       {"_rad2", "rad^2"},       {"_m", "m"},      {"_rad", "rad"},      {"_s", "s"},
      {"_px", "px"},        {"_cells", "cells"}};
  for (const auto& [suffix, unit] : suffixes) {
    if (EndsWith(name, suffix)) return unit;
  }
  return nullptr;
}

TEST(DeclaredKeys, EveryProcessHasASectionOfKeys) {
  std::set<std::string> sections;
  for (const keys::ComponentKeys& component : AllDeclaredKeys()) {
    sections.insert(component.section);
    EXPECT_FALSE(component.keys.empty()) << component.section;
    EXPECT_FALSE(component.summary.empty()) << component.section;
  }
  EXPECT_EQ(sections, (std::set<std::string>{"dds", "replay", "lidar_ingest", "odometry", "tinyslam", "fastslam",
                                             "camera", "aruco", "map_server", "map_merge", "bridge"}));
}

TEST(DeclaredKeys, EachNameIsDeclaredOnce) {
  for (const keys::ComponentKeys& component : AllDeclaredKeys()) {
    std::set<std::string> names;
    for (const keys::KeyInfo& key : component.keys) {
      EXPECT_TRUE(names.insert(key.name).second) << component.section << "." << key.name << " twice";
    }
  }
}

TEST(DeclaredKeys, EachHasAMeaningAndAType) {
  for (const keys::ComponentKeys& component : AllDeclaredKeys()) {
    for (const keys::KeyInfo& key : component.keys) {
      const std::string name = component.section + "." + key.name;
      EXPECT_FALSE(key.type.empty()) << name;
      EXPECT_FALSE(key.default_value.empty()) << name;
      ASSERT_FALSE(key.doc.empty()) << name;
      EXPECT_EQ(key.doc.back(), '.') << name << ": a meaning is one sentence";
      EXPECT_EQ(key.doc.find('\n'), std::string::npos) << name << ": one line";
    }
  }
}

TEST(DeclaredKeys, TheUnitIsTheOneTheNameSays) {
  for (const keys::ComponentKeys& component : AllDeclaredKeys()) {
    for (const keys::KeyInfo& key : component.keys) {
      const std::string name = component.section + "." + key.name;
      const char* unit = UnitOfName(key.name);
      if (unit == nullptr) continue;
      if (std::string(unit).front() == '/') {
        EXPECT_TRUE(EndsWith(key.unit, unit)) << name << " has unit '" << key.unit << "'";
      } else {
        EXPECT_EQ(key.unit, unit) << name;
      }
    }
  }
}

TEST(DeclaredKeys, EveryDefaultIsInsideItsOwnRange) {
  for (const keys::ComponentKeys& component : AllDeclaredKeys()) {
    EXPECT_FALSE(component.default_out_of_range.has_value())
        << component.section << "." << component.default_out_of_range.value_or("");
  }
}

}  // namespace
}  // namespace ddslam::cli
