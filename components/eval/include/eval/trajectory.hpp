#pragma once
// Trajectories as stamped planar poses, and the TUM text format (`stamp x y z qx qy qz qw`).
#include <optional>
#include <string>
#include <vector>

#include "grid/geometry.hpp"

namespace ddslam::eval {

struct StampedPose {
  double stamp_s = 0;
  grid::Pose2 pose;
};

using Trajectory = std::vector<StampedPose>;  // sorted by stamp

// The pose at `stamp_s`, linearly interpolated (yaw along the short arc); nullopt outside the span.
std::optional<grid::Pose2> PoseAt(const Trajectory& trajectory, double stamp_s);

// The poses of a frame at `mount` on the trajectory's (e.g. the laser's on base_link's), same stamps.
Trajectory Mounted(const Trajectory& trajectory, const grid::Pose2& mount);

// Reads a TUM file; throws std::runtime_error("FILE:LINE: ...") on a malformed line or unsorted stamps.
Trajectory ReadTum(const std::string& path);
// Writes a TUM file; of poses sharing a stamp (to the nanosecond) only the last, so that ReadTum reads it.
void WriteTum(const std::string& path, const Trajectory& trajectory);

}  // namespace ddslam::eval
