#pragma once
// What `ddslam run` collected, and the files it writes from it: trajectory.tum, landmarks.csv,
// map.png, metrics.json and report.md (with the summary printed to stdout).
#include <optional>
#include <string>
#include <vector>

#include "eval/landmarks.hpp"
#include "eval/trajectory.hpp"
#include "run/scan_placement.hpp"

namespace ddslam::run {

// One run's inputs, outputs and timings.
struct RunRecord {
  std::string dataset, backend, vendor;
  std::vector<std::string> parameters;  // the graph overrides
  std::string event_name = "scans";     // what the backend accounts for
  size_t events_in_dataset = 0;
  double data_span_s = 0;
  double wall_s = 0;  // from the graph's start until the last scan was processed
  size_t processed = 0, skipped = 0, rejected = 0;
  size_t dropped_upstream = 0;         // dropped by a front end (lidar_ingest, odometry) before the backend
  std::vector<double> update_times_s;  // per processed message
  eval::Trajectory trajectory;         // /pose, in order
  std::string map_yaml;                // as saved by the map server ("" for backends without a grid)
  eval::LandmarkPositions landmarks;   // the backend's final /landmark_map (landmark backends)
  eval::Trajectory ground_truth;       // from the dataset, when it has one
  eval::Trajectory dead_reckoning;     // the dataset's odometry alone, scored beside the estimate
  eval::Trajectory odometry;           // /odom as the odometry process published it (wheels, or wheels + gyro)
  eval::LandmarkPositions landmark_truth;
  // The dataset's scans, kept when it has no reference (no ground truth, no relations): the estimate
  // and the dead reckoning are then scored by how well they make the scans agree (scan consistency).
  std::vector<ScanReturns> scans;
  // The relations are of the poses the log's scans were placed at, the laser's (CARMEN): with a
  // laser mount given (--laser-mount), the trajectory (base_link) is composed with it before scoring.
  std::optional<grid::Pose2> relations_mount;
};

// Writes the result files into `out_dir`; `relations_path` (may be empty) is the reference the
// trajectory is scored against. Returns 0, or 1 if a file could not be written.
int WriteRunResults(const RunRecord& record, const std::string& relations_path, const std::string& out_dir);

}  // namespace ddslam::run
