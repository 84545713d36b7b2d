#pragma once
// Wheels and gyro together, as a TurtleBot3's firmware and robot_localization's usual setup combine
// them: each wheel interval's distance, laid along the gyro's turn over the same interval. A wheel
// step u = (x, y, th_w) over [t0, t1] becomes
//   th = turn_gyro(t0, t1),  (x, y) rotated by (th - th_w) / 2,                       (G1)
// the chord of the same arc length bent by the gyro's turn instead of the wheels'. Where the wheels
// did not move (under 0.1 mm and 0.1 mrad) the robot stood still: the turn is 0 and the gyro's
// reading over the span is its bias (gyro.hpp). Slipping wheels then misreport distance, never heading.
// A wheel estimate waits until the gyro has reached its stamp (the topics arrive independently), at
// most max_wait_s of the caller's clock (wall time: a replay runs many times faster than its stamps);
// then, or across a gap in the gyro, the wheels' own turn stands.
#include <deque>
#include <optional>
#include <vector>

#include "odometry/gyro.hpp"
#include "odometry/odometry_estimator.hpp"

namespace ddslam::odometry {

// What the gyro is and how long the wheels wait for it.
struct HeadingFusionConfig {
  GyroConfig gyro;
  bool orientation = false;  // the IMU's orientation (its own filter) in place of the integrated rate
  double max_wait_s = 0.25;  // of the clock Ready is given
};

// The wheel estimates in, the fused ones out, in the same order.
class HeadingFusion {
 public:
  explicit HeadingFusion(const HeadingFusionConfig& config) : config_(config), gyro_(config.gyro) {}

  // One IMU sample (its z rate, or its yaw with `orientation`); "" or why it was refused.
  std::string AddImu(double stamp_s, double rate_radps, double yaw_rad);
  // A wheel estimate, arrived at `now_s` (the clock Ready is given).
  void AddWheels(const OdometryEstimate& wheels, double now_s) { pending_.push_back({wheels, now_s}); }
  // The estimates whose gyro span has arrived (or that have waited max_wait_s by `now_s`), fused,
  // oldest first.
  std::vector<OdometryEstimate> Ready(double now_s);
  size_t waiting() const { return pending_.size(); }
  // Every estimate still waiting, fused with what the gyro has.
  std::vector<OdometryEstimate> Flush();

  const GyroIntegrator& gyro() const { return gyro_; }
  // Wheel intervals whose turn the gyro did not cover (the wheels' own turn stood).
  size_t uncovered() const { return uncovered_; }

 private:
  OdometryEstimate Fuse(const OdometryEstimate& wheels);

  HeadingFusionConfig config_;
  GyroIntegrator gyro_;
  struct Waiting {
    OdometryEstimate wheels;
    double arrived_s;
  };
  std::deque<Waiting> pending_;
  std::optional<OdometryEstimate> previous_wheels_;
  grid::Pose2 fused_;
  size_t uncovered_ = 0;
};

}  // namespace ddslam::odometry
