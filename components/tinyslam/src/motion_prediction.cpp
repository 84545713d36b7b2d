// Odometry and constant-velocity priors (see motion_prediction.hpp).
#include "tinyslam/motion_prediction.hpp"

#include <algorithm>
#include <cmath>

#include "tinyslam/odometry_fusion.hpp"

namespace ddslam::tinyslam {
namespace {

// SE(2)'s exponential: the step a constant body twist (vx, vy, w) makes in unit time,
//   theta = w,  t = V (vx, vy),  V = (1 / theta) [sin theta, -(1 - cos theta); 1 - cos theta, sin theta].
grid::Pose2 Exp(const grid::Pose2& twist) {
  const double theta = twist.yaw_rad;
  double a = 1.0, b = 0.0;  // V = [a, -b; b, a]
  if (std::abs(theta) > 1e-9) {
    a = std::sin(theta) / theta;
    b = (1 - std::cos(theta)) / theta;
  }
  return {a * twist.x_m - b * twist.y_m, b * twist.x_m + a * twist.y_m, grid::WrapAngle(theta)};
}

// SE(2)'s logarithm, Exp's inverse: V^-1 = [a, b; -b, a] / (a^2 + b^2).
grid::Pose2 Log(const grid::Pose2& step) {
  const double theta = step.yaw_rad;
  double a = 1.0, b = 0.0;
  if (std::abs(theta) > 1e-9) {
    a = std::sin(theta) / theta;
    b = (1 - std::cos(theta)) / theta;
  }
  const double norm = a * a + b * b;
  return {(a * step.x_m + b * step.y_m) / norm, (-b * step.x_m + a * step.y_m) / norm, theta};
}

grid::Pose2 Scaled(const grid::Pose2& twist, double seconds) {
  return Exp({twist.x_m * seconds, twist.y_m * seconds, twist.yaw_rad * seconds});
}

}  // namespace

MotionPrior OdometryPrior(const OdometryFusionConfig& config, const grid::Pose2& step, double noise_scale) {
  MotionPrior prior;
  prior.step = step;
  prior.covariance = noise_scale * OdometryStepCovariance(config, step);
  prior.known = true;
  return prior;
}

std::optional<grid::Pose2> ConstantVelocity::Velocity() const {
  if (poses_.size() < 2) return std::nullopt;
  // From the newest pose back to the one at least velocity_window_s older (or the oldest kept): stamps
  // that jitter (a log's laser stamped up to a second late) average out over the span.
  const StampedPose &oldest = poses_.front(), &newest = poses_.back();
  const double span_s = newest.stamp_s - oldest.stamp_s;
  if (span_s <= 0 || span_s > std::max(config_.max_gap_s, config_.velocity_window_s)) return std::nullopt;
  const grid::Pose2 twist = Log(grid::Between(oldest.pose, newest.pose));
  grid::Pose2 velocity{twist.x_m / span_s, twist.y_m / span_s, twist.yaw_rad / span_s};
  // No robot this model is for moves faster: a faster "velocity" is a bad match, not a motion.
  const double speed_mps = std::hypot(velocity.x_m, velocity.y_m);
  if (speed_mps > config_.max_speed_mps) {
    velocity.x_m *= config_.max_speed_mps / speed_mps;
    velocity.y_m *= config_.max_speed_mps / speed_mps;
  }
  velocity.yaw_rad = std::clamp(velocity.yaw_rad, -config_.max_yaw_rate_radps, config_.max_yaw_rate_radps);
  return velocity;
}

MotionPrior ConstantVelocity::Predict(double stamp_s) const {
  const std::optional<grid::Pose2> velocity = Velocity();
  if (!velocity) return MotionPrior::Unknown(MotionSource::kScans);
  const double dt = stamp_s - poses_.back().stamp_s;
  if (dt < 0 || dt > config_.max_gap_s) return MotionPrior::Unknown(MotionSource::kScans);
  MotionPrior prior;
  prior.source = MotionSource::kScans;
  prior.known = true;
  prior.step = Scaled(*velocity, dt);
  const double sigma_xy = config_.xy_sigma_min_m + 0.5 * config_.accel_sigma_mps2 * dt * dt;
  const double sigma_yaw = config_.yaw_sigma_min_rad + 0.5 * config_.angular_accel_sigma_radps2 * dt * dt;
  prior.covariance = Eigen::Vector3d(sigma_xy * sigma_xy, sigma_xy * sigma_xy, sigma_yaw * sigma_yaw).asDiagonal();
  return prior;
}

std::optional<grid::Pose2> ConstantVelocity::MotionOver(double duration_s) const {
  const std::optional<grid::Pose2> velocity = Velocity();
  if (!velocity) return std::nullopt;
  return Scaled(*velocity, duration_s);
}

void ConstantVelocity::Add(double stamp_s, const grid::Pose2& pose) {
  if (!poses_.empty() && stamp_s <= poses_.back().stamp_s) poses_.clear();  // a step back: a new stream
  poses_.push_back({stamp_s, pose});
  // The front is the newest pose at least velocity_window_s older than this one.
  while (poses_.size() > 2 && stamp_s - poses_[1].stamp_s >= config_.velocity_window_s) poses_.pop_front();
}

std::optional<double> ConstantVelocity::newest_stamp_s() const {
  if (poses_.empty()) return std::nullopt;
  return poses_.back().stamp_s;
}

bool ConstantVelocity::StoodStill() const {
  // Under the matcher's jitter on a standing robot's scans: 5 mm and 0.1 degree.
  constexpr double kStillM = 0.005, kStillRad = 0.002;
  if (poses_.size() < 2) return false;
  const grid::Pose2 step = grid::Between(poses_[poses_.size() - 2].pose, poses_.back().pose);
  return std::hypot(step.x_m, step.y_m) < kStillM && std::abs(step.yaw_rad) < kStillRad;
}

MotionPrior WithGyroTurn(const MotionPrior& prior, const odometry::GyroIntegrator& gyro, double from_s, double to_s,
                         const MotionConfig& config) {
  if (!prior.known) return prior;
  const std::optional<double> turn_rad = gyro.TurnBetween(from_s, to_s);
  if (!turn_rad) return prior;
  MotionPrior turned = prior;
  turned.step = odometry::TurnedStep(prior.step, *turn_rad);
  turned.covariance(2, 2) = config.gyro_yaw_sigma_rad * config.gyro_yaw_sigma_rad;
  return turned;
}

void ConstantVelocity::Transform(const grid::Pose2& transform) {
  for (StampedPose& stamped : poses_) stamped.pose = grid::Compose(transform, stamped.pose);
}

}  // namespace ddslam::tinyslam
