// Odometry interpolation at scan stamps (see odometry_buffer.hpp).
#include "tinyslam/odometry_buffer.hpp"

#include <algorithm>

namespace ddslam::tinyslam {

bool OdometryBuffer::Add(double stamp_s, const grid::Pose2& pose) {
  if (!poses_.empty() && stamp_s <= poses_.back().stamp_s) return false;
  poses_.push_back({stamp_s, pose});
  if (poses_.size() > capacity_) poses_.pop_front();
  return true;
}

void OdometryBuffer::DropBefore(double stamp_s) {
  while (poses_.size() >= 2 && poses_[1].stamp_s <= stamp_s) poses_.pop_front();
}

std::optional<grid::Pose2> OdometryBuffer::At(double stamp_s) const {
  if (poses_.empty() || stamp_s < poses_.front().stamp_s || stamp_s > poses_.back().stamp_s) return std::nullopt;
  const auto after =
      std::lower_bound(poses_.begin(), poses_.end(), stamp_s, [](const Stamped& s, double t) { return s.stamp_s < t; });
  if (after->stamp_s == stamp_s || after == poses_.begin()) return after->pose;
  const Stamped& a = *(after - 1);
  const Stamped& b = *after;
  const double f = (stamp_s - a.stamp_s) / (b.stamp_s - a.stamp_s);
  return grid::Interpolate(a.pose, b.pose, f);
}

}  // namespace ddslam::tinyslam
