// MRCLAM reader (see mrclam.hpp).
#include "datasets/mrclam.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "datasets/carmen.hpp"
#include "odometry/kinematics.hpp"

namespace ddslam::datasets {
namespace {

std::string Existing(const std::string& directory, const std::string& name) {
  for (const std::string& candidate : {directory + "/" + name, directory + "/" + name + ".gz"}) {
    if (access(candidate.c_str(), R_OK) == 0) return candidate;
  }
  throw DatasetError(directory + "/" + name + ": missing (also looked for " + name + ".gz)");
}

// Whether a column holds an id: a whole number an int can hold.
bool IsId(double v) { return v == std::floor(v) && std::fabs(v) <= 1e9; }

// Reads the numeric columns of every non-comment line; `on_line` gets them with the line number.
// The columns listed in `id_columns` must be ids (subject numbers, barcodes).
template <typename OnLine>
void ReadColumns(const std::string& path, size_t columns, std::initializer_list<size_t> id_columns,
                 const MrclamOptions& o, MrclamLog& log, OnLine on_line) {
  LineReader in(path);
  std::string line;
  while (in.Next(line)) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> values(columns);
    bool ok = true;
    for (double& v : values) ok = ok && static_cast<bool>(fields >> v) && std::isfinite(v);
    std::string rest;
    if (ok && fields >> rest) ok = false;
    bool ids_ok = true;
    for (size_t c : id_columns) ids_ok = ids_ok && (!ok || IsId(values[c]));
    if (!ok || !ids_ok) {
      const std::string reason = path + ":" + std::to_string(in.line_number()) + ": expected " +
                                 std::to_string(columns) + " finite numbers" +
                                 (ids_ok ? "" : ", and whole numbers in the id columns");
      if (!o.skip_bad_lines) throw DatasetError(reason);
      ++log.skipped_lines;
      if (log.skipped_reasons.size() < 10) log.skipped_reasons.push_back(reason);
      continue;
    }
    on_line(values, in.line_number());
  }
}

}  // namespace

bool IsMrclamDirectory(const std::string& path) {
  struct stat info {};
  if (stat(path.c_str(), &info) != 0 || !S_ISDIR(info.st_mode)) return false;
  return access((path + "/Barcodes.dat").c_str(), R_OK) == 0 || access((path + "/Barcodes.dat.gz").c_str(), R_OK) == 0;
}

MrclamLog ReadMrclam(const std::string& directory, const MrclamOptions& o) {
  if (o.robot < 1 || o.robot > 5) throw DatasetError(directory + ": robot " + std::to_string(o.robot) + " (1..5)");
  MrclamLog log;
  std::map<int, int> subject_of_barcode;
  ReadColumns(Existing(directory, "Barcodes.dat"), 2, {0, 1}, o, log, [&](const std::vector<double>& v, size_t) {
    subject_of_barcode[static_cast<int>(v[1])] = static_cast<int>(v[0]);
  });
  ReadColumns(Existing(directory, "Landmark_Groundtruth.dat"), 5, {0}, o, log,
              [&](const std::vector<double>& v, size_t) {
                log.landmarks[static_cast<int>(v[0])] = {v[1], v[2]};
              });
  const std::string robot = "Robot" + std::to_string(o.robot) + "_";
  // Odometry: each (t, v, w) holds until the next stamp; the pose at each stamp is integrated exactly.
  const std::string odometry_path = Existing(directory, robot + "Odometry.dat");
  grid::Pose2 pose;
  double previous_s = -1, v_mps = 0, w_radps = 0;
  ReadColumns(odometry_path, 3, {}, o, log, [&](const std::vector<double>& v, size_t line) {
    if (previous_s >= 0) {
      if (v[0] < previous_s) {
        throw DatasetError(odometry_path + ":" + std::to_string(line) + ": stamp " + std::to_string(v[0]) +
                           " is before the previous one");
      }
      pose = odometry::IntegrateVelocity(pose, v_mps, w_radps, v[0] - previous_s);
    }
    const bool repeated = previous_s >= 0 && v[0] == previous_s;
    previous_s = v[0];
    v_mps = v[1];
    w_radps = v[2];
    if (repeated) {  // a second command at one instant: it is the one held from here (no time passed)
      auto& last = std::get<OdometryRecord>(log.records.back());
      last.linear_mps = v[1];
      last.angular_radps = v[2];
      ++log.repeated_odometry_stamps;
      return;
    }
    OdometryRecord r;
    r.stamp_s = v[0];
    r.pose = pose;
    r.linear_mps = v[1];
    r.angular_radps = v[2];
    log.records.push_back(r);
  });
  // Measurements: sightings sharing a stamp form one record.
  std::vector<LandmarkRecord> sightings;
  std::vector<RobotSightingRecord> robots_seen;
  ReadColumns(Existing(directory, robot + "Measurement.dat"), 4, {1}, o, log,
              [&](const std::vector<double>& v, size_t) {
                const auto subject = subject_of_barcode.find(static_cast<int>(v[1]));
                if (subject == subject_of_barcode.end()) {
                  ++log.unknown_barcodes;
                  return;
                }
                if (subject->second <= 5) {
                  ++log.robot_sightings;
                  if (robots_seen.empty() || robots_seen.back().stamp_s != v[0]) robots_seen.push_back({v[0], {}});
                  robots_seen.back().sightings.push_back({subject->second, v[2], v[3]});
                  return;
                }
                if (sightings.empty() || sightings.back().stamp_s != v[0]) sightings.push_back({v[0], {}});
                sightings.back().sightings.push_back({subject->second, v[2], v[3]});
              });
  ReadColumns(Existing(directory, robot + "Groundtruth.dat"), 4, {}, o, log, [&](const std::vector<double>& v, size_t) {
    log.ground_truth.push_back({v[0], {v[1], v[2], v[3]}});
  });
  for (auto& s : sightings) log.records.push_back(std::move(s));
  for (auto& s : robots_seen) log.records.push_back(std::move(s));
  std::stable_sort(log.records.begin(), log.records.end(),
                   [](const Record& a, const Record& b) { return StampOf(a) < StampOf(b); });
  return log;
}

}  // namespace ddslam::datasets
