// Wheels and gyro together (see heading_fusion.hpp).
#include "odometry/heading_fusion.hpp"

#include <cmath>

namespace ddslam::odometry {
namespace {

// Under these the wheels did not move.
constexpr double kStillM = 1e-4, kStillRad = 1e-4;

}  // namespace

std::string HeadingFusion::AddImu(double stamp_s, double rate_radps, double yaw_rad) {
  return config_.orientation ? gyro_.AddYaw(stamp_s, yaw_rad) : gyro_.AddRate(stamp_s, rate_radps);
}

std::vector<OdometryEstimate> HeadingFusion::Ready(double now_s) {
  std::vector<OdometryEstimate> ready;
  const std::optional<double> gyro_s = gyro_.newest_stamp_s();
  while (!pending_.empty()) {
    const Waiting& front = pending_.front();
    const bool covered = gyro_s && *gyro_s >= front.wheels.stamp_s;
    if (!covered && now_s - front.arrived_s < config_.max_wait_s) break;
    ready.push_back(Fuse(front.wheels));
    pending_.pop_front();
  }
  return ready;
}

std::vector<OdometryEstimate> HeadingFusion::Flush() {
  std::vector<OdometryEstimate> ready;
  for (const Waiting& waiting : pending_) ready.push_back(Fuse(waiting.wheels));
  pending_.clear();
  return ready;
}

OdometryEstimate HeadingFusion::Fuse(const OdometryEstimate& wheels) {
  OdometryEstimate fused = wheels;
  if (!previous_wheels_) {  // the fused pose starts where the wheels do
    fused_ = wheels.pose;
  } else {
    const double from_s = previous_wheels_->stamp_s, dt_s = wheels.stamp_s - from_s;
    const grid::Pose2 step = grid::Between(previous_wheels_->pose, wheels.pose);
    const bool still = std::hypot(step.x_m, step.y_m) < kStillM && std::abs(step.yaw_rad) < kStillRad;
    double turn_rad = 0;
    if (still) {
      gyro_.Still(from_s, wheels.stamp_s);
    } else if (const std::optional<double> gyro_turn = gyro_.TurnBetween(from_s, wheels.stamp_s)) {
      turn_rad = *gyro_turn;
    } else {
      turn_rad = step.yaw_rad;
      ++uncovered_;
    }
    fused_ = grid::Compose(fused_, TurnedStep(step, turn_rad));  // (G1)
    fused.angular_radps = dt_s > 0 ? turn_rad / dt_s : 0.0;
  }
  fused.pose = fused_;
  previous_wheels_ = wheels;
  gyro_.DropBefore(wheels.stamp_s);  // the next interval starts here
  return fused;
}

}  // namespace ddslam::odometry
