#pragma once
// What lidar_ingest does to each scan: REP 117 special values, optional angular crop, downsampling
// and range clipping. Plain types, no DDS.
#include <limits>
#include <vector>

#include "grid/laser_scan.hpp"

namespace ddslam::lidar_ingest {

// The filter works on the project's one scan type.
using PlanarScan = grid::LaserScan;

// Parameters of the filter (lidar_ingest's keys). The crop's defaults, just beyond +-pi, keep every
// beam of any layout (directions are wrapped to (-pi, pi]).
struct ScanFilterConfig {
  double crop_angle_min_rad = -3.15;
  double crop_angle_max_rad = 3.15;
  int downsample = 1;           // keep every n-th beam
  double clip_max_range_m = 0;  // > 0: returns beyond this become +Inf and range_max is lowered
};

// REP 117: below range_min -> -Inf, above range_max -> +Inf, NaN stays NaN; then crop, downsample,
// clip. Returns an empty scan (no ranges) when the crop leaves nothing.
PlanarScan FilterScan(const PlanarScan& scan, const ScanFilterConfig& config);

}  // namespace ddslam::lidar_ingest
