#pragma once
// Rigid 2D alignment (Kabsch / Umeyama without scale): the rotation and translation that move the
// points `from` onto the points `to` with the least sum of squared distances.
#include <vector>

#include "grid/geometry.hpp"

namespace ddslam::eval {

// to_i ~ Transform(result, from_i). Needs at least two distinct points (throws std::invalid_argument).
grid::Pose2 AlignPoints(const std::vector<grid::Point2>& from, const std::vector<grid::Point2>& to);

}  // namespace ddslam::eval
