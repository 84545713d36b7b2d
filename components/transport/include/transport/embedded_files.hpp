#pragma once
// Project files compiled into every binary by cmake/EmbedFiles.cmake: the IDL (for the run-time
// schema) and the DDS vendor profiles of config/dds (so a binary needs no file lookup at run time).
#include <string_view>
#include <vector>

namespace ddslam::embedded {

// One embedded file: its file name and full text.
struct File {
  std::string_view name;
  std::string_view text;
};

// idl/*.idl, in the order idl/CMakeLists.txt lists them.
const std::vector<File>& IdlFiles();

// config/dds/*.xml.
const std::vector<File>& DdsProfiles();

// components/bridge/web/*: the bridge's built-in page (linked into the bridge only).
const std::vector<File>& WebFiles();

}  // namespace ddslam::embedded
