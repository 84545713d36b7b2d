// Layered configuration: precedence, typed reads, and the error text users see.
#include "common/config.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "temp_files.hpp"

namespace ddslam {
namespace {

using test_files::WriteTemp;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigTree, LaterLayersWinAndSetWinsOverFiles) {
  ConfigTree tree;
  tree.LoadFile(WriteTemp("base.yaml", "slam:\n  cell_m: 0.1\n  name: base\n"));
  tree.LoadFile(WriteTemp("over.yaml", "slam:\n  cell_m: 0.05\n"));
  tree.Set("slam.name=override");
  double cell = 0;
  std::string name;
  ConfigSection(tree, "slam").Get("cell_m", cell, 0.0, 1.0);
  ConfigSection(tree, "slam").Get("name", name);
  EXPECT_DOUBLE_EQ(cell, 0.05);
  EXPECT_EQ(name, "override");
  EXPECT_NE(tree.SourceOf("slam.cell_m").find("over.yaml:2"), std::string::npos);
  EXPECT_NO_THROW(tree.RejectUnknown());
}

TEST(ConfigTree, AnEmptySetClearsText) {
  ConfigTree tree;
  tree.LoadText("slam:\n  resume_from: /var/state\n", "text");
  tree.Set("slam.resume_from=");
  std::string dir = "default";
  ConfigSection(tree, "slam").Get("resume_from", dir);
  EXPECT_EQ(dir, "");
}

TEST(ConfigTree, AbsentKeysKeepDefaults) {
  ConfigTree tree;
  tree.LoadText("other:\n  x: 1\n", "text");
  int64_t value = 7;
  ConfigSection(tree, "slam").Get("missing", value);
  EXPECT_EQ(value, 7);
}

TEST(ConfigTree, UnknownKeyNamesFileLineAndKey) {
  ConfigTree tree;
  const std::string path = WriteTemp("unknown.yaml", "slam:\n  cell_m: 0.1\n  cel_m: 0.2\n");
  tree.LoadFile(path);
  double cell = 0;
  ConfigSection(tree, "slam").Get("cell_m", cell);
  const std::string error = ErrorOf([&] { tree.RejectUnknown(); });
  EXPECT_NE(error.find(path + ":3: unknown key 'slam.cel_m'"), std::string::npos) << error;
}

TEST(ConfigTree, WrongTypeNamesKeyAndValue) {
  ConfigTree tree;
  tree.LoadText("slam:\n  cell_m: fine\n", "cfg.yaml");
  double cell = 0;
  const std::string error = ErrorOf([&] { ConfigSection(tree, "slam").Get("cell_m", cell); });
  EXPECT_EQ(error, "cfg.yaml:2: slam.cell_m: expected a number, got 'fine'");
}

TEST(ConfigTree, OutOfRangeSaysTheRange) {
  ConfigTree tree;
  tree.Set("slam.particles=-3");
  int64_t particles = 30;
  const std::string error = ErrorOf([&] { ConfigSection(tree, "slam").Get("particles", particles, 1, 100000); });
  EXPECT_EQ(error, "--set slam.particles: slam.particles: must be in [1, 100000], got -3");
  EXPECT_EQ(particles, 30);
}

TEST(ConfigTree, MissingFileAndBadYaml) {
  ConfigTree tree;
  EXPECT_EQ(ErrorOf([&] { tree.LoadFile("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: cannot open the configuration file");
  const std::string error = ErrorOf([&] { tree.LoadText("a: [1, 2\nb: 3\n", "bad.yaml"); });
  EXPECT_EQ(error.rfind("bad.yaml:", 0), 0u) << error;
  EXPECT_NE(error.find("invalid YAML"), std::string::npos) << error;
}

TEST(ConfigTree, EnumListsTheChoices) {
  ConfigTree tree;
  tree.Set("dds.vendor=opendds");
  enum class V { kA, kB } v = V::kA;
  const std::string error = ErrorOf([&] {
    ConfigSection(tree, "dds").GetEnum<V>("vendor", v, {{"cyclonedds", V::kA}, {"fastdds", V::kB}});
  });
  EXPECT_EQ(error, "--set dds.vendor: dds.vendor: expected one of cyclonedds, fastdds, got 'opendds'");
}

TEST(ConfigTree, ListsAreCheckedForSizeAndFiniteness) {
  ConfigTree tree;
  tree.LoadText("map:\n  origin: [1, 2]\n  bad: [1, .nan, 3]\n", "m.yaml");
  std::vector<double> origin;
  EXPECT_NE(ErrorOf([&] { ConfigSection(tree, "map").Get("origin", origin, 3); }).find("expected 3 numbers, got 2"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { ConfigSection(tree, "map").Get("bad", origin); }).find("finite"), std::string::npos);
}

TEST(ConfigTree, SetReplacesSubtreeAndRejectsMalformedAssignments) {
  ConfigTree tree;
  tree.LoadText("a:\n  b:\n    c: 1\n", "t");
  tree.Set("a.b=[1, 2]");
  EXPECT_FALSE(tree.Has("a.b.c"));
  EXPECT_TRUE(tree.Has("a.b"));
  EXPECT_NE(ErrorOf([&] { tree.Set("novalue"); }).find("expected key.path=value"), std::string::npos);
}

}  // namespace
}  // namespace ddslam
