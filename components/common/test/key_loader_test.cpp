// Declared keys read through the real configuration layers: values, defaults, ranges, rules,
// derived settings, sections, maps, and the error text users see.
#include "common/key_loader.hpp"

#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ddslam {
namespace {

using keys::Range;

// A member struct declared on its own, then nested.
struct Inner {
  double gain = 0.5;
  int steps = 3;
};

enum class Model { kBase, kModified };

struct Outer {
  double cell_m = 0.1;
  float quality = 0.9f;
  uint8_t bits = 8;
  bool enabled = true;
  std::string topic_name = "scan";
  Model model = Model::kModified;
  std::array<double, 2> alphas{0.1, 0.2};
  grid::Pose2 mount;
  std::optional<grid::Pose2> start;
  Inner inner;
  std::map<std::string, double> sizes_m;
  bool derived = false;
};

const keys::KeySet<Inner>& InnerKeys() {
  static const auto keys = keys::KeySet<Inner>()
                               .Number("gain", &Inner::gain, Range::Open(0.0, 1.0), "", "A gain.")
                               .Number("steps", &Inner::steps, Range::AtLeast(1), "", "Steps.")
                               .Require("steps", "must be odd", [](const Inner& i) { return i.steps % 2 == 1; });
  return keys;
}

std::optional<std::string> NoSpaces(const std::string& text) {
  if (text.find(' ') != std::string::npos) return std::string("no spaces");
  return std::nullopt;
}

const keys::KeySet<Outer>& OuterKeys() {
  static const auto keys =
      keys::KeySet<Outer>()
          .Number("cell_m", &Outer::cell_m, Range::Closed(0.01, 1.0), "m", "Cell side.")
          .Number("quality", &Outer::quality, Range::OpenClosed(0.0, 1.0), "", "A quality.")
          .Number("bits", &Outer::bits, Range::Any(), "", "A narrow integer.")
          .Flag("enabled", &Outer::enabled, "On or off.")
          .Text("topic_name", &Outer::topic_name, "A word.", {"word", NoSpaces})
          .Choice("model", &Outer::model, {{"base", Model::kBase}, {"modified", Model::kModified}}, "The model.")
          .Numbers("alphas", &Outer::alphas, Range::AtLeast(0.0), "", "Two numbers.")
          .Pose("mount", &Outer::mount, "A pose.")
          .OptionalPose("start", &Outer::start, "A pose or none.")
          .Section("inner", &Outer::inner, InnerKeys())
          .Custom(
              {"sizes_m", "map", "", "m", "", "Sizes by name."},
              [](Outer& o, const keys::Reader& r, const std::string& key) { r.Read(key, o.sizes_m); },
              [](const Outer& o) { return std::to_string(o.sizes_m.size()); })
          .Require("quality", "must be at least cell_m", [](const Outer& o) { return o.quality >= o.cell_m; })
          .Then([](Outer& o) { o.derived = o.enabled && o.model == Model::kBase; });
  return keys;
}

Outer Load(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  ConfigTree tree;
  tree.LoadText(yaml, "test.yaml");
  for (const std::string& s : sets) tree.Set(s);
  Outer outer = LoadKeys(OuterKeys(), tree, "demo");
  tree.RejectUnknown();
  return outer;
}

std::string ErrorOf(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    Load(yaml, sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(DeclaredKeyLoading, ReadsEveryKindAndNestedSections) {
  const Outer o = Load(
      "demo:\n  cell_m: 0.05\n  quality: 0.5\n  bits: 200\n  enabled: false\n  topic_name: odom\n  model: base\n"
      "  alphas: [1, 2]\n  mount: [1, 2, 0.5]\n  start: [3, 4, 1]\n  inner:\n    gain: 0.25\n    steps: 5\n"
      "  sizes_m:\n    a: 0.1\n    b: 0.2\n");
  EXPECT_DOUBLE_EQ(o.cell_m, 0.05);
  EXPECT_FLOAT_EQ(o.quality, 0.5f);
  EXPECT_EQ(o.bits, 200);
  EXPECT_FALSE(o.enabled);
  EXPECT_EQ(o.topic_name, "odom");
  EXPECT_EQ(o.model, Model::kBase);
  EXPECT_EQ(o.alphas, (std::array<double, 2>{1, 2}));
  EXPECT_DOUBLE_EQ(o.mount.yaw_rad, 0.5);
  ASSERT_TRUE(o.start.has_value());
  EXPECT_DOUBLE_EQ(o.start->x_m, 3);
  EXPECT_DOUBLE_EQ(o.inner.gain, 0.25);
  EXPECT_EQ(o.inner.steps, 5);
  EXPECT_EQ(o.sizes_m, (std::map<std::string, double>{{"a", 0.1}, {"b", 0.2}}));
}

TEST(DeclaredKeyLoading, AbsentKeysKeepTheStructsDefaultsAndDerivedSettingsFollow) {
  const Outer o = Load("demo:\n  enabled: true\n");
  EXPECT_DOUBLE_EQ(o.cell_m, 0.1);
  EXPECT_EQ(o.model, Model::kModified);
  EXPECT_FALSE(o.derived);
  EXPECT_FALSE(o.start.has_value());
  EXPECT_TRUE(Load("demo:\n  model: base\n").derived);
  EXPECT_FALSE(Load("demo:\n  start: [1, 2, 3]\n", {"demo.start=[]"}).start.has_value());
}

TEST(DeclaredKeyLoading, ErrorsNameTheSourceTheKeyAndTheDeclaredRange) {
  EXPECT_EQ(ErrorOf("demo:\n  cell_m: 2\n"), "test.yaml:2: demo.cell_m: must be in [0.01, 1], got 2");
  EXPECT_EQ(ErrorOf("demo:\n  quality: 0\n"), "test.yaml:2: demo.quality: must be in (0, 1], got 0");
  EXPECT_EQ(ErrorOf("", {"demo.inner.gain=1"}), "--set demo.inner.gain: demo.inner.gain: must be in (0, 1), got 1");
  EXPECT_EQ(ErrorOf("demo:\n  inner:\n    steps: 0\n"), "test.yaml:3: demo.inner.steps: must be >= 1, got 0");
  EXPECT_EQ(ErrorOf("demo:\n  bits: 300\n"), "test.yaml:2: demo.bits: must fit in 8 bits, got 300");
  EXPECT_EQ(ErrorOf("demo:\n  cell_m: .inf\n"), "test.yaml:2: demo.cell_m: must be a finite number, got inf");
  EXPECT_EQ(ErrorOf("demo:\n  model: fancy\n"), "test.yaml:2: demo.model: expected one of base, modified, got 'fancy'");
  EXPECT_EQ(ErrorOf("demo:\n  topic_name: a b\n"), "test.yaml:2: demo.topic_name: no spaces");
  EXPECT_EQ(ErrorOf("demo:\n  alphas: [1]\n"), "test.yaml:2: demo.alphas: expected 2 numbers, got 1");
  EXPECT_EQ(ErrorOf("demo:\n  alphas: [1, -1]\n"), "test.yaml:2: demo.alphas: each must be >= 0, got -1");
  EXPECT_EQ(ErrorOf("demo:\n  mount: [1, 2]\n"),
            "test.yaml:2: demo.mount: expected three finite numbers [x_m, y_m, yaw_rad], got 2 numbers");
  EXPECT_EQ(ErrorOf("demo:\n  enabled: maybe\n"), "test.yaml:2: demo.enabled: expected true or false, got 'maybe'");
}

TEST(DeclaredKeyLoading, RulesBetweenKeysAreReportedAtTheirKey) {
  EXPECT_EQ(ErrorOf("demo:\n  cell_m: 0.5\n  quality: 0.2\n"), "test.yaml:3: demo.quality: must be at least cell_m");
  EXPECT_EQ(ErrorOf("demo:\n  inner:\n    steps: 4\n"), "test.yaml:3: demo.inner.steps: must be odd");
  // A rule on a key left at its default names no file.
  EXPECT_EQ(ErrorOf("demo:\n  cell_m: 1\n"), "(default): demo.quality: must be at least cell_m");
}

TEST(DeclaredKeyLoading, UndeclaredKeysAreRejectedWithTheirLine) {
  const std::string error = ErrorOf("demo:\n  cell_m: 0.2\n  inner:\n    gian: 0.1\n");
  EXPECT_NE(error.find("test.yaml:4: unknown key 'demo.inner.gian'"), std::string::npos) << error;
}

TEST(DeclaredKeyLoading, AMapIsEmptyOrOneLevelOfNumbers) {
  EXPECT_TRUE(Load("demo:\n  sizes_m: {}\n").sizes_m.empty());
  EXPECT_EQ(ErrorOf("demo:\n  sizes_m: 3\n"), "test.yaml:2: demo.sizes_m: expected a map of names to numbers");
  EXPECT_EQ(ErrorOf("demo:\n  sizes_m:\n    a:\n      b: 1\n"),
            "test.yaml:4: demo.sizes_m.a.b: expected a map of names to numbers, one level deep");
}

TEST(DeclaredKeys, ValidateChecksAConfigMadeInCodeByTheSameDeclarations) {
  Outer o;
  EXPECT_FALSE(OuterKeys().FirstViolation(o).has_value());
  o.inner.gain = 1.5;
  EXPECT_EQ(OuterKeys().FirstViolation(o).value_or(""), "inner.gain: must be in (0, 1)");
  o.inner.gain = 0.5;
  o.cell_m = 0.95;
  EXPECT_EQ(OuterKeys().FirstViolation(o).value_or(""), "quality: must be at least cell_m");
  EXPECT_THROW(OuterKeys().Validate(o), std::invalid_argument);
}

TEST(DeclaredKeys, DescribeGivesEachKeyItsDefaultUnitAndRange) {
  const std::vector<keys::KeyInfo> infos = OuterKeys().Describe();
  std::map<std::string, keys::KeyInfo> by_name;
  for (const auto& info : infos) by_name[info.name] = info;
  EXPECT_EQ(by_name.at("cell_m").default_value, "0.1");
  EXPECT_EQ(by_name.at("cell_m").unit, "m");
  EXPECT_EQ(by_name.at("cell_m").range, "[0.01, 1]");
  EXPECT_EQ(by_name.at("quality").default_value, "0.9");
  EXPECT_EQ(by_name.at("model").default_value, "modified");
  EXPECT_EQ(by_name.at("model").range, "base | modified");
  EXPECT_EQ(by_name.at("alphas").default_value, "[0.1, 0.2]");
  EXPECT_EQ(by_name.at("start").default_value, "[]");
  EXPECT_EQ(by_name.at("topic_name").default_value, "\"scan\"");
  EXPECT_EQ(by_name.at("inner.gain").range, "(0, 1)");
  EXPECT_EQ(by_name.at("inner.steps").range, ">= 1");
  EXPECT_EQ(infos.front().name, "cell_m");  // declaration order
}

TEST(KeyRange, TextAndMembership) {
  EXPECT_EQ(Range::ClosedOpen(0, 0.5).Text(), "[0, 0.5)");
  EXPECT_EQ(Range::Above(0).Text(), "> 0");
  EXPECT_EQ(Range::AtMost(3).Text(), "<= 3");
  EXPECT_EQ(Range::Any().Text(), "any");
  EXPECT_EQ(Range::Closed(1, 1e6).Text(), "[1, 1000000]");
  EXPECT_TRUE(Range::OpenClosed(0.5, 1).Contains(1));
  EXPECT_FALSE(Range::OpenClosed(0.5, 1).Contains(0.5));
  EXPECT_FALSE(Range::Any().Contains(std::nan("")));
  EXPECT_EQ(keys::FormatNumber(0.95f), "0.95");
  EXPECT_EQ(keys::FormatNumber(1e-6), "1e-06");
}

}  // namespace
}  // namespace ddslam
