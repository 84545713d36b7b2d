#pragma once
// UTIAS MRCLAM (Leung et al. 2011) datasets: a directory with Barcodes.dat, Landmark_Groundtruth.dat
// and per robot RobotN_Odometry.dat (time, v, omega), RobotN_Measurement.dat (time, barcode, range,
// bearing) and RobotN_Groundtruth.dat (time, x, y, theta); each file plain or gzipped (.dat.gz).
#include <map>
#include <string>
#include <vector>

#include "datasets/records.hpp"

namespace ddslam::datasets {

struct MrclamOptions {
  int robot = 1;  // 1..5
  bool skip_bad_lines = false;
};

// One robot's data.
struct MrclamLog {
  // In stamp order: OdometryRecords (the velocities integrated exactly from (0, 0, 0), as a robot's
  // base driver would report its dead reckoning) and LandmarkRecords (sightings of one instant,
  // barcodes mapped to landmark subjects 6..20) and RobotSightingRecords (sightings of the other
  // robots, subjects 1..5).
  std::vector<Record> records;
  std::vector<GroundTruthRecord> ground_truth;  // the robot's motion-capture poses
  std::map<int, grid::Point2> landmarks;        // subject -> ground-truth position
  size_t robot_sightings = 0;                   // sightings of the other robots (subjects 1-5): RobotSightingRecords
  size_t unknown_barcodes = 0;                  // sightings of barcodes Barcodes.dat does not list, dropped
  // Odometry lines that repeat the previous line's stamp: merged into it (its velocities replaced by
  // theirs, as they are held from that instant), so the stream's stamps move forward.
  size_t repeated_odometry_stamps = 0;
  size_t skipped_lines = 0;
  std::vector<std::string> skipped_reasons;
};

// True if `path` is a directory holding Barcodes.dat (or .gz).
bool IsMrclamDirectory(const std::string& path);

// Reads robot `options.robot`; throws DatasetError("FILE:LINE: ...") on a missing file, a malformed
// line (unless skip_bad_lines) or stamps that go backwards in the odometry.
MrclamLog ReadMrclam(const std::string& directory, const MrclamOptions& options = {});

}  // namespace ddslam::datasets
