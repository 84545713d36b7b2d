#pragma once
// The plain inputs of the tinySLAM core: a laser scan in its sensor frame and an odometry pose.
#include <string>
#include <vector>

#include "grid/geometry.hpp"

namespace ddslam::tinyslam {

// One laser scan (REP 117 ranges: +Inf no return, -Inf too close, NaN invalid).
struct Scan {
  double stamp_s = 0.0;
  double angle_min_rad = 0.0;
  double angle_max_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  std::vector<float> ranges_m;
  // Pose of the laser in the robot (base_link) frame.
  grid::Pose2 mount;
};

// Empty when the scan can be used; otherwise why not.
std::string CheckScan(const Scan& scan);

// A beam end point in the laser frame, for each usable beam.
struct BeamEnd {
  grid::Point2 point;  // laser frame
  double range_m;
  double angle_rad;
};

// The usable returns of a scan (finite, inside [range_min, range_max]).
std::vector<BeamEnd> UsableReturns(const Scan& scan);

}  // namespace ddslam::tinyslam
