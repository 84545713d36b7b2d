#pragma once
// Any bundled dataset format behind one call: the format detected from the content (or named), and
// what its reader produced in a common shape, for `ddslam replay`, `ddslam run` and the offline tools.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "datasets/coreslam.hpp"
#include "datasets/records.hpp"
#include "datasets/simulator.hpp"
#include "datasets/stamp_order.hpp"

namespace ddslam::datasets {

enum class Format { kCarmen, kCoreslam, kMrclam, kSimulation };

// "carmen" | "coreslam" | "mrclam" | "simulation"; throws DatasetError naming the accepted values otherwise.
Format ParseFormat(const std::string& name);
const char* FormatName(Format format);

// An MRCLAM directory, a simulated world (YAML with a `simulation:` section), a CoreSLAM log
// (numeric lines), else CARMEN.
Format DetectFormat(const std::string& path);

struct DatasetOptions {
  int robot = 1;  // MRCLAM: 1..5; a simulated world: 1..its robots list (simulator.hpp); the rest only 1
  bool skip_bad_lines = false;
  CoreslamOptions coreslam;  // the laser of a CoreSLAM log
  // CARMEN and CoreSLAM logs whose stamps cannot be replayed (datasets/synthetic_clock.hpp) replay on
  // a synthetic clock: scan k at (k + 1) * this.
  double synthetic_scan_period_s = 0.1;
  // Where the laser sits on the base, in place of the format's (CARMEN: none, its poses taken as
  // the laser's; CoreSLAM: 0.145 m ahead): for a log that does not record it, e.g. from `ddslam eval
  // mount`. Formats that give their own (a simulated world's laser.mount, a bag's /tf_static) or
  // have no laser (MRCLAM) refuse it.
  std::optional<grid::Pose2> laser_mount;
  // CARMEN and CoreSLAM logs are sorted by stamp when read (their stamps jitter); this keeps file order.
  bool keep_file_order = false;
};

// How a dataset's robot reports its motion (what `ddslam replay` publishes and how the odometry
// process must read it).
enum class OdometryKind {
  kPose,        // OdometryRecords carry the base's own dead-reckoned pose (CARMEN, the simulator)
  kVelocity,    // OdometryRecords carry only velocities (MRCLAM): the pose is not provided
  kWheelTicks,  // WheelTicksRecords: raw encoder counters (CoreSLAM)
};
const char* OdometryKindName(OdometryKind kind);

// The frame names a dataset's drivers would use (REP 105).
struct DatasetFrames {
  std::string odom = "odom";
  std::string base = "base_link";
  std::string laser = "laser";
  std::string camera = "camera_link";            // a simulated or image-folder camera's body
  std::string optical = "camera_optical_frame";  // its optical frame (the images' frame_id)
};

// One robot's data, whatever the format, with what the format knows about the robot.
struct Dataset {
  Format format = Format::kCarmen;
  std::vector<Record> records;                  // stamp order (a synthetic clock: file order)
  std::vector<GroundTruthRecord> ground_truth;  // MRCLAM's motion capture, the simulator's truth
  std::map<int, grid::Point2> landmarks;        // MRCLAM's and the simulator's landmark positions
  OdometryKind odometry = OdometryKind::kPose;
  DatasetFrames frames;
  // Where the laser sits on the base (frames.base -> frames.laser): the simulator's configured mount,
  // the CoreSLAM robot's 0.145 m, 0 for CARMEN logs (their poses are the laser's), or
  // DatasetOptions::laser_mount. Every LaserRecord's mount is this.
  grid::Pose2 laser_mount;
  size_t skipped_lines = 0;
  std::vector<std::string> skipped_reasons;
  // CARMEN and CoreSLAM logs (data at rest, on their own clock) are sorted by stamp: what moved.
  StampOrderReport stamp_order;
  std::string notes;  // what the reader dropped or changed, for the user (empty: nothing)
  // The stamps are the synthetic clock's (DatasetOptions::synthetic_scan_period_s), not the
  // robot's: speeds computed from them mean nothing (a robot 1 m from scan to scan "moves" at 10 m/s).
  bool synthetic_clock = false;
  // Simulated worlds: the world itself (its camera frames are rendered when they are sent).
  std::shared_ptr<const SimulationConfig> simulation;
  // rosbag2 recordings: the recorded /tf_static messages (CDR), published merged and latched in
  // place of the laser mount alone.
  std::vector<std::shared_ptr<const std::vector<uint8_t>>> static_transforms_cdr;
};

// Throws DatasetError("FILE:LINE: ...") as the format's reader does.
Dataset ReadDataset(const std::string& path, Format format, const DatasetOptions& options = {});

}  // namespace ddslam::datasets
