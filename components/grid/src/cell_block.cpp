// Compact blocks of observed cells and their merge under a rigid transform (see cell_block.hpp).
#include "grid/cell_block.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ddslam::grid {

CellBlock CropObserved(const OccupancyGrid& grid) {
  int x_min = grid.width(), y_min = grid.height(), x_max = -1, y_max = -1;
  const std::vector<uint16_t>& counts = grid.count_cells();
  for (int y = 0; y < grid.height(); ++y) {
    const size_t row = static_cast<size_t>(y) * static_cast<size_t>(grid.width());
    for (int x = 0; x < grid.width(); ++x) {
      if (counts[row + static_cast<size_t>(x)] == 0) continue;
      x_min = std::min(x_min, x);
      x_max = std::max(x_max, x);
      y_min = std::min(y_min, y);
      y_max = std::max(y_max, y);
    }
  }
  CellBlock block;
  block.resolution_m = grid.resolution_m();
  if (x_max < 0) {
    block.origin = grid.origin();
    return block;
  }
  block.width = x_max - x_min + 1;
  block.height = y_max - y_min + 1;
  block.origin = {grid.origin().x_m + x_min * grid.resolution_m(), grid.origin().y_m + y_min * grid.resolution_m()};
  const size_t cells = static_cast<size_t>(block.width) * static_cast<size_t>(block.height);
  block.probability.resize(cells);
  block.count.resize(cells);
  size_t i = 0;
  for (int y = y_min; y <= y_max; ++y) {
    for (int x = x_min; x <= x_max; ++x, ++i) {
      const uint16_t n = grid.Count({x, y});
      block.count[i] = n;
      block.probability[i] = n == 0 ? uint8_t{0} : static_cast<uint8_t>(std::lround(255.0f * grid.Probability({x, y})));
    }
  }
  return block;
}

void MergeBlock(OccupancyGrid& grid, const Pose2& pose, const CellBlock& block) {
  if (block.empty()) return;
  if (std::abs(block.resolution_m - grid.resolution_m()) > 1e-9 * grid.resolution_m())
    throw std::invalid_argument("MergeBlock: the block's resolution differs from the grid's");
  const double resolution = grid.resolution_m();
  // The block's corners in the grid's frame bound the grid cells it can cover.
  const double w = block.width * resolution, h = block.height * resolution;
  double x_lo = std::numeric_limits<double>::infinity(), y_lo = x_lo, x_hi = -x_lo, y_hi = -x_lo;
  for (const Point2 corner : {Point2{0, 0}, Point2{w, 0}, Point2{0, h}, Point2{w, h}}) {
    const Point2 p = Transform(pose, {block.origin.x_m + corner.x_m, block.origin.y_m + corner.y_m});
    grid.EnsureContains(p, 0.0);
    x_lo = std::min(x_lo, p.x_m);
    y_lo = std::min(y_lo, p.y_m);
    x_hi = std::max(x_hi, p.x_m);
    y_hi = std::max(y_hi, p.y_m);
  }
  const Cell lo = grid.CellOf({x_lo, y_lo}), hi = grid.CellOf({x_hi, y_hi});
  // A grid cell's centre in block cells is affine in the cell's indices: one step in x moves it by
  // (cos, -sin) block cells. Each row walks only the span where it lies inside the block.
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const auto to_block = [&](const Point2& p) {
    const double dx = p.x_m - pose.x_m, dy = p.y_m - pose.y_m;
    return Point2{(c * dx + s * dy - block.origin.x_m) / resolution,
                  (-s * dx + c * dy - block.origin.y_m) / resolution};
  };
  // The t in [lo, hi] for which 0 <= start + t * slope < size.
  const auto inside = [](double start, double slope, int size, double& t_lo, double& t_hi) {
    if (std::abs(slope) < 1e-12) {
      if (start < 0 || start >= size) t_hi = -1;
      return;
    }
    const double a = -start / slope, b = (size - start) / slope;
    t_lo = std::max(t_lo, std::min(a, b));
    t_hi = std::min(t_hi, std::max(a, b));
  };
  const int x_first = std::max(lo.x, 0), x_last = std::min(hi.x, grid.width() - 1);
  for (int y = std::max(lo.y, 0); y <= std::min(hi.y, grid.height() - 1); ++y) {
    const Point2 b0 = to_block(grid.CellCenter({x_first, y}));
    double t_lo = 0, t_hi = x_last - x_first;
    inside(b0.x_m, c, block.width, t_lo, t_hi);
    inside(b0.y_m, -s, block.height, t_lo, t_hi);
    if (t_lo > t_hi) continue;
    // One cell of slack each side; the exact test is per cell.
    const int t_begin = std::max(0, static_cast<int>(std::floor(t_lo)) - 1);
    const int t_end = std::min(x_last - x_first, static_cast<int>(std::ceil(t_hi)) + 1);
    for (int t = t_begin; t <= t_end; ++t) {
      const int bx = static_cast<int>(std::floor(b0.x_m + t * c)), by = static_cast<int>(std::floor(b0.y_m - t * s));
      if (bx < 0 || by < 0 || bx >= block.width || by >= block.height) continue;
      const size_t i = static_cast<size_t>(by) * static_cast<size_t>(block.width) + static_cast<size_t>(bx);
      if (block.count[i] == 0) continue;
      grid.Merge({x_first + t, y}, static_cast<float>(block.probability[i]) / 255.0f, block.count[i]);
    }
  }
}

}  // namespace ddslam::grid
