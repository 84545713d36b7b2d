// Odometry kinematics (see kinematics.hpp).
#include "odometry/kinematics.hpp"

#include <cmath>

namespace ddslam::odometry {

grid::Pose2 IntegrateVelocity(const grid::Pose2& pose, double v_mps, double w_radps, double dt_s) {
  const double th = pose.yaw_rad;
  if (std::abs(w_radps * dt_s) < 1e-12) {
    return {pose.x_m + v_mps * dt_s * std::cos(th), pose.y_m + v_mps * dt_s * std::sin(th), th};
  }
  const double r = v_mps / w_radps, th1 = th + w_radps * dt_s;
  return {pose.x_m + r * (std::sin(th1) - std::sin(th)), pose.y_m + r * (std::cos(th) - std::cos(th1)),
          grid::WrapAngle(th1)};
}

int64_t WheelOdometry::TickDelta(int64_t previous, int64_t current, int counter_bits) {
  const uint64_t modulus = counter_bits >= 63 ? 0 : (uint64_t{1} << counter_bits);
  if (modulus == 0) return current - previous;
  const uint64_t raw = (static_cast<uint64_t>(current) - static_cast<uint64_t>(previous)) & (modulus - 1);
  return raw >= modulus / 2 ? static_cast<int64_t>(raw) - static_cast<int64_t>(modulus) : static_cast<int64_t>(raw);
}

void WheelOdometry::Advance(double left_m, double right_m) {
  last_distance_m_ = (left_m + right_m) / 2.0;
  last_turn_rad_ = (right_m - left_m) / config_.axle_length_m;
  pose_ = IntegrateVelocity(pose_, last_distance_m_, last_turn_rad_, 1.0);  // one unit of "time": the interval
}

grid::Pose2 WheelOdometry::Update(int64_t left_ticks, int64_t right_ticks) {
  if (left_ && right_) {
    const double per_tick = 2.0 * M_PI * config_.wheel_radius_m / config_.ticks_per_turn;
    Advance(per_tick * static_cast<double>(TickDelta(*left_, left_ticks, config_.counter_bits)),
            per_tick * static_cast<double>(TickDelta(*right_, right_ticks, config_.counter_bits)));
  }
  left_ = left_ticks;
  right_ = right_ticks;
  return pose_;
}

grid::Pose2 WheelOdometry::UpdateAngles(double left_rad, double right_rad) {
  if (left_rad_ && right_rad_) {
    Advance(config_.wheel_radius_m * (left_rad - *left_rad_), config_.wheel_radius_m * (right_rad - *right_rad_));
  }
  left_rad_ = left_rad;
  right_rad_ = right_rad;
  return pose_;
}

}  // namespace ddslam::odometry
