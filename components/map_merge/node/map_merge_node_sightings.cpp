// The map_merge process's sightings half: the robots' trajectories and their sightings of each
// other in, each robot's frame from them (see map_merge_node.hpp).
#include <cmath>
#include <vector>

#include "map_merge_node.hpp"
#include "runtime/msg_conversions.hpp"

namespace ddslam::map_merge {

void MapMergeNode::OnRobotTrajectory(size_t robot, const nav_msgs::msg::dds_::Path_& msg) {
  RobotTrajectory trajectory;
  for (const auto& p : msg.poses()) {
    const double stamp_s = msgs::ToSeconds(p.header().stamp());
    const grid::Pose2 pose{p.pose().position().x(), p.pose().position().y(), msgs::YawOf(p.pose().orientation())};
    if (!std::isfinite(stamp_s) || !std::isfinite(pose.x_m) || !std::isfinite(pose.y_m) ||
        !std::isfinite(pose.yaw_rad) || (!trajectory.empty() && stamp_s <= trajectory.back().stamp_s)) {
      continue;  // a pose out of order or not finite cannot be interpolated
    }
    trajectory.push_back({stamp_s, pose});
  }
  trajectories_[robot] = std::move(trajectory);
  ++trajectories_received_;
  sightings_changed_ = true;
}

void MapMergeNode::OnRobotSightings(size_t robot, const ddslam_msgs::msg::dds_::LandmarkObservationArray_& msg) {
  const double stamp_s = msgs::ToSeconds(msg.header().stamp());
  for (const auto& o : msg.observations()) {
    const std::string seen = "robot" + std::to_string(o.marker_id());
    const auto it = std::find(robots_.begin(), robots_.end(), seen);
    if (it == robots_.end()) {
      ++unknown_robot_sightings_;
      continue;
    }
    if (!std::isfinite(stamp_s) || !std::isfinite(o.range_m()) || !std::isfinite(o.bearing_rad()) || o.range_m() <= 0) {
      bad_sighting_.Warn(robots_[robot], ": a sighting of ", seen, " not finite or of no range dropped");
      continue;
    }
    sightings_.push_back({stamp_s, robot, static_cast<size_t>(it - robots_.begin()), o.range_m(), o.bearing_rad()});
  }
  sightings_changed_ = true;
}

void MapMergeNode::PlaceBySightings() {
  const size_t n = robots_.size();
  std::vector<std::optional<grid::Pose2>> placed(n);
  for (size_t i = 0; i < n && i < merged_.alignments.size(); ++i) {
    if (merged_.alignments[i].aligned) placed[i] = merged_.alignments[i].robot_in_merged;
  }
  // Every robot by sightings alone, against the ones the landmarks place ...
  for (size_t i = 0; i < n; ++i) {
    sighting_alignments_[i] = AlignBySightings(sightings_, trajectories_, placed, i, robots_[i], config_.sightings);
  }
  // ... and those the landmarks leave apart placed by them, one after the other.
  // (Each is aligned again only when robots were placed since its last alignment.)
  placed_by_sightings_.assign(n, false);
  size_t placements = 0;
  std::vector<size_t> aligned_at(n, 0);  // the count of placements a robot's alignment saw
  for (bool progress = true; progress;) {
    progress = false;
    for (size_t i = 0; i < n; ++i) {
      if (placed[i]) continue;
      if (aligned_at[i] != placements) {
        sighting_alignments_[i] = AlignBySightings(sightings_, trajectories_, placed, i, robots_[i], config_.sightings);
        aligned_at[i] = placements;
      }
      if (!sighting_alignments_[i].aligned) continue;
      placed[i] = sighting_alignments_[i].robot_in_merged;
      placed_by_sightings_[i] = true;
      ++placements;
      progress = true;
    }
  }
}

void MapMergeNode::MergeNow() {
  if (!sightings_changed_ && !grids_changed_) return;
  if (config_.use_sightings && sightings_changed_) PlaceBySightings();
  sightings_changed_ = false;
  if (config_.merge_grids) MergeGridsNow();
  PublishPlacements();
}

}  // namespace ddslam::map_merge
