#pragma once
// A rectangle of an occupancy grid's observed cells, kept compactly (3 bytes a cell), to be merged
// into another grid of the same resolution under a rigid transform: how loop closure rebuilds the
// map from its frozen submaps at their optimised poses (Cartographer's way) instead of re-inserting
// every scan.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/geometry.hpp"
#include "grid/occupancy_grid.hpp"

namespace ddslam::grid {

// Observed cells of a grid, cropped to their bounding box, in the grid's own frame.
struct CellBlock {
  double resolution_m = 0.1;
  Point2 origin;  // the bottom-left corner of the block's cell (0, 0), in its frame
  int width = 0;
  int height = 0;
  std::vector<uint8_t> probability;  // round(255 p), row-major from (0, 0)
  std::vector<uint16_t> count;       // observations; 0: never observed (its probability unused)

  bool empty() const { return width == 0 || height == 0; }
  size_t MemoryBytes() const { return probability.capacity() + count.capacity() * sizeof(uint16_t); }
};

// The smallest block holding every observed cell of `grid` (empty when there is none).
CellBlock CropObserved(const OccupancyGrid& grid);

// Merges `block`, whose frame is at `pose` in `grid`'s frame, into `grid` (grown to hold it when
// growable; cells beyond a fixed grid are dropped). Every cell of `grid` whose centre falls on an
// observed cell of the block (nearest-cell resampling) takes the count-weighted mean of the two
// (OccupancyGrid::Merge). Throws std::invalid_argument when the resolutions differ.
void MergeBlock(OccupancyGrid& grid, const Pose2& pose, const CellBlock& block);

}  // namespace ddslam::grid
