// Landmark keys by cell (see landmark_keys.hpp).
#include "fastslam/landmark_keys.hpp"

#include <algorithm>
#include <cmath>

namespace ddslam::fastslam {
namespace {

constexpr int64_t kCells = int64_t{1} << LandmarkKeys::kAxisBits;

// The cell index along one axis of a coordinate, clamped to the grid.
uint32_t AxisCell(double coordinate_m, double cell_m) {
  const double index = std::floor(coordinate_m / cell_m) + static_cast<double>(kCells / 2);
  if (!(index >= 0)) return 0;  // also NaN
  return static_cast<uint32_t>(std::min(index, static_cast<double>(kCells - 1)));
}

// Interleaves the bits of column (even positions) and row (odd positions).
uint32_t Morton(uint32_t column, uint32_t row) {
  uint32_t code = 0;
  for (int bit = 0; bit < LandmarkKeys::kAxisBits; ++bit) {
    code |= ((column >> bit) & 1u) << (2 * bit);
    code |= ((row >> bit) & 1u) << (2 * bit + 1);
  }
  return code;
}

}  // namespace

KeyCell LandmarkKeys::CellOf(const Eigen::Vector2d& point_m) const {
  return {AxisCell(point_m.x(), cell_m_), AxisCell(point_m.y(), cell_m_)};
}

uint32_t LandmarkKeys::First(const KeyCell& cell) { return Morton(cell.column, cell.row) << kSlotBits; }

std::vector<KeyCell> LandmarkKeys::CellsNear(const Eigen::Vector2d& centre_m, double radius_m) const {
  const KeyCell low = CellOf(centre_m - Eigen::Vector2d(radius_m, radius_m));
  const KeyCell high = CellOf(centre_m + Eigen::Vector2d(radius_m, radius_m));
  std::vector<KeyCell> cells;
  cells.reserve(static_cast<size_t>(high.column - low.column + 1) * (high.row - low.row + 1));
  for (uint32_t row = low.row; row <= high.row; ++row) {
    for (uint32_t column = low.column; column <= high.column; ++column) cells.push_back({column, row});
  }
  return cells;
}

std::optional<uint32_t> LandmarkKeys::FreeKey(const LandmarkMap& map, const Eigen::Vector2d& point_m) const {
  const uint32_t first = First(CellOf(point_m));
  uint32_t next = first;  // keys come in increasing order: the first gap is the lowest free slot
  bool found = false;
  map.ForEachInBlock(first, kSlotBits / 2, [&](uint32_t key, const LandmarkEstimate&) {
    if (!found && key == next)
      ++next;
    else
      found = true;
  });
  if (next > first + (1u << kSlotBits) - 1) return std::nullopt;
  return next;
}

}  // namespace ddslam::fastslam
