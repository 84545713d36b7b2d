#pragma once
// Where a laser sits on the robot's base, from the base's odometry and the laser's own motion (a SLAM
// trajectory of the same run): hand-eye calibration in SE(2), as in Censi, Franchi, Marchionni and
// Oriolo, "Simultaneous calibration of odometry and sensor parameters for mobile robots" (IEEE T-RO
// 2013), with their wheel parameters reduced to one odometry scale. A log that does not record its
// laser's mount (CARMEN: the poses are taken as the laser's) can be given one this way.
//
// For a step o = (t_o, theta_o) of the base between two instants and the laser's step l = (t_l,
// theta_l) between the same instants, a laser at M = (m, phi) on the base moves as l = M^-1 o M:
//   R(phi) t_l = t_o + (R(theta_o) - I) m.
// An odometry that reports s times the distance driven has t_o = s t_base, so
//   s R(phi) t_l - (R(theta_o) - I) s m = t_o                                                  (1)
// which is linear in x = (s cos phi, s sin phi, s m_x, s m_y): two rows per step, solved by least
// squares, iteratively reweighted with Huber's weight (k = 1.345 sigma, sigma = 1.4826 x the median
// absolute residual) so that wheel slip and a bad match do not pull it. Only turns see m (the
// (R(theta_o) - I) term): a robot that only drives straight does not constrain it.
#include <cstddef>
#include <vector>

#include "grid/geometry.hpp"

namespace ddslam::eval {

// One step: the base's odometry and the laser's motion between the same two instants, each in its
// own frame at the first instant.
struct MountStep {
  grid::Pose2 odometry;
  grid::Pose2 laser;
};

struct MountCalibration {
  grid::Pose2 mount;                                       // the laser on the base: x_m, y_m, yaw_rad
  double odometry_scale = 1;                               // s of Eq. (1): the odometry's distance per distance driven
  double sigma_x_m = 0, sigma_y_m = 0, sigma_yaw_rad = 0;  // 1-sigma, from the least squares
  double residual_rms_m = 0;                               // of Eq. (1), over the steps at full weight
  size_t steps = 0;
  size_t downweighted_steps = 0;  // with a row beyond Huber's k at the end
  double turned_rad = 0;          // sum of |theta_o|: how much the data can say about m
};

// Throws std::invalid_argument when fewer than 3 steps are given or a value is not finite, and
// std::runtime_error when the motion does not constrain the mount (no turns, or no travel).
MountCalibration EstimateLaserMount(const std::vector<MountStep>& steps);

}  // namespace ddslam::eval
