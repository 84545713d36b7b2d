// The odometry front end's state (see odometry_estimator.hpp).
#include "odometry/odometry_estimator.hpp"

#include <cmath>

namespace ddslam::odometry {

const char* ToString(OdometryInput input) {
  switch (input) {
    case OdometryInput::kPassthrough: return "passthrough";
    case OdometryInput::kVelocity: return "velocity";
    case OdometryInput::kWheelTicks: return "wheel_ticks";
  }
  return "?";
}

OdometryEstimator::OdometryEstimator(OdometryInput input, const DiffDriveConfig& wheels, bool positions_in_ticks)
    : input_(input), positions_in_ticks_(positions_in_ticks), wheels_(wheels) {}

std::string OdometryEstimator::CheckStamp(double stamp_s) const {
  if (!std::isfinite(stamp_s)) return "stamp not finite";
  if (last_stamp_s_ && !(stamp_s > *last_stamp_s_)) return "stamp not after the previous one";
  return "";
}

OdometryEstimate OdometryEstimator::AddOdometry(double stamp_s, const grid::Pose2& pose, double linear_mps,
                                                double angular_radps) {
  OdometryEstimate e;
  e.problem = input_ == OdometryInput::kWheelTicks ? "this estimator integrates wheel positions" : CheckStamp(stamp_s);
  if (e.problem.empty() && input_ == OdometryInput::kVelocity &&
      (!std::isfinite(linear_mps) || !std::isfinite(angular_radps))) {
    e.problem = "the twist is not finite";
  }
  if (!e.problem.empty()) return e;
  if (input_ == OdometryInput::kVelocity) {
    // The previous message's velocities held over the interval that ends now.
    if (last_stamp_s_) {
      integrated_ = IntegrateVelocity(integrated_, last_linear_mps_, last_angular_radps_, stamp_s - *last_stamp_s_);
    }
    last_linear_mps_ = linear_mps;
    last_angular_radps_ = angular_radps;
    e.pose = integrated_;
  } else {
    e.pose = pose;
  }
  e.stamp_s = stamp_s;
  e.linear_mps = linear_mps;
  e.angular_radps = angular_radps;
  last_stamp_s_ = stamp_s;
  return e;
}

OdometryEstimate OdometryEstimator::AddWheelPositions(double stamp_s, double left, double right) {
  OdometryEstimate e;
  if (input_ != OdometryInput::kWheelTicks) e.problem = "this estimator does not integrate wheel positions";
  if (e.problem.empty() && (!std::isfinite(left) || !std::isfinite(right)))
    e.problem = "a wheel position is not finite";
  if (e.problem.empty() && positions_in_ticks_ &&
      (std::abs(left) > 9e15 || std::abs(right) > 9e15 || left != std::floor(left) || right != std::floor(right))) {
    e.problem = "wheel positions are not whole tick counts (position_unit: ticks)";
  }
  if (e.problem.empty()) e.problem = CheckStamp(stamp_s);
  if (!e.problem.empty()) return e;
  e.pose = positions_in_ticks_ ? wheels_.Update(static_cast<int64_t>(left), static_cast<int64_t>(right))
                               : wheels_.UpdateAngles(left, right);
  if (last_stamp_s_) {  // the mean velocities over the interval that ends here
    const double dt_s = stamp_s - *last_stamp_s_;
    e.linear_mps = wheels_.last_distance_m() / dt_s;
    e.angular_radps = wheels_.last_turn_rad() / dt_s;
  }
  e.stamp_s = stamp_s;
  last_stamp_s_ = stamp_s;
  return e;
}

}  // namespace ddslam::odometry
