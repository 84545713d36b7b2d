// CARMEN log parsing (see carmen.hpp). Field orders from the CARMEN logger's format description:
//   FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp hostname logger_timestamp
//   ROBOTLASER1 type start_angle fov resolution max_range accuracy remission_mode n r1..rn
//               m e1..em laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv
//               forward_safety side_safety turn_axis ipc_timestamp hostname logger_timestamp
//   ODOM x y theta tv rv accel ipc_timestamp hostname logger_timestamp
#include "datasets/carmen.hpp"

#include <zlib.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace ddslam::datasets {

double StampOf(const Record& record) {
  return std::visit([](const auto& r) { return r.stamp_s; }, record);
}

LineReader::LineReader(const std::string& path) {
  file_ = gzopen(path.c_str(), "rb");  // reads plain files transparently
  if (file_ == nullptr) throw DatasetError(path + ": cannot open the dataset file");
}

LineReader::~LineReader() {
  if (file_ != nullptr) gzclose(static_cast<gzFile>(file_));
}

bool LineReader::Next(std::string& line) {
  line.clear();
  char buf[65536];
  bool any = false;
  while (gzgets(static_cast<gzFile>(file_), buf, sizeof buf) != nullptr) {
    any = true;
    line += buf;
    if (!line.empty() && line.back() == '\n') {
      line.pop_back();
      if (!line.empty() && line.back() == '\r') line.pop_back();
      ++line_number_;
      unterminated_ = false;
      return true;
    }
  }
  if (!any) return false;
  ++line_number_;
  unterminated_ = true;
  return true;
}

namespace {

// Splits a line into whitespace-separated fields and reads them as numbers with clear errors.
class Fields {
 public:
  Fields(const std::string& line, std::string where) : where_(std::move(where)) {
    std::istringstream in(line);
    std::string f;
    while (in >> f) fields_.push_back(f);
  }
  size_t size() const { return fields_.size(); }
  const std::string& Word(size_t i) const {
    if (i >= fields_.size())
      Fail("expected at least " + std::to_string(i + 1) + " fields, found " + std::to_string(fields_.size()));
    return fields_[i];
  }
  double Number(size_t i, const char* name) const {
    const std::string& text = Word(i);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0')
      Fail(std::string("field ") + std::to_string(i + 1) + " (" + name + ") '" + text + "' is not a number");
    if (!std::isfinite(v)) Fail(std::string("field ") + std::to_string(i + 1) + " (" + name + ") is not finite");
    return v;
  }
  size_t Count(size_t i, const char* name, size_t max) const {
    const double v = Number(i, name);
    if (v < 0 || v != std::floor(v) || v > static_cast<double>(max)) {
      Fail(std::string("field ") + std::to_string(i + 1) + " (" + name + ") must be a count up to " +
           std::to_string(max));
    }
    return static_cast<size_t>(v);
  }
  [[noreturn]] void Fail(const std::string& what) const { throw DatasetError(where_ + ": " + what); }

 private:
  std::vector<std::string> fields_;
  std::string where_;
};

float ToRange(double r, const CarmenOptions& o) {
  if (r >= o.max_range_m) return std::numeric_limits<float>::infinity();
  return static_cast<float>(r);
}

void ParseFlaser(const Fields& f, const CarmenOptions& o, std::vector<Record>& out) {
  const size_t n = f.Count(1, "num_readings", 100000);
  if (n < 2) f.Fail("a scan needs at least 2 readings");
  LaserRecord laser;
  laser.angle_min_rad = -o.flaser_fov_rad / 2;
  // An odd count (181, 361) spans the field of view inclusively, a beam at each end and one straight
  // ahead (GMapping's CARMEN reader assumes the same); an even count (180, 360) is fov / n apart.
  laser.angle_increment_rad = o.flaser_fov_rad / static_cast<double>(n % 2 == 1 ? n - 1 : n);
  laser.range_min_m = o.min_range_m;
  laser.range_max_m = o.max_range_m;
  for (size_t i = 0; i < n; ++i) laser.ranges_m.push_back(ToRange(f.Number(2 + i, "range"), o));
  const size_t p = 2 + n;
  OdometryRecord odom;
  odom.pose = {f.Number(p + 3, "odom_x"), f.Number(p + 4, "odom_y"), f.Number(p + 5, "odom_theta")};
  laser.stamp_s = odom.stamp_s = f.Number(p + 6, "ipc_timestamp");
  out.emplace_back(odom);
  out.emplace_back(std::move(laser));
}

void ParseRobotLaser(const Fields& f, const CarmenOptions& o, std::vector<Record>& out) {
  LaserRecord laser;
  laser.angle_min_rad = f.Number(2, "start_angle");
  const double fov = f.Number(3, "field_of_view");
  laser.angle_increment_rad = f.Number(4, "angular_resolution");
  const double max_range = f.Number(5, "maximum_range");
  const size_t n = f.Count(8, "num_readings", 100000);
  if (n < 2) f.Fail("a scan needs at least 2 readings");
  if (std::abs(laser.angle_increment_rad * static_cast<double>(n - 1) - fov) >
      2 * std::abs(laser.angle_increment_rad)) {
    f.Fail("num_readings does not match field_of_view / angular_resolution");
  }
  laser.range_min_m = o.min_range_m;
  laser.range_max_m = std::min(max_range, o.max_range_m);
  CarmenOptions clip = o;
  clip.max_range_m = laser.range_max_m;
  for (size_t i = 0; i < n; ++i) laser.ranges_m.push_back(ToRange(f.Number(9 + i, "range"), clip));
  const size_t m = f.Count(9 + n, "num_remissions", 100000);
  const size_t p = 10 + n + m;
  OdometryRecord odom;
  odom.pose = {f.Number(p + 3, "robot_x"), f.Number(p + 4, "robot_y"), f.Number(p + 5, "robot_theta")};
  laser.stamp_s = odom.stamp_s = f.Number(p + 11, "ipc_timestamp");
  out.emplace_back(odom);
  out.emplace_back(std::move(laser));
}

// False for an ODOM line without a stamp (ipc and logger timestamps 0: the corrected pose that
// many Radish "-corrected" logs write after each scan, whose own line already carries its odometry).
bool ParseOdom(const Fields& f, std::vector<Record>& out) {
  OdometryRecord odom;
  odom.pose = {f.Number(1, "x"), f.Number(2, "y"), f.Number(3, "theta")};
  odom.linear_mps = f.Number(4, "tv");
  odom.angular_radps = f.Number(5, "rv");
  odom.stamp_s = f.Number(7, "ipc_timestamp");
  const double logger_s = f.size() > 9 ? f.Number(9, "logger_timestamp") : 0.0;
  if (odom.stamp_s == 0 && logger_s == 0) return false;
  out.emplace_back(odom);
  return true;
}

}  // namespace

CarmenLog ReadCarmen(const std::string& path, const CarmenOptions& options) {
  CarmenLog log;
  LineReader reader(path);
  std::string line;
  while (reader.Next(line)) {
    const std::string where = path + ":" + std::to_string(reader.line_number());
    if (line.empty() || line[0] == '#') continue;
    try {
      if (reader.last_line_unterminated()) throw DatasetError(where + ": the file ends inside this line (truncated)");
      const Fields fields(line, where);
      if (fields.size() == 0) continue;
      const std::string& kind = fields.Word(0);
      if (kind == "FLASER") {
        ParseFlaser(fields, options, log.records);
      } else if (kind == "ROBOTLASER1") {
        ParseRobotLaser(fields, options, log.records);
      } else if (kind == "ODOM") {
        if (!ParseOdom(fields, log.records)) ++log.unstamped_odometry;
      }
    } catch (const DatasetError& e) {
      if (!options.skip_bad_lines) throw;
      ++log.skipped_lines;
      if (log.skipped_reasons.size() < 10) log.skipped_reasons.push_back(e.what());
    }
  }
  return log;
}

}  // namespace ddslam::datasets
