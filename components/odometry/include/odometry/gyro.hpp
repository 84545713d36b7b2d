#pragma once
// A yaw gyro's samples (sensor_msgs/Imu angular_velocity.z, or the IMU's own orientation) turned into
// heading changes between any two instants, its bias estimated while the robot stands still.
//   angle(t) = integral of the raw rate (trapezoids between samples), or the unwrapped yaw;
//   turn(t0, t1) = angle(t1) - angle(t0) - bias * (t1 - t0);
//   bias = sum over still spans of angle change / sum of their durations, older spans weighing
//          exp(-age / bias_time_constant_s) (the bias drifts).
// The odometry process fuses it with the wheels (heading_fusion.hpp); tinyslam predicts with it when
// there are no wheels.
#include <deque>
#include <optional>
#include <string>

#include "grid/geometry.hpp"
#include "keys/key_set.hpp"

namespace ddslam::odometry {

// How the gyro is read and its bias learned (the `imu:` keys of the odometry process and tinyslam).
struct GyroConfig {
  // A sample more than this after the previous one leaves the turn over the gap unknown.
  double max_gap_s = 0.1;
  // Samples are kept at most this long (live); a consumer drops what it no longer needs (DropBefore),
  // so a lossless replay whose gyro runs far ahead of the wheels keeps what they will ask for.
  double history_s = 60.0;
  // The bias is used once the still spans add up to this.
  double still_min_s = 0.5;
  // Still spans this much older weigh e^-1 as much in the bias.
  double bias_time_constant_s = 120.0;
};

// A step that turned step.yaw_rad, turned `turn_rad` instead (the gyro's): the same chord length,
// bent by half the difference, (x, y) rotated by (turn - step.yaw) / 2 (heading_fusion.hpp, Eq. G1;
// tinyslam's Eq. 5g).
grid::Pose2 TurnedStep(const grid::Pose2& step, double turn_rad);

// The keys of GyroConfig, declared once for every process that reads a gyro.
const keys::KeySet<GyroConfig>& GyroKeys();

// Integrates one gyro stream; stamps must increase.
class GyroIntegrator {
 public:
  explicit GyroIntegrator(const GyroConfig& config = {}) : config_(config) {}

  // A rate sample (rad/s, z up); "" or why it was refused (not finite, not after the previous one).
  std::string AddRate(double stamp_s, double rate_radps);
  // An orientation sample instead (the IMU's own yaw, rad): its unwrapped change is the turn.
  std::string AddYaw(double stamp_s, double yaw_rad);

  // The bias-corrected turn from from_s to to_s; nullopt where the samples do not cover it (before
  // the first, older than history_s, across a gap, or more than max_gap_s after the newest).
  std::optional<double> TurnBetween(double from_s, double to_s) const;
  // The robot stood still from from_s to to_s: what the gyro turned over it is bias.
  void Still(double from_s, double to_s);
  // Nothing before `stamp_s` will be asked for again: older samples go (one at or before it stays).
  void DropBefore(double stamp_s);

  double bias_radps() const { return bias_known() ? still_angle_rad_ / still_time_s_ : 0.0; }
  bool bias_known() const { return still_time_s_ >= config_.still_min_s; }
  std::optional<double> newest_stamp_s() const;

 private:
  struct Sample {
    double stamp_s;
    double rate_radps;  // the raw rate (an orientation stream: the rate of the span before)
    double angle_rad;   // the raw integral (or unwrapped yaw) up to this stamp
  };
  std::string Check(double stamp_s, double value) const;
  void Push(const Sample& sample);
  // The raw angle at `stamp_s`; nullopt outside what the samples cover.
  std::optional<double> AngleAt(double stamp_s) const;
  // The index of the first sample stamped after `stamp_s` (size() if none).
  size_t FirstAfter(double stamp_s) const;

  GyroConfig config_;
  std::deque<Sample> samples_;
  bool orientation_ = false;  // the samples are yaws
  double still_angle_rad_ = 0, still_time_s_ = 0, still_until_s_ = 0;
};

}  // namespace ddslam::odometry
