#pragma once
// Where a scan's predicted motion comes from. With odometry (the paper): the odometry's step since
// the last scan, its covariance Eq. (2) of odometry_fusion.hpp. With scans alone (no wheels, as
// Hector SLAM and Cartographer without odometry map): the robot keeps the velocity its own last poses
// show, the body twist v = Log(Between(p_a, p_b)) / (t_b - t_a) from the newest pose p_b back to the
// one at least velocity_window_s older (SE(2)'s logarithm: the arc, not the chord; the span averages
// out jittering stamps), clamped to max_speed_mps and max_yaw_rate_radps, and the step is
//   u = Exp(v * dt),   sigma_xy = xy_sigma_min + accel_sigma * dt^2 / 2,
//                      sigma_yaw = yaw_sigma_min + angular_accel_sigma * dt^2 / 2                (5)
// (an unmodelled acceleration over dt, isotropic in x/y). After a gap longer than max_gap_s, or before
// two poses are known, nothing is known of the motion: no step and a wide prior, as after an odometry
// restart. Where the scan constrains the pose the match decides; where it does not (a corridor's axis)
// the constant velocity stands in for the odometry, with this wider covariance.
// With a gyro (motion.source imu) the step keeps the constant velocity's arc length and takes the
// gyro's turn over [t_last, t_scan] (the bias removed, odometry/gyro.hpp), as the odometry process
// bends the wheels' step (its Eq. G1):
//   th = turn_gyro,  (x, y) of u rotated by (th - th_u) / 2,  sigma_yaw = gyro_yaw_sigma        (5g)
// where the gyro does not cover the span the constant velocity's own step stands.
#include <Eigen/Core>
#include <deque>
#include <optional>

#include "grid/geometry.hpp"
#include "odometry/gyro.hpp"
#include "tinyslam/config.hpp"

namespace ddslam::tinyslam {

// The motion since the last scan as its source predicts it, robot frame.
struct MotionPrior {
  grid::Pose2 step;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  // Where it came from: the scans' own prediction widens the matcher's sweep and prior to its
  // covariance (scan_tracking.hpp); an odometry prior keeps the configured ones.
  MotionSource source = MotionSource::kOdometry;
  // False when nothing is known of the motion (the first scan after a restart or a gap): no step, a
  // wide prior. Only the odometry's known steps teach the fusion its noise scale (Eq. 4).
  bool known = false;
  static MotionPrior Unknown(MotionSource source) {
    MotionPrior prior;
    prior.source = source;
    return prior;
  }
};

// The odometry's step `step` with Eq. (2)'s covariance times the learned `noise_scale`.
MotionPrior OdometryPrior(const OdometryFusionConfig& config, const grid::Pose2& step, double noise_scale);

// Eq. (5): the constant-velocity prediction from the poses the SLAM itself estimated.
class ConstantVelocity {
 public:
  explicit ConstantVelocity(const MotionConfig& config) : config_(config) {}

  // The motion from the newest pose to `stamp_s`.
  MotionPrior Predict(double stamp_s) const;
  // The motion over `duration_s` from the newest pose at the current velocity (a sweep's deskew);
  // nullopt while the velocity is unknown.
  std::optional<grid::Pose2> MotionOver(double duration_s) const;
  // The SLAM's pose at `stamp_s` (after the match), newest last.
  void Add(double stamp_s, const grid::Pose2& pose);
  // The poses moved by `transform` (a loop closure's correction of the map frame).
  void Transform(const grid::Pose2& transform);
  // The motion is unknown again (a restart: the poses before it say nothing of the motion after).
  void Clear() { poses_.clear(); }
  // The newest pose's stamp (nullopt before the first).
  std::optional<double> newest_stamp_s() const;
  // True when the two newest poses are as good as one (the robot stood still between them).
  bool StoodStill() const;

 private:
  struct StampedPose {
    double stamp_s;
    grid::Pose2 pose;
  };
  // The twist (per second, body frame) over the last velocity_window_s; nullopt with
  // fewer than two poses.
  std::optional<grid::Pose2> Velocity() const;

  MotionConfig config_;
  std::deque<StampedPose> poses_;
};

// Eq. (5g): `prior` (a constant-velocity step from from_s to to_s) turned by the gyro instead.
MotionPrior WithGyroTurn(const MotionPrior& prior, const odometry::GyroIntegrator& gyro, double from_s, double to_s,
                         const MotionConfig& config);

}  // namespace ddslam::tinyslam
