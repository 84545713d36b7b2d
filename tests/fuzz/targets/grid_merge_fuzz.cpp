// Fuzz target: two robots' occupancy grids as map_merge receives them (any sizes, resolutions,
// origins and cell values a peer can send) through AlignGridMap, with and without a last
// alignment, and MergeGrids. The input: per grid its width and height (1..64 cells), a resolution
// selector, an origin (two signed bytes, in cells) and its cells (int8 each, any value, 0 when the
// input ran out); then a selector of the last alignment. A refusal must say why; an alignment must
// be finite; a merged grid must be its width x height with values only from its inputs.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "fuzz_support.hpp"
#include "map_merge/grid_merge.hpp"

namespace {

uint8_t Next(const uint8_t*& data, size_t& size) {
  if (size == 0) return 0;
  const uint8_t b = *data++;
  --size;
  return b;
}

ddslam::grid::OccupancyMap TakeGrid(const uint8_t*& data, size_t& size) {
  ddslam::grid::OccupancyMap map;
  map.width = 1 + Next(data, size) % 64;
  map.height = 1 + Next(data, size) % 64;
  static const double kResolutions[] = {0.05, 0.1, 0.025, 0.2, 1e-3, 2.0};
  map.resolution_m = kResolutions[Next(data, size) % 6];
  map.origin.x_m = static_cast<int8_t>(Next(data, size)) * map.resolution_m;
  map.origin.y_m = static_cast<int8_t>(Next(data, size)) * map.resolution_m;
  map.data.resize(static_cast<size_t>(map.width) * static_cast<size_t>(map.height));
  for (int8_t& v : map.data) v = static_cast<int8_t>(Next(data, size));
  return map;
}

void Check(bool holds) {
  if (!holds) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ddslam::map_merge;
  const ddslam::grid::OccupancyMap a = TakeGrid(data, size);
  const ddslam::grid::OccupancyMap b = TakeGrid(data, size);
  const uint8_t last = Next(data, size);
  GridAlignmentOptions options;
  options.min_wall_points = 1;  // reach the search and the check with small grids
  options.min_overlap_m2 = 0;
  options.peaks = 4;
  std::optional<ddslam::grid::Pose2> prior;
  if (last % 2 == 1) prior = ddslam::grid::Pose2{0.1 * (last % 7), -0.1 * (last % 5), 0.3 * (last % 11)};
  try {
    const GridAlignment found = AlignGridMap(a, b, options, prior);
    Check(found.aligned || !found.why_apart.empty());
    Check(std::isfinite(found.robot_in_merged.x_m) && std::isfinite(found.robot_in_merged.y_m) &&
          std::isfinite(found.robot_in_merged.yaw_rad));
    Check(found.overlap == found.agree + found.conflict && found.agree >= 0 && found.conflict >= 0);
    const ddslam::grid::OccupancyMap merged = MergeGrids({{&a, {}}, {&b, found.robot_in_merged}}, a.resolution_m);
    Check(merged.width > 0 && merged.height > 0 &&
          merged.data.size() == static_cast<size_t>(merged.width) * static_cast<size_t>(merged.height));
    for (int8_t v : merged.data) {
      bool from_inputs = v == -1;
      for (const auto* g : {&a, &b}) from_inputs = from_inputs || std::memchr(g->data.data(), v, g->data.size());
      Check(from_inputs);
    }
  } catch (const std::invalid_argument& e) {
    Check(std::strlen(e.what()) > 0);  // a refusal says why
    ddslam::fuzz::Rejected(e);
  }
  return 0;
}
