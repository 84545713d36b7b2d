// The map_merge process's grid half: the robots' grids in, placed and merged onto /map (see
// map_merge_node.hpp).
#include <stdexcept>

#include "map_merge_node.hpp"
#include "runtime/msg_conversions.hpp"

namespace ddslam::map_merge {

void MapMergeNode::OnRobotGrid(size_t robot, const nav_msgs::msg::dds_::OccupancyGrid_& msg) {
  if (const std::string problem = msgs::CheckOccupancyGrid(msg); !problem.empty()) {
    bad_grid_.Warn(robots_[robot], ": grid refused: ", problem);
    return;
  }
  grid::OccupancyMap map = msgs::ToOccupancyMap(msg);
  if (std::abs(map.origin.yaw_rad) > 1e-9) {
    bad_grid_.Warn(robots_[robot], ": grid refused: its origin is rotated (yaw ", map.origin.yaw_rad,
                   " rad); only unrotated grids are merged");
    return;
  }
  grids_[robot] = std::move(map);
  stamp_s_ = std::max(stamp_s_, msgs::ToSeconds(msg.header().stamp()));
  ++grids_received_;
  grids_changed_ = true;
}

void MapMergeNode::MergeGridsNow() {
  if (!grids_changed_) return;
  grids_changed_ = false;
  const size_t n = robots_.size();
  std::vector<PlacedGrid> placed;
  std::vector<bool> done(n, false);
  std::vector<Placement> previous = grid_placements_;
  grid_placements_.assign(n, Placement{});
  // Robots the landmarks or sightings place bring their grids where those put them.
  const std::vector<Placement> base = Placements(false);
  bool any_placed = false;
  for (size_t i = 0; i < n; ++i) {
    if (!base[i].placed) continue;
    any_placed = true;
    if (!grids_[i]) continue;
    placed.push_back({&*grids_[i], base[i].in_merged});
    done[i] = true;
  }
  // Nobody placed otherwise: the first robot with a grid is the merged frame.
  if (!any_placed) {
    for (size_t i = 0; i < n && placed.empty(); ++i) {
      if (!grids_[i]) continue;
      placed.push_back({&*grids_[i], grid::Pose2{}});
      grid_placements_[i] = {true, grid::Pose2{}, "frame", 0.0, ""};
      done[i] = true;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if (!done[i]) grid_placements_[i].why_apart = grids_[i] ? "no grid in the merged frame to match" : "no grid yet";
  }
  // The grids placed so far, overlaid: what the others are matched against, and in the end /map.
  grid::OccupancyMap merged;
  const auto merge_placed = [&]() {
    try {
      merged = MergeGrids(placed, placed.empty() ? 0.05 : placed.front().map->resolution_m);
      return true;
    } catch (const std::invalid_argument& e) {
      // A robot's grid placed far off or much finer than the first: the last merged grid stands.
      bad_grid_.Warn("grids not merged: ", e.what());
      return false;
    }
  };
  bool merged_ok = merge_placed();
  // The others, matched against what is merged so far, until no more can be placed.
  for (bool progress = merged_ok && !placed.empty(); progress;) {
    progress = false;
    for (size_t i = 0; i < n; ++i) {
      if (done[i] || !grids_[i]) continue;
      std::optional<grid::Pose2> last;
      if (previous[i].placed && previous[i].source == "grid") last = previous[i].in_merged;
      GridAlignment a;
      try {
        a = AlignGridMap(merged, *grids_[i], config_.grid, last);
      } catch (const std::invalid_argument& e) {
        a.why_apart = e.what();
      }
      grid_searches_ += a.whole_map ? 1 : 0;
      if (!a.aligned) {
        grid_placements_[i].why_apart = a.why_apart;
        continue;
      }
      grid_placements_[i] = {true, a.robot_in_merged, "grid", a.support_m2, ""};
      placed.push_back({&*grids_[i], a.robot_in_merged});
      done[i] = true;
      progress = merged_ok = merge_placed();  // the merged grid grew: match the rest against it
      break;
    }
  }
  if (merged_ok) merged_grid_ = std::move(merged);
  if (merged_grid_.width > 0 && grid_pub_) {
    grid_pub_->Publish(msgs::ToOccupancyGridMsg(merged_grid_, config_.map_frame, stamp_s_, 0.0));
  }
}

}  // namespace ddslam::map_merge
