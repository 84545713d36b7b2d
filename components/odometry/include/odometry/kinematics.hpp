#pragma once
// Planar odometry kinematics for the odometry front end: exact integration of constant linear and
// angular velocity over an interval, and differential-drive wheel encoders with counter wrap-around.
#include <cstdint>
#include <optional>

#include "grid/geometry.hpp"

namespace ddslam::odometry {

// The pose after moving for `dt_s` at constant `v_mps` and `w_radps` from `pose` (an arc, or a
// straight line when w is 0): x += v/w (sin(th + w dt) - sin th), y += v/w (cos th - cos(th + w dt)).
grid::Pose2 IntegrateVelocity(const grid::Pose2& pose, double v_mps, double w_radps, double dt_s);

// A differential-drive robot's encoder geometry.
struct DiffDriveConfig {
  double ticks_per_turn = 2000;
  double wheel_radius_m = 0.077;
  double axle_length_m = 0.33;  // distance between the wheels
  int counter_bits = 32;        // encoder counters wrap at 2^bits
};

// Dead reckoning from left/right wheel tick counters.
class WheelOdometry {
 public:
  explicit WheelOdometry(const DiffDriveConfig& config) : config_(config) {}

  // Feeds the counters at one instant; returns the pose (the first call only sets the reference).
  grid::Pose2 Update(int64_t left_ticks, int64_t right_ticks);
  // The same for drivers that report wheel angles (rad, unwrapped) instead of counts.
  grid::Pose2 UpdateAngles(double left_rad, double right_rad);

  // Distance (m) and heading change (rad) of the last interval.
  double last_distance_m() const { return last_distance_m_; }
  double last_turn_rad() const { return last_turn_rad_; }

  // Signed difference of two counter readings, across a wrap-around.
  static int64_t TickDelta(int64_t previous, int64_t current, int counter_bits);

 private:
  // Moves by the wheels' travels: (dl + dr) / 2 along an arc turning (dr - dl) / axle.
  void Advance(double left_m, double right_m);

  DiffDriveConfig config_;
  std::optional<int64_t> left_, right_;
  std::optional<double> left_rad_, right_rad_;
  grid::Pose2 pose_;
  double last_distance_m_ = 0, last_turn_rad_ = 0;
};

}  // namespace ddslam::odometry
