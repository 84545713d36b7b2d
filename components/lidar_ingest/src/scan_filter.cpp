// The lidar_ingest scan filter (see scan_filter.hpp).
#include "lidar_ingest/scan_filter.hpp"

#include <cmath>

namespace ddslam::lidar_ingest {

PlanarScan FilterScan(const PlanarScan& scan, const ScanFilterConfig& config) {
  const float inf = std::numeric_limits<float>::infinity();
  PlanarScan out;
  out.stamp_s = scan.stamp_s;
  out.mount = scan.mount;
  out.range_min_m = scan.range_min_m;
  out.range_max_m =
      config.clip_max_range_m > 0 ? std::min(scan.range_max_m, config.clip_max_range_m) : scan.range_max_m;
  const size_t step = static_cast<size_t>(std::max(1, config.downsample));
  out.angle_increment_rad = scan.angle_increment_rad * static_cast<double>(step);
  bool first = true;
  for (size_t i = 0; i < scan.ranges_m.size(); i += step) {
    const double angle = scan.angle_min_rad + scan.angle_increment_rad * static_cast<double>(i);
    if (angle < config.crop_angle_min_rad || angle > config.crop_angle_max_rad) continue;
    if (first) {
      out.angle_min_rad = angle;
      first = false;
    }
    float r = scan.ranges_m[i];
    if (!std::isnan(r)) {
      if (r < out.range_min_m)
        r = -inf;
      else if (r > out.range_max_m)
        r = inf;
    }
    out.ranges_m.push_back(r);
    if (!scan.intensities.empty()) out.intensities.push_back(scan.intensities[i]);
  }
  return out;
}

}  // namespace ddslam::lidar_ingest
