#pragma once
// A small world drawn in ASCII ('#' occupied, anything else free; the first row is the top) and an
// exact laser simulator over it, for matcher and SLAM tests with known answers.
#include <string>
#include <vector>

#include "tinyslam/scan.hpp"

namespace ddslam::tinyslam::testing {

class SyntheticWorld {
 public:
  SyntheticWorld(std::vector<std::string> rows, double cell_m);

  // A scan from the laser at `laser_pose` (world frame): `beams` over `fov_rad` centred ahead.
  Scan ScanFrom(const grid::Pose2& laser_pose, int beams, double fov_rad, double max_range_m) const;

  bool Occupied(int col, int row_from_bottom) const;
  double cell_m() const { return cell_m_; }
  double width_m() const { return static_cast<double>(cols_) * cell_m_; }
  double height_m() const { return static_cast<double>(rows_.size()) * cell_m_; }

 private:
  double CastRay(grid::Point2 origin, double yaw, double max_range_m) const;

  std::vector<std::string> rows_;
  int cols_;
  double cell_m_;
};

// An 8 m x 6 m room with an L-shaped inner wall and two pillars: no symmetry a matcher could fall into.
SyntheticWorld Room();

}  // namespace ddslam::tinyslam::testing
