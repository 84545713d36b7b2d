// The growable probability grid (see occupancy_grid.hpp).
#include "grid/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ddslam::grid {

OccupancyGrid::OccupancyGrid(double resolution_m, int width_cells, int height_cells, Point2 origin, bool growable,
                             float unknown_match_value)
    : resolution_m_(resolution_m),
      inverse_resolution_(1.0 / resolution_m),
      width_(width_cells),
      height_(height_cells),
      origin_(origin),
      growable_(growable),
      unknown_match_value_(unknown_match_value) {
  if (!(resolution_m > 0.0) || width_cells <= 0 || height_cells <= 0) {
    throw std::invalid_argument("occupancy grid needs a positive resolution and size");
  }
  probability_.assign(static_cast<size_t>(width_) * static_cast<size_t>(height_), unknown_match_value_);
  count_.assign(probability_.size(), 0);
}

OccupancyGrid OccupancyGrid::FromCells(double resolution_m, int width_cells, int height_cells, Point2 origin,
                                       bool growable, float unknown_match_value, std::vector<float> probabilities,
                                       std::vector<uint16_t> counts) {
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m) || width_cells <= 0 || height_cells <= 0 ||
      !std::isfinite(origin.x_m) || !std::isfinite(origin.y_m)) {
    throw std::invalid_argument("stored grid: bad resolution, size or origin");
  }
  const size_t cells = static_cast<size_t>(width_cells) * static_cast<size_t>(height_cells);
  if (probabilities.size() != cells || counts.size() != cells) {
    throw std::invalid_argument("stored grid: " + std::to_string(probabilities.size()) + " probabilities and " +
                                std::to_string(counts.size()) + " counts for " + std::to_string(width_cells) + " x " +
                                std::to_string(height_cells) + " cells");
  }
  for (float p : probabilities) {
    if (!(p >= 0.0f && p <= 1.0f)) throw std::invalid_argument("stored grid: a cell probability outside [0, 1]");
  }
  OccupancyGrid grid(resolution_m, 1, 1, origin, growable, unknown_match_value);
  grid.width_ = width_cells;
  grid.height_ = height_cells;
  grid.probability_ = std::move(probabilities);
  grid.count_ = std::move(counts);
  return grid;
}

Cell OccupancyGrid::CellOf(Point2 p) const {
  return {static_cast<int>(std::floor((p.x_m - origin_.x_m) / resolution_m_)),
          static_cast<int>(std::floor((p.y_m - origin_.y_m) / resolution_m_))};
}

Point2 OccupancyGrid::CellCenter(Cell c) const {
  return {origin_.x_m + (c.x + 0.5) * resolution_m_, origin_.y_m + (c.y + 0.5) * resolution_m_};
}

bool OccupancyGrid::EnsureContains(Point2 p, double margin_m) {
  const Cell lo = CellOf({p.x_m - margin_m, p.y_m - margin_m});
  const Cell hi = CellOf({p.x_m + margin_m, p.y_m + margin_m});
  if (Contains(lo) && Contains(hi)) return true;
  if (!growable_) return false;
  // Grow by at least half the current size on each side that needs it, so growth is amortized.
  const int grow_x = std::max(width_ / 2, 16), grow_y = std::max(height_ / 2, 16);
  const int add_left = lo.x < 0 ? std::max(-lo.x, grow_x) : 0;
  const int add_bottom = lo.y < 0 ? std::max(-lo.y, grow_y) : 0;
  const int add_right = hi.x >= width_ ? std::max(hi.x - width_ + 1, grow_x) : 0;
  const int add_top = hi.y >= height_ ? std::max(hi.y - height_ + 1, grow_y) : 0;
  Resize(add_left, add_bottom, width_ + add_left + add_right, height_ + add_bottom + add_top);
  return true;
}

void OccupancyGrid::Resize(int add_left, int add_bottom, int new_width, int new_height) {
  std::vector<float> probability(static_cast<size_t>(new_width) * static_cast<size_t>(new_height),
                                 unknown_match_value_);
  std::vector<uint16_t> count(probability.size(), 0);
  for (int y = 0; y < height_; ++y) {
    const size_t from = static_cast<size_t>(y) * static_cast<size_t>(width_);
    const size_t to =
        static_cast<size_t>(y + add_bottom) * static_cast<size_t>(new_width) + static_cast<size_t>(add_left);
    std::copy_n(probability_.begin() + static_cast<long>(from), width_, probability.begin() + static_cast<long>(to));
    std::copy_n(count_.begin() + static_cast<long>(from), width_, count.begin() + static_cast<long>(to));
  }
  probability_.swap(probability);
  count_.swap(count);
  origin_.x_m -= add_left * resolution_m_;
  origin_.y_m -= add_bottom * resolution_m_;
  width_ = new_width;
  height_ = new_height;
}

double OccupancyGrid::InterpolatedMatchValueAtEdge(double gx, double gy) const {
  const int x0 = static_cast<int>(std::floor(gx)), y0 = static_cast<int>(std::floor(gy));
  const double fx = gx - x0, fy = gy - y0;
  return (1 - fy) * ((1 - fx) * MatchValue({x0, y0}) + fx * MatchValue({x0 + 1, y0})) +
         fy * ((1 - fx) * MatchValue({x0, y0 + 1}) + fx * MatchValue({x0 + 1, y0 + 1}));
}

void OccupancyGrid::Observe(Cell c, float value, float quality, CellModel model) {
  if (!Contains(c)) return;
  const size_t i = Index(c);
  if (model == CellModel::kBase) {
    const float prior = count_[i] == 0 ? 0.5f : probability_[i];  // an unknown cell starts at 0.5
    probability_[i] = UpdateBaseCell(prior, value, quality);
    if (count_[i] < UINT16_MAX) ++count_[i];
  } else {
    probability_[i] = UpdateModifiedCell(probability_[i], count_[i], value, quality);
  }
}

void OccupancyGrid::Merge(Cell c, float probability, uint16_t count) {
  if (!Contains(c) || count == 0) return;
  const size_t i = Index(c);
  const uint32_t n = count_[i];
  if (n == 0) {
    probability_[i] = probability;
    count_[i] = count;
    return;
  }
  const float own = static_cast<float>(n), added = static_cast<float>(count);
  probability_[i] = (probability_[i] * own + probability * added) / (own + added);
  count_[i] = static_cast<uint16_t>(std::min<uint32_t>(n + count, UINT16_MAX));
}

std::vector<int8_t> OccupancyGrid::ToOccupancyData() const {
  std::vector<int8_t> data(probability_.size());
  for (size_t i = 0; i < data.size(); ++i) {
    data[i] = count_[i] == 0 ? int8_t{-1} : static_cast<int8_t>(std::lround(100.0f * probability_[i]));
  }
  return data;
}

}  // namespace ddslam::grid
