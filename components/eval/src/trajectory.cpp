// Trajectory interpolation and TUM I/O.
#include "eval/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "eval/data_lines.hpp"

namespace ddslam::eval {

std::optional<grid::Pose2> PoseAt(const Trajectory& t, double stamp_s) {
  if (t.empty() || stamp_s < t.front().stamp_s || stamp_s > t.back().stamp_s) return std::nullopt;
  const auto after =
      std::lower_bound(t.begin(), t.end(), stamp_s, [](const StampedPose& p, double s) { return p.stamp_s < s; });
  if (after->stamp_s == stamp_s || after == t.begin()) return after->pose;
  const StampedPose& a = *(after - 1);
  const StampedPose& b = *after;
  const double f = (stamp_s - a.stamp_s) / (b.stamp_s - a.stamp_s);
  return grid::Interpolate(a.pose, b.pose, f);
}

Trajectory Mounted(const Trajectory& trajectory, const grid::Pose2& mount) {
  Trajectory mounted = trajectory;
  for (StampedPose& p : mounted) p.pose = grid::Compose(p.pose, mount);
  return mounted;
}

Trajectory ReadTum(const std::string& path) {
  Trajectory t;
  ForEachDataLine(path, "trajectory", [&](std::istringstream& fields, size_t number) {
    double s, x, y, z, qx, qy, qz, qw;
    if (!(fields >> s >> x >> y >> z >> qx >> qy >> qz >> qw)) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected 'stamp x y z qx qy qz qw'");
    }
    for (double v : {s, x, y, z, qx, qy, qz, qw}) {
      if (!std::isfinite(v)) throw std::runtime_error(path + ":" + std::to_string(number) + ": a field is not finite");
    }
    if (!t.empty() && s <= t.back().stamp_s) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": stamps must increase");
    }
    const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
    t.push_back({s, {x, y, yaw}});
  });
  return t;
}

void WriteTum(const std::string& path, const Trajectory& trajectory) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the trajectory file");
  out << std::setprecision(9) << std::fixed;
  // A TUM file's stamps increase: of poses sharing a stamp (to the nanosecond written), the last one,
  // the state after every update at that instant (odometry and a sighting stamped alike, say).
  const auto nanoseconds = [](double stamp_s) { return std::llround(stamp_s * 1e9); };
  for (size_t i = 0; i < trajectory.size(); ++i) {
    const StampedPose& p = trajectory[i];
    if (i + 1 < trajectory.size() && nanoseconds(trajectory[i + 1].stamp_s) == nanoseconds(p.stamp_s)) continue;
    out << p.stamp_s << ' ' << p.pose.x_m << ' ' << p.pose.y_m << " 0 0 0 " << std::sin(p.pose.yaw_rad / 2) << ' '
        << std::cos(p.pose.yaw_rad / 2) << '\n';
  }
}

}  // namespace ddslam::eval
