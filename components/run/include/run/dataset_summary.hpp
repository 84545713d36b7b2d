#pragma once
// What a dataset holds for a run, read once before anything starts: what the backend will account
// for, the references to score against, and what the graph must be told about the data.
#include <string>
#include <vector>

#include "datasets/dataset.hpp"
#include "eval/landmarks.hpp"
#include "eval/trajectory.hpp"
#include "run/run_options.hpp"
#include "run/scan_placement.hpp"

namespace ddslam::run {

// The dataset as a run sees it.
struct DatasetSummary {
  datasets::Format format = datasets::Format::kCarmen;
  std::string format_name;  // "rosbag2" or the datasets format
  size_t events = 0;        // messages the backend will account for
  std::string event_name = "scans";
  bool grid_for_fastslam = false;    // scans and landmarks: fastslam maps with its per-particle grid
  bool synthetic_clock = false;      // replayed on the synthetic clock: no speed can be judged from stamps
  bool reordered = false;            // the reader sorted the log by stamp (datasets/stamp_order.hpp)
  bool has_odometry = true;          // none (or withheld): tinyslam maps from scans alone
  bool has_imu = false;              // IMU samples (not withheld): heading from the gyro
  bool has_robot_sightings = false;  // sightings of the other robots (MRCLAM): robot_sightings
  bool has_camera = false;           // camera frames (a simulated camera, a recording's images): aruco runs
  double first_s = 0, last_s = 0;
  std::string notes;  // what the reader dropped or changed
  eval::Trajectory ground_truth;
  eval::Trajectory dead_reckoning;  // the dataset's odometry alone (datasets/dead_reckoning.hpp)
  eval::LandmarkPositions landmarks;
  std::vector<ScanReturns> scans;  // kept when there is no reference (relations, ground truth), for scan consistency
};

// tinyslam accounts for every scan; fastslam for every odometry and sighting message, and every
// scan when its grid is on. `keep_scans`: the scans' returns for scan consistency (a dataset without
// relations). Throws datasets::DatasetError for an unreadable dataset or one with nothing for the backend.
DatasetSummary Summarise(const RunOptions& o, bool keep_scans);

// The relations copied uncompressed into the output directory; returns the copy's path.
std::string CopyRelations(const std::string& found, const std::string& out_dir);

}  // namespace ddslam::run
