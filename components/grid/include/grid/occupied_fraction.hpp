#pragma once
// The dynamic occupancy estimator of the tinySLAM improvements paper: a beam that ends inside a
// cell shows only that the part of the cell beyond the hit point is occupied. With the obstacle
// surface taken as the normal to the beam through the hit point, the occupied fraction of the cell
// is the area of the cell on the far side of that line.
#include "grid/geometry.hpp"

namespace ddslam::grid {

// Fraction in [0, 1] of the axis-aligned square [min_x, min_x + size] x [min_y, min_y + size]
// lying beyond the line through `hit` normal to the beam direction `beam_yaw_rad`.
double OccupiedFractionBeyondNormal(Point2 square_min, double size_m, Point2 hit, double beam_yaw_rad);

}  // namespace ddslam::grid
