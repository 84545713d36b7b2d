// The front end's local submaps (see local_submaps.hpp).
#include "tinyslam/local_submaps.hpp"

#include <cmath>

namespace ddslam::tinyslam {

LocalSubmaps::LocalSubmaps(const MapConfig& map, int scans, double travel_m)
    : map_(map), scans_(scans), travel_m_(travel_m) {
  map_.growable = true;
}

std::unique_ptr<LocalSubmaps::Submap> LocalSubmaps::StartAt(const grid::Pose2& robot_pose) const {
  auto s = std::make_unique<Submap>();
  // Turned to the robot's heading at the submap's first scan: a robot mostly drives along corridors,
  // so their walls fall along the cells (drifted logs, docs/tinyslam.md: ATE 0.091 m mean over four
  // against 0.105 m with submaps along the map's axes).
  s->frame = robot_pose;
  const double size = map_.initial_size_m;
  const int cells = static_cast<int>(std::ceil(size / map_.resolution_m));
  s->grid = std::make_unique<grid::OccupancyGrid>(map_.resolution_m, cells, cells, grid::Point2{-size / 2, -size / 2},
                                                  true, map_.unknown_match_value);
  return s;
}

const grid::OccupancyGrid* LocalSubmaps::MatchGrid(int min_scans) const {
  return current_ && current_->scans >= min_scans ? current_->grid.get() : nullptr;
}

void LocalSubmaps::Insert(const ScanInserter& inserter, const grid::Pose2& robot_pose, const grid::Pose2& mount,
                          const std::vector<BeamEnd>& ends, const std::vector<float>& no_return_angles_rad,
                          float quality) {
  const double step_m = last_pose_ ? std::hypot(robot_pose.x_m - last_pose_->x_m, robot_pose.y_m - last_pose_->y_m) : 0;
  last_pose_ = robot_pose;
  if (!current_) current_ = StartAt(robot_pose);
  if (Full(*current_)) {
    current_ = next_ ? std::move(next_) : StartAt(robot_pose);
    next_.reset();
  }
  if (!next_ && HalfFull(*current_)) next_ = StartAt(robot_pose);
  for (Submap* s : {current_.get(), next_.get()}) {
    if (s == nullptr) continue;
    inserter.Insert(*s->grid, grid::Compose(grid::Between(s->frame, robot_pose), mount), ends, no_return_angles_rad,
                    quality);
    if (s->scans > 0) s->travel_m += step_m;  // a submap's travel starts at its first scan
    ++s->scans;
  }
}

void LocalSubmaps::ApplyCorrection(const grid::Pose2& transform) {
  for (Submap* s : {current_.get(), next_.get()}) {
    if (s != nullptr) s->frame = grid::Compose(transform, s->frame);
  }
  if (last_pose_) last_pose_ = grid::Compose(transform, *last_pose_);
}

size_t LocalSubmaps::MemoryBytes() const {
  size_t bytes = 0;
  for (const Submap* s : {current_.get(), next_.get()}) {
    if (s != nullptr) bytes += s->grid->MemoryBytes();
  }
  return bytes;
}

}  // namespace ddslam::tinyslam
