#pragma once
// A 2D occupancy grid of probabilities that grows as the robot explores (or stays a fixed size).
// Storage per cell: a float probability and a uint16 observation count (0 = unknown), 6 bytes:
// a 4000 x 4000 map takes 96 MB.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/cell_model.hpp"
#include "grid/geometry.hpp"

namespace ddslam::grid {

// Integer cell coordinates; (0, 0) is the bottom-left cell (OccupancyGrid message convention).
struct Cell {
  int x = 0;
  int y = 0;
};

class OccupancyGrid {
 public:
  // `origin` is the world position of the bottom-left corner of cell (0, 0). `unknown_match_value` is
  // what a never-observed cell contributes to InterpolatedMatchValue (its Probability stays 0.5).
  OccupancyGrid(double resolution_m, int width_cells, int height_cells, Point2 origin, bool growable,
                float unknown_match_value = 0.5f);

  // A grid from stored cells (a checkpoint): sizes must match width x height, probabilities be in
  // [0, 1]; throws std::invalid_argument saying what does not.
  static OccupancyGrid FromCells(double resolution_m, int width_cells, int height_cells, Point2 origin, bool growable,
                                 float unknown_match_value, std::vector<float> probabilities,
                                 std::vector<uint16_t> counts);

  double resolution_m() const { return resolution_m_; }
  int width() const { return width_; }
  int height() const { return height_; }
  Point2 origin() const { return origin_; }
  bool growable() const { return growable_; }
  float unknown_match_value() const { return unknown_match_value_; }

  // The cell containing world point `p` (may lie outside the grid).
  Cell CellOf(Point2 p) const;
  Point2 CellCenter(Cell c) const;
  bool Contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }

  // Grows the grid (if growable) so that the square of half-size `margin_m` around `p` is inside.
  // Returns false when the grid is fixed and `p` lies outside.
  bool EnsureContains(Point2 p, double margin_m);

  // 0.5 for a cell never observed and outside the grid.
  float Probability(Cell c) const { return Count(c) == 0 ? 0.5f : probability_[Index(c)]; }
  uint16_t Count(Cell c) const { return Contains(c) ? count_[Index(c)] : 0; }
  // The value the scan matcher scores at cell c: the probability, or unknown_match_value for a cell
  // never observed (and outside the grid).
  float MatchValue(Cell c) const { return Contains(c) ? probability_[Index(c)] : unknown_match_value_; }
  // Bilinear interpolation of MatchValue between cell centres (inline: the matcher's hot path).
  double InterpolatedMatchValue(Point2 p) const {
    const double gx = (p.x_m - origin_.x_m) * inverse_resolution_ - 0.5;
    const double gy = (p.y_m - origin_.y_m) * inverse_resolution_ - 0.5;
    const int x0 = static_cast<int>(std::floor(gx)), y0 = static_cast<int>(std::floor(gy));
    if (x0 < 0 || y0 < 0 || x0 + 1 >= width_ || y0 + 1 >= height_) return InterpolatedMatchValueAtEdge(gx, gy);
    const double fx = gx - x0, fy = gy - y0;
    const float* row = probability_.data() + static_cast<size_t>(y0) * static_cast<size_t>(width_) + x0;
    const float* next = row + width_;
    return (1 - fy) * ((1 - fx) * row[0] + fx * row[1]) + fy * ((1 - fx) * next[0] + fx * next[1]);
  }

  // Applies one observation `value` of quality `quality` to cell `c` (ignored outside the grid).
  void Observe(Cell c, float value, float quality, CellModel model);
  // Merges a summary of `count` observations whose mean is `probability` into cell `c` (ignored
  // outside the grid or for count 0): the count-weighted mean of the two, the counts added
  // (saturating). Exact for the modified cell model, whose cell is the mean of its effective values
  // (paper Eq. 2); for the base model, whose cell is an exponential blend, it is the mean of the blends.
  void Merge(Cell c, float probability, uint16_t count);

  // nav_msgs/OccupancyGrid data: row-major from the bottom-left cell, -1 for never observed cells,
  // otherwise round(100 p).
  std::vector<int8_t> ToOccupancyData() const;

  // The stored cells, row-major from (0, 0) (for checkpoints).
  const std::vector<float>& probability_cells() const { return probability_; }
  const std::vector<uint16_t>& count_cells() const { return count_; }

  static constexpr size_t kBytesPerCell = sizeof(float) + sizeof(uint16_t);
  size_t MemoryBytes() const { return probability_.capacity() * sizeof(float) + count_.capacity() * sizeof(uint16_t); }

 private:
  size_t Index(Cell c) const {
    return static_cast<size_t>(c.y) * static_cast<size_t>(width_) + static_cast<size_t>(c.x);
  }
  void Resize(int add_left, int add_bottom, int new_width, int new_height);
  double InterpolatedMatchValueAtEdge(double gx, double gy) const;

  double resolution_m_;
  double inverse_resolution_;
  int width_;
  int height_;
  Point2 origin_;
  bool growable_;
  float unknown_match_value_;
  std::vector<float> probability_;  // unknown_match_value_ where count_ is 0
  std::vector<uint16_t> count_;
};

}  // namespace ddslam::grid
