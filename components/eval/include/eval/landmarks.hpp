#pragma once
// Landmark maps as CSV (`id,x_m,y_m[,cov_xx,cov_xy,cov_yy]`, a header line allowed) or as MRCLAM's
// Landmark_Groundtruth.dat (`subject x y x_std y_std`, '#' comments), and their accuracy after a
// rigid alignment of the estimate onto the reference (Kabsch): SSE and RMSE over the shared ids, or
// over landmarks paired by position when the estimate's ids are its own.
#include <map>
#include <string>

#include "grid/geometry.hpp"

namespace ddslam::eval {

using LandmarkPositions = std::map<int, grid::Point2>;  // by marker / landmark id

// Reads either format (detected per line: commas or whitespace); throws std::runtime_error("FILE:LINE: ...").
LandmarkPositions ReadLandmarks(const std::string& path);
void WriteLandmarksCsv(const std::string& path, const LandmarkPositions& landmarks);

struct LandmarkResult {
  size_t matched = 0;  // ids in both maps
  size_t only_estimate = 0, only_reference = 0;
  grid::Pose2 alignment;  // applied to the estimate
  double sse_m2 = 0, rmse_m = 0, max_m = 0;
  bool by_position = false;  // paired by position (EvaluateLandmarksByPosition), not by id
};

LandmarkResult EvaluateLandmarks(const LandmarkPositions& estimate, const LandmarkPositions& reference);

// For an estimate that names its landmarks itself (fastslam.association: ml), so that no id is
// shared: the estimate moved by `initial` (the trajectory's ATE alignment, say), each landmark paired
// with the nearest reference landmark when each is the other's nearest and they lie within
// `max_distance_m`, then Kabsch on the pairs, repeated until the pairs stop changing. Unpaired
// landmarks count as only_estimate (spurious) and only_reference (missed). Throws
// std::invalid_argument when fewer than two pair.
LandmarkResult EvaluateLandmarksByPosition(const LandmarkPositions& estimate, const LandmarkPositions& reference,
                                           const grid::Pose2& initial, double max_distance_m = 1.0);

}  // namespace ddslam::eval
