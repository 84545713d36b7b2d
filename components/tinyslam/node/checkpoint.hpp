#pragma once
// What a tinyslam checkpoint holds, and its encoding: the filter's state (pose, odometry anchor, map),
// the trajectory, the counters and the session it belongs to.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/checkpoint_file.hpp"
#include "grid/geometry.hpp"
#include "grid/occupancy_grid.hpp"

namespace ddslam::tinyslam {

// The state a tinyslam process resumes from.
struct TinySlamCheckpoint {
  double session_start_s = 0;  // wall clock; names the session (map_load_time of its maps)
  std::string map_frame;
  double last_stamp_s = 0;  // the newest processed scan
  grid::Pose2 pose;
  std::optional<grid::Pose2> last_odom;  // odometry pose of the newest processed scan
  uint64_t scans_inserted = 0;
  uint64_t processed = 0, skipped = 0, rejected = 0;
  std::vector<TrajectoryPoint> trajectory;
  std::optional<grid::OccupancyGrid> map;  // none before the first scan
  // The learned odometry noise scale (tinyslam/odometry_fusion.hpp Eq. 4); 1 in checkpoints written
  // before it was kept (it is the payload's last field).
  double odometry_noise_scale = 1.0;
};

inline constexpr const char* kCheckpointKind = "tinyslam";

// The payload of a checkpoint file; `map` is passed separately so the live grid is serialized
// without a copy of its own; `buffer` (optional) is a recycled one to write into.
std::vector<uint8_t> EncodeCheckpoint(const TinySlamCheckpoint& state, const grid::OccupancyGrid* map,
                                      std::vector<uint8_t> buffer = {});
// Throws CheckpointError naming `source` when the payload is corrupt.
TinySlamCheckpoint DecodeCheckpoint(const std::vector<uint8_t>& payload, const std::string& source);

}  // namespace ddslam::tinyslam
