#pragma once
// Landmark maps as CSV (`id,x_m,y_m[,cov_xx,cov_xy,cov_yy]`, a header line allowed) or as MRCLAM's
// Landmark_Groundtruth.dat (`subject x y x_std y_std`, '#' comments), and their accuracy after a
// rigid alignment of the estimate onto the reference (Kabsch): SSE and RMSE over the shared ids.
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
};

LandmarkResult EvaluateLandmarks(const LandmarkPositions& estimate, const LandmarkPositions& reference);

}  // namespace ddslam::eval
