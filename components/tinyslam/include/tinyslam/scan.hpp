#pragma once
// The plain scan input of the tinySLAM core: the project's one laser scan type (grid/laser_scan.hpp).
#include <string>
#include <vector>

#include "grid/laser_scan.hpp"

namespace ddslam::tinyslam {

using Scan = grid::LaserScan;
using grid::BeamEnd;
using grid::UsableReturns;

// Empty when the scan can be used (its geometry is consistent and some beam has a usable range);
// otherwise why not.
std::string CheckScan(const Scan& scan);

}  // namespace ddslam::tinyslam
