#pragma once
// Any bundled dataset format behind one call: the format detected from the content (or named), and
// what its reader produced in a common shape, for `ddslam replay`, `ddslam run` and the offline tools.
#include <map>
#include <string>
#include <vector>

#include "datasets/coreslam.hpp"
#include "datasets/records.hpp"

namespace ddslam::datasets {

enum class Format { kCarmen, kCoreslam, kMrclam, kSimulation };

// "carmen" | "coreslam" | "mrclam" | "simulation"; throws DatasetError naming the accepted values otherwise.
Format ParseFormat(const std::string& name);
const char* FormatName(Format format);

// An MRCLAM directory, a simulated world (YAML with a `simulation:` section), a CoreSLAM log
// (numeric lines), else CARMEN.
Format DetectFormat(const std::string& path);

struct DatasetOptions {
  int robot = 1;  // MRCLAM: 1..5; the single-robot formats accept only 1
  bool skip_bad_lines = false;
  CoreslamOptions coreslam;  // the laser of a CoreSLAM log
};

// One robot's data, whatever the format.
struct Dataset {
  Format format = Format::kCarmen;
  std::vector<Record> records;                  // file order (MRCLAM: stamp order)
  std::vector<GroundTruthRecord> ground_truth;  // MRCLAM's motion capture, the simulator's truth
  std::map<int, grid::Point2> landmarks;        // MRCLAM's and the simulator's landmark positions
  grid::Pose2 laser_mount;                      // where the simulator's laser sits (others: unknown, 0)
  bool velocities_only = false;                 // odometry records carry velocities, not a pose
  size_t skipped_lines = 0;
  std::vector<std::string> skipped_reasons;
  std::string notes;  // what the reader dropped, for the user (empty: nothing)
};

// Throws DatasetError("FILE:LINE: ...") as the format's reader does.
Dataset ReadDataset(const std::string& path, Format format, const DatasetOptions& options = {});

}  // namespace ddslam::datasets
