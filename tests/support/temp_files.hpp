#pragma once
// Files a test writes and reads back, all under GoogleTest's TempDir() (one directory per build run,
// tools/test.sh).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace ddslam::test_files {

// TempDir()/name holding `text`; returns its path.
inline std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// The whole file ("" if it cannot be read).
inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// TempDir()/name as a directory (made if missing); returns its path.
inline std::string TempSubdir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name;
  mkdir(dir.c_str(), 0755);
  return dir;
}

// A new directory TempDir()/name_XXXXXX of this call's own (mkdtemp); returns its path.
inline std::string MakeUniqueTempDir(const std::string& name) {
  std::string dir = ::testing::TempDir() + name + "_XXXXXX";
  if (mkdtemp(dir.data()) == nullptr) ADD_FAILURE() << "mkdtemp " << dir;
  return dir;
}

}  // namespace ddslam::test_files
