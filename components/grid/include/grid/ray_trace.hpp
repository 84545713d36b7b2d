#pragma once
// Bresenham's line between two cells, visiting every cell once, from `from` to `to` inclusive.
#include <cstdlib>

#include "grid/occupancy_grid.hpp"

namespace ddslam::grid {

template <typename Visit>
void TraceLine(Cell from, Cell to, Visit&& visit) {
  const int dx = std::abs(to.x - from.x), dy = -std::abs(to.y - from.y);
  const int sx = from.x < to.x ? 1 : -1, sy = from.y < to.y ? 1 : -1;
  int error = dx + dy;
  Cell c = from;
  while (true) {
    visit(c);
    if (c.x == to.x && c.y == to.y) return;
    const int e2 = 2 * error;
    if (e2 >= dy) {
      error += dy;
      c.x += sx;
    }
    if (e2 <= dx) {
      error += dx;
      c.y += sy;
    }
  }
}

}  // namespace ddslam::grid
