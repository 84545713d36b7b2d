#pragma once
// What lidar_ingest does to each scan: REP 117 special values, optional angular crop, downsampling
// and range clipping. Plain types, no DDS.
#include <limits>
#include <vector>

namespace ddslam::lidar_ingest {

// A planar scan as the LaserScan message carries it.
struct PlanarScan {
  double angle_min_rad = 0;
  double angle_increment_rad = 0;
  double range_min_m = 0;
  double range_max_m = 0;
  std::vector<float> ranges_m;
  std::vector<float> intensities;  // empty or one per range

  double angle_max_rad() const {
    return angle_min_rad + angle_increment_rad * static_cast<double>(ranges_m.size() - 1);
  }
};

// Parameters of the filter (config/lidar_ingest.yaml).
struct ScanFilterConfig {
  double crop_angle_min_rad = -std::numeric_limits<double>::infinity();
  double crop_angle_max_rad = std::numeric_limits<double>::infinity();
  int downsample = 1;           // keep every n-th beam
  double clip_max_range_m = 0;  // > 0: returns beyond this become +Inf and range_max is lowered
};

// REP 117: below range_min -> -Inf, above range_max -> +Inf, NaN stays NaN; then crop, downsample,
// clip. Returns an empty scan (no ranges) when the crop leaves nothing.
PlanarScan FilterScan(const PlanarScan& scan, const ScanFilterConfig& config);

}  // namespace ddslam::lidar_ingest
