// CoreSLAM log parsing (see coreslam.hpp).
#include "datasets/coreslam.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "datasets/carmen.hpp"

namespace ddslam::datasets {
namespace {

// Where a line's fields are; the layout is told apart by the field count.
struct Layout {
  size_t header_fields;  // fields before the ranges
  size_t left_field, right_field;
  bool right_negated;  // the file holds -(right ticks)
};
// exp2.dat: stamp, unused, left ticks, right ticks, 21 robot fields, ranges.
constexpr Layout kExp2Layout{25, 2, 3, false};
// The original tinySLAM distribution's test_lab.dat / test_lab2.dat: stamp, left ticks q1, right
// ticks as -q2, three floats, seven zeros, ranges. Its reader (test/test_lab_reverse.c) negates q2
// only: q1 and -q2 both grow when the robot drives forward, and the yaw comes from (-q2) - q1.
constexpr Layout kTinySlamLayout{13, 1, 2, true};
constexpr size_t kMinHeaderFields = 13;

const Layout* LayoutFor(size_t fields, int beams) {
  for (const Layout* l : {&kExp2Layout, &kTinySlamLayout}) {
    if (fields == l->header_fields + static_cast<size_t>(beams)) return l;
  }
  return nullptr;
}

// Splits a line on blanks.
std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

bool ParseDouble(const std::string& text, double& value) {
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno == 0 && std::isfinite(value);
}

bool ParseInteger(const std::string& text, int64_t& value) {
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(text.c_str(), &end, 10);
  return end == text.c_str() + text.size() && errno == 0 && !text.empty();
}

// One line into its two records; returns the reason when it is malformed.
std::string ParseLine(const std::string& line, const CoreslamOptions& o, WheelTicksRecord& ticks, LaserRecord& laser) {
  const std::vector<std::string> f = SplitFields(line);
  const Layout* layout = LayoutFor(f.size(), o.beams);
  if (layout == nullptr) {
    return "expected " + std::to_string(kExp2Layout.header_fields + static_cast<size_t>(o.beams)) +
           " fields (25 robot fields and " + std::to_string(o.beams) + " ranges) or " +
           std::to_string(kTinySlamLayout.header_fields + static_cast<size_t>(o.beams)) +
           " (13 and the ranges), found " + std::to_string(f.size());
  }
  const size_t kHeaderFields = layout->header_fields;
  int64_t stamp_us = 0;
  if (!ParseInteger(f[0], stamp_us) || stamp_us < 0) return "field 1: expected the timestamp in microseconds";
  if (!ParseInteger(f[layout->left_field], ticks.left_ticks)) {
    return "field " + std::to_string(layout->left_field + 1) + ": expected the left wheel's tick counter";
  }
  if (!ParseInteger(f[layout->right_field], ticks.right_ticks)) {
    return "field " + std::to_string(layout->right_field + 1) + ": expected the right wheel's tick counter";
  }
  if (layout->right_negated) ticks.right_ticks = -ticks.right_ticks;
  for (size_t i = 1; i < kHeaderFields; ++i) {
    double unused = 0;
    if (!ParseDouble(f[i], unused)) return "field " + std::to_string(i + 1) + ": expected a number";
  }
  ticks.stamp_s = static_cast<double>(stamp_us) * 1e-6;
  laser.stamp_s = ticks.stamp_s;
  laser.range_min_m = o.range_min_m;
  laser.range_max_m = o.range_max_m;
  laser.angle_min_rad = -o.fov_rad / 2;
  laser.angle_increment_rad = o.fov_rad / (o.beams - 1);
  laser.ranges_m.resize(static_cast<size_t>(o.beams));
  for (size_t i = 0; i < laser.ranges_m.size(); ++i) {
    double mm = 0;
    if (!ParseDouble(f[kHeaderFields + i], mm) || mm < 0) {
      return "field " + std::to_string(kHeaderFields + i + 1) + ": expected a range >= 0 in mm";
    }
    const double m = mm * 1e-3;
    float& out = laser.ranges_m[o.beams_clockwise ? laser.ranges_m.size() - 1 - i : i];
    if (mm == 0) {
      out = std::numeric_limits<float>::infinity();  // REP 117: no return
    } else if (m < o.range_min_m) {
      out = std::numeric_limits<float>::quiet_NaN();  // an error code, not a distance
    } else {
      out = static_cast<float>(m);
    }
  }
  return "";
}

}  // namespace

CoreslamLog ReadCoreslam(const std::string& path, const CoreslamOptions& o) {
  if (o.beams < 2) throw DatasetError(path + ": beams must be >= 2");
  CoreslamLog log;
  LineReader in(path);
  std::string line;
  while (in.Next(line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(in.line_number());
    WheelTicksRecord ticks;
    LaserRecord laser;
    std::string problem = ParseLine(line, o, ticks, laser);
    if (problem.empty() && in.last_line_unterminated()) problem = "the file ends inside this line (truncated)";
    if (!problem.empty()) {
      if (!o.skip_bad_lines) throw DatasetError(where + ": " + problem);
      ++log.skipped_lines;
      if (log.skipped_reasons.size() < 10) log.skipped_reasons.push_back(where + ": " + problem);
      continue;
    }
    log.records.push_back(ticks);
    log.records.push_back(std::move(laser));
  }
  return log;
}

bool IsCoreslamLog(const std::string& path) {
  try {
    LineReader in(path);
    std::string line;
    while (in.Next(line)) {
      const std::vector<std::string> f = SplitFields(line);
      if (f.empty()) continue;
      if (f.size() < kMinHeaderFields) return false;
      // Numbers only (CARMEN lines start with a keyword), an integer stamp first.
      int64_t stamp = 0;
      double number = 0;
      for (size_t i = 1; i < kMinHeaderFields; ++i) {
        if (!ParseDouble(f[i], number)) return false;
      }
      return ParseInteger(f[0], stamp);
    }
  } catch (const DatasetError&) {
  }
  return false;
}

}  // namespace ddslam::datasets
