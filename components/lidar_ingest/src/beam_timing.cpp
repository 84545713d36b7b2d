// A driver's beam timing rewritten into the ROS convention (see beam_timing.hpp).
#include "lidar_ingest/beam_timing.hpp"

#include <algorithm>
#include <cmath>

namespace ddslam::lidar_ingest {

grid::LaserScan RetimeScan(const grid::LaserScan& scan, const BeamTimingConfig& config) {
  const size_t beams = scan.ranges_m.size();
  if (!config.Rewrites() || beams < 2) return scan;
  grid::LaserScan out = scan;
  const double last_index = static_cast<double>(beams - 1);
  out.time_increment_s = config.sweep_s > 0 ? config.sweep_s / last_index : std::abs(scan.time_increment_s);
  if (config.stamped_at_last_beam) out.stamp_s = scan.stamp_s - out.time_increment_s * last_index;
  if (config.reverse_chronological) {
    std::reverse(out.ranges_m.begin(), out.ranges_m.end());
    std::reverse(out.intensities.begin(), out.intensities.end());
    // Each range keeps its direction: the new first beam is the old last one.
    out.angle_min_rad = scan.angle_min_rad + scan.angle_increment_rad * last_index;
    out.angle_increment_rad = -scan.angle_increment_rad;
  }
  return out;
}

BeamTimingConfig Lds01Ros2DriverTiming() {
  BeamTimingConfig timing;
  timing.sweep_s = 0.2 * 359.0 / 360.0;
  timing.reverse_chronological = true;
  timing.stamped_at_last_beam = true;
  return timing;
}

bool DeclaredAsTheLds01Ros2Driver(const grid::LaserScan& scan, double scan_time_s) {
  constexpr double kOneDegreeRad = M_PI / 180.0;
  return scan.ranges_m.size() == 360 && std::abs(scan.angle_min_rad) < 1e-3 &&
         std::abs(scan.angle_increment_rad - kOneDegreeRad) < 1e-5 && std::abs(scan.range_max_m - 3.5) < 1e-3 &&
         scan_time_s == 0.0 && scan.time_increment_s > 0.0 && scan.time_increment_s < 1e-4;
}

BeamTimingConfig EffectiveTiming(const BeamTimingConfig& config, const grid::LaserScan& scan, double scan_time_s) {
  switch (config.driver) {
    case BeamTimingDriver::kLds01Ros2: return Lds01Ros2DriverTiming();
    case BeamTimingDriver::kAuto:
      return DeclaredAsTheLds01Ros2Driver(scan, scan_time_s) ? Lds01Ros2DriverTiming() : config;
    case BeamTimingDriver::kDeclared: break;
  }
  return config;
}

}  // namespace ddslam::lidar_ingest
