#pragma once
// The odometry front end's state, without DDS: one input stream (the base's own poses, its
// velocities, or its wheel positions) turned into the pose and twist that /odom carries.
#include <optional>
#include <string>

#include "odometry/kinematics.hpp"

namespace ddslam::odometry {

// Which input the estimator integrates.
enum class OdometryInput {
  kPassthrough,  // the upstream pose as it is
  kVelocity,     // linear.x and angular.z held until the next message, integrated exactly (arcs)
  kWheelTicks,   // two wheel positions: encoder counts (with wrap-around) or angles in rad
};

const char* ToString(OdometryInput input);

// One estimate, or why the input sample was dropped.
struct OdometryEstimate {
  std::string problem;  // empty: the estimate below is valid
  double stamp_s = 0;
  grid::Pose2 pose;
  double linear_mps = 0;     // the twist: the input's (passthrough, velocity) or the interval's mean
  double angular_radps = 0;  // (wheel input; 0 for the first sample)
};

// Integrates one input stream; every sample must be stamped after the previous accepted one.
class OdometryEstimator {
 public:
  OdometryEstimator(OdometryInput input, const DiffDriveConfig& wheels, bool positions_in_ticks);

  OdometryInput input() const { return input_; }
  // kPassthrough: the pose as given; kVelocity: the pose integrated from the previous velocities.
  OdometryEstimate AddOdometry(double stamp_s, const grid::Pose2& pose, double linear_mps, double angular_radps);
  // kWheelTicks: the wheel positions at one instant.
  OdometryEstimate AddWheelPositions(double stamp_s, double left, double right);

 private:
  std::string CheckStamp(double stamp_s) const;

  OdometryInput input_;
  bool positions_in_ticks_;
  WheelOdometry wheels_;
  std::optional<double> last_stamp_s_;
  grid::Pose2 integrated_;  // velocity input: the pose so far, from (0, 0, 0)
  double last_linear_mps_ = 0, last_angular_radps_ = 0;
};

}  // namespace ddslam::odometry
