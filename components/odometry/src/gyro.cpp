// The yaw gyro's integral and bias (see gyro.hpp).
#include "odometry/gyro.hpp"

#include <algorithm>
#include <cmath>

#include "grid/geometry.hpp"

namespace ddslam::odometry {
namespace {

// Stamps of samples max_gap_s apart differ from it by rounding.
constexpr double kStampSlackS = 1e-9;

}  // namespace

const keys::KeySet<GyroConfig>& GyroKeys() {
  using G = GyroConfig;
  using keys::Range;
  static const auto keys =
      keys::KeySet<G>()
          .Number("max_gap_s", &G::max_gap_s, Range::Open(0, 10), "s",
                  "A gyro sample more than this after the previous one leaves the turn over the gap unknown.")
          .Number("history_s", &G::history_s, Range::Closed(0.1, 1e6), "s",
                  "Gyro samples are kept at most this long (a consumer drops what it no longer needs first).")
          .Number("still_min_s", &G::still_min_s, Range::Closed(0, 3600), "s",
                  "The gyro bias is used once the robot has stood still this long.")
          .Number("bias_time_constant_s", &G::bias_time_constant_s, Range::AtLeast(1e-3), "s",
                  "Still spans this much older weigh e^-1 as much in the gyro bias (the bias drifts).");
  return keys;
}

grid::Pose2 TurnedStep(const grid::Pose2& step, double turn_rad) {
  const double bend = 0.5 * (turn_rad - step.yaw_rad), c = std::cos(bend), s = std::sin(bend);
  return {c * step.x_m - s * step.y_m, s * step.x_m + c * step.y_m, grid::WrapAngle(turn_rad)};
}

std::string GyroIntegrator::Check(double stamp_s, double value) const {
  if (!std::isfinite(stamp_s) || !std::isfinite(value)) return "gyro sample not finite";
  if (!samples_.empty() && !(stamp_s > samples_.back().stamp_s)) return "gyro stamp not after the previous one";
  return "";
}

void GyroIntegrator::Push(const Sample& sample) {
  samples_.push_back(sample);
  while (samples_.size() > 2 && sample.stamp_s - samples_[1].stamp_s > config_.history_s) samples_.pop_front();
}

std::string GyroIntegrator::AddRate(double stamp_s, double rate_radps) {
  std::string problem = Check(stamp_s, rate_radps);
  if (problem.empty() && orientation_) problem = "a gyro stream takes rates or orientations, not both";
  if (!problem.empty()) return problem;
  double angle_rad = 0;
  if (!samples_.empty()) {
    const Sample& last = samples_.back();
    const double dt_s = stamp_s - last.stamp_s;
    // Across a gap the integral restarts: TurnBetween refuses spans that contain it.
    angle_rad =
        last.angle_rad + (dt_s <= config_.max_gap_s + kStampSlackS ? 0.5 * (last.rate_radps + rate_radps) * dt_s : 0.0);
  }
  Push({stamp_s, rate_radps, angle_rad});
  return "";
}

std::string GyroIntegrator::AddYaw(double stamp_s, double yaw_rad) {
  std::string problem = Check(stamp_s, yaw_rad);
  if (problem.empty() && !orientation_ && !samples_.empty())
    problem = "a gyro stream takes rates or orientations, not both";
  if (!problem.empty()) return problem;
  orientation_ = true;
  if (samples_.empty()) {
    Push({stamp_s, 0.0, yaw_rad});
    return "";
  }
  const Sample& last = samples_.back();
  const double angle_rad = last.angle_rad + grid::WrapAngle(yaw_rad - last.angle_rad);
  Push({stamp_s, (angle_rad - last.angle_rad) / (stamp_s - last.stamp_s), angle_rad});
  return "";
}

std::optional<double> GyroIntegrator::newest_stamp_s() const {
  if (samples_.empty()) return std::nullopt;
  return samples_.back().stamp_s;
}

std::optional<double> GyroIntegrator::AngleAt(double stamp_s) const {
  if (samples_.empty() || stamp_s < samples_.front().stamp_s) return std::nullopt;
  const Sample& newest = samples_.back();
  if (stamp_s >= newest.stamp_s) {  // held at the newest rate, a little way past it
    if (stamp_s - newest.stamp_s > config_.max_gap_s + kStampSlackS) return std::nullopt;
    return newest.angle_rad + newest.rate_radps * (stamp_s - newest.stamp_s);
  }
  const size_t hi = FirstAfter(stamp_s);
  const Sample &a = samples_[hi - 1], &b = samples_[hi];
  const double span_s = b.stamp_s - a.stamp_s, u = (stamp_s - a.stamp_s) / span_s;
  if (orientation_) return a.angle_rad + u * (b.angle_rad - a.angle_rad);
  // The trapezoid under the rate interpolated linearly from a to the stamp.
  const double rate_at = a.rate_radps + u * (b.rate_radps - a.rate_radps);
  return a.angle_rad + 0.5 * (a.rate_radps + rate_at) * (stamp_s - a.stamp_s);
}

std::optional<double> GyroIntegrator::TurnBetween(double from_s, double to_s) const {
  if (!(to_s >= from_s)) return std::nullopt;
  const std::optional<double> from = AngleAt(from_s), to = AngleAt(to_s);
  if (!from || !to) return std::nullopt;
  // A gap inside the span: the integral restarted there.
  for (size_t i = std::max<size_t>(1, FirstAfter(from_s)); i < samples_.size() && samples_[i - 1].stamp_s < to_s; ++i) {
    if (samples_[i].stamp_s - samples_[i - 1].stamp_s > config_.max_gap_s + kStampSlackS) return std::nullopt;
  }
  return *to - *from - bias_radps() * (to_s - from_s);
}

size_t GyroIntegrator::FirstAfter(double stamp_s) const {
  // Bisection: the deque is in stamp order.
  size_t lo = 0, hi = samples_.size();
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (samples_[mid].stamp_s <= stamp_s) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo;
}

void GyroIntegrator::DropBefore(double stamp_s) {
  while (samples_.size() > 2 && samples_[1].stamp_s <= stamp_s) samples_.pop_front();
}

void GyroIntegrator::Still(double from_s, double to_s) {
  from_s = std::max(from_s, still_until_s_);  // a span is counted once
  if (!(to_s > from_s)) return;
  const std::optional<double> from = AngleAt(from_s), to = AngleAt(to_s);
  if (!from || !to) return;
  const double weight = still_time_s_ > 0 ? std::exp(-(to_s - still_until_s_) / config_.bias_time_constant_s) : 1.0;
  still_angle_rad_ = weight * still_angle_rad_ + (*to - *from);
  still_time_s_ = weight * still_time_s_ + (to_s - from_s);
  still_until_s_ = to_s;
}

}  // namespace ddslam::odometry
