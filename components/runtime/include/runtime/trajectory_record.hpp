#pragma once
// A backend's whole estimated trajectory, kept compactly for hours of scans, and the nav_msgs/Path
// views of it that /trajectory carries.
#include <cstddef>
#include <deque>
#include <string>
#include <vector>

#include "common/checkpoint_file.hpp"
#include "grid/geometry.hpp"
#include "nav_msgs.h"

namespace ddslam {

// Every pose a backend estimated, in order: 24 bytes a pose (the stamp as a double, the pose as
// floats: 8 um at 100 m, 0.3 urad), in fixed-size blocks, so a long run grows by that and no more.
class TrajectoryRecord {
 public:
  static constexpr size_t kBytesPerPose = 24;

  void Append(double stamp_s, const grid::Pose2& pose);
  void Assign(const std::vector<TrajectoryPoint>& points);
  size_t size() const { return poses_.size(); }
  bool empty() const { return poses_.empty(); }
  TrajectoryPoint at(size_t i) const;
  // As checkpoints store it.
  std::vector<TrajectoryPoint> Points() const;
  // The trajectory as a nav_msgs/Path in `frame`, stamped `stamp_s`. With max_poses > 0 and a longer
  // trajectory, evenly thinned to at most max_poses: every k-th pose from the first, and always the
  // newest, so a viewer's path stays bounded; max_poses 0 gives every pose.
  nav_msgs::msg::dds_::Path_ ToPath(const std::string& frame, double stamp_s, size_t max_poses) const;

 private:
  // One pose, compact.
  struct CompactPose {
    double stamp_s;
    float x_m, y_m, yaw_rad;
  };
  static_assert(sizeof(CompactPose) == kBytesPerPose, "the documented size of a stored pose");
  std::deque<CompactPose> poses_;
};

}  // namespace ddslam
