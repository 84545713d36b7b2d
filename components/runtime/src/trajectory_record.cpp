// A backend's compact trajectory and its nav_msgs/Path views (see trajectory_record.hpp).
#include "runtime/trajectory_record.hpp"

#include "runtime/msg_conversions.hpp"

namespace ddslam {

void TrajectoryRecord::Append(double stamp_s, const grid::Pose2& pose) {
  poses_.push_back(
      {stamp_s, static_cast<float>(pose.x_m), static_cast<float>(pose.y_m), static_cast<float>(pose.yaw_rad)});
}

void TrajectoryRecord::Assign(const std::vector<TrajectoryPoint>& points) {
  poses_.clear();
  for (const TrajectoryPoint& p : points) Append(p.stamp_s, p.pose);
}

TrajectoryPoint TrajectoryRecord::at(size_t i) const {
  const CompactPose& p = poses_.at(i);
  return {p.stamp_s, {p.x_m, p.y_m, p.yaw_rad}};
}

std::vector<TrajectoryPoint> TrajectoryRecord::Points() const {
  std::vector<TrajectoryPoint> points;
  points.reserve(poses_.size());
  for (size_t i = 0; i < poses_.size(); ++i) points.push_back(at(i));
  return points;
}

nav_msgs::msg::dds_::Path_ TrajectoryRecord::ToPath(const std::string& frame, double stamp_s, size_t max_poses) const {
  nav_msgs::msg::dds_::Path_ path;
  path.header().stamp(msgs::ToTime(stamp_s));
  path.header().frame_id(frame);
  if (poses_.empty()) return path;
  const size_t n = poses_.size();
  // The stride k = ceil(n / max_poses) keeps poses 0, k, 2k, ... (at most max_poses of them), and the
  // newest replaces the last kept one when it is not a multiple of k.
  const size_t stride = (max_poses == 0 || n <= max_poses) ? 1 : (n + max_poses - 1) / max_poses;
  auto& out = path.poses();
  out.reserve(n / stride + 1);
  const auto add = [&](size_t i) {
    const TrajectoryPoint p = at(i);
    geometry_msgs::msg::dds_::PoseStamped_ pose;
    pose.header().stamp(msgs::ToTime(p.stamp_s));
    pose.header().frame_id(frame);
    pose.pose(msgs::ToPose(p.pose));
    out.push_back(pose);
  };
  for (size_t i = 0; i < n; i += stride) add(i);
  if ((n - 1) % stride != 0) {
    if (max_poses != 0 && out.size() >= max_poses) out.pop_back();
    add(n - 1);
  }
  return path;
}

}  // namespace ddslam
