#pragma once
// 2D poses and points in SI units (REP 103: x forward, y left, yaw counter-clockwise, radians).
#include <cmath>

namespace ddslam::grid {

// A point in metres.
struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};

// A planar pose: position in metres, heading in radians.
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

// a ⊕ b: b expressed in a's frame, composed into the world frame.
inline Pose2 Compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, WrapAngle(a.yaw_rad + b.yaw_rad)};
}

// a ⊖ b: the pose of a in b's frame (the motion from b to a).
inline Pose2 Between(const Pose2& from, const Pose2& to) {
  const double c = std::cos(from.yaw_rad), s = std::sin(from.yaw_rad);
  const double dx = to.x_m - from.x_m, dy = to.y_m - from.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, WrapAngle(to.yaw_rad - from.yaw_rad)};
}

// map -> odom from a SLAM pose (base in map) and the odometry pose of the same instant (base in
// odom): map_T_odom = map_T_base ⊕ (odom_T_base)⁻¹ (REP 105), so map -> odom -> base is the estimate.
inline Pose2 MapToOdom(const Pose2& slam_pose, const Pose2& odom_pose) {
  return Compose(slam_pose, Between(odom_pose, Pose2{}));
}

// The pose a fraction `f` of the way from `a` to `b`: position linearly, yaw along the short arc.
inline Pose2 Interpolate(const Pose2& a, const Pose2& b, double f) {
  return {a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m),
          WrapAngle(a.yaw_rad + f * WrapAngle(b.yaw_rad - a.yaw_rad))};
}

// A point given in `pose`'s frame, in the world frame.
inline Point2 Transform(const Pose2& pose, const Point2& p) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  return {pose.x_m + c * p.x_m - s * p.y_m, pose.y_m + s * p.x_m + c * p.y_m};
}

}  // namespace ddslam::grid
