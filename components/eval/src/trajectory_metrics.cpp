// ATE and RPE (see trajectory_metrics.hpp).
#include "eval/trajectory_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "eval/alignment.hpp"

namespace ddslam::eval {
AteResult EvaluateAte(const Trajectory& estimate, const Trajectory& reference) {
  AteResult r;
  std::vector<grid::Point2> from, to;
  for (const StampedPose& e : estimate) {
    const auto ref = PoseAt(reference, e.stamp_s);
    if (!ref) continue;
    from.push_back({e.pose.x_m, e.pose.y_m});
    to.push_back({ref->x_m, ref->y_m});
    r.stamps_s.push_back(e.stamp_s);
  }
  r.pairs = from.size();
  if (r.pairs < 2) throw std::invalid_argument("ATE: fewer than two estimate poses lie inside the reference's span");
  r.alignment = AlignPoints(from, to);
  double squares = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    const grid::Point2 moved = grid::Transform(r.alignment, from[i]);
    const double e = std::hypot(moved.x_m - to[i].x_m, moved.y_m - to[i].y_m);
    r.errors_m.push_back(e);
    squares += e * e;
    r.mean_m += e;
    r.max_m = std::max(r.max_m, e);
  }
  r.rmse_m = std::sqrt(squares / static_cast<double>(r.pairs));
  r.mean_m /= static_cast<double>(r.pairs);
  return r;
}

RpeResult EvaluateRpe(const Trajectory& estimate, const Trajectory& reference, double delta_m) {
  if (!(delta_m > 0)) throw std::invalid_argument("RPE: delta must be > 0");
  RpeResult r;
  r.delta_m = delta_m;
  std::vector<StampedPose> est, ref;
  for (const StampedPose& e : estimate) {
    const auto p = PoseAt(reference, e.stamp_s);
    if (!p) continue;
    est.push_back(e);
    ref.push_back({e.stamp_s, *p});
  }
  // Path length along the reference at each pose.
  std::vector<double> travelled(ref.size(), 0.0);
  for (size_t k = 1; k < ref.size(); ++k) {
    travelled[k] =
        travelled[k - 1] + std::hypot(ref[k].pose.x_m - ref[k - 1].pose.x_m, ref[k].pose.y_m - ref[k - 1].pose.y_m);
  }
  std::vector<double> translation, rotation;
  size_t j = 0;
  for (size_t i = 0; i < ref.size(); ++i) {
    j = std::max(j, i + 1);
    while (j < ref.size() && travelled[j] - travelled[i] < delta_m) ++j;
    if (j >= ref.size()) break;
    const grid::Pose2 ref_motion = grid::Between(ref[i].pose, ref[j].pose);
    const grid::Pose2 est_motion = grid::Between(est[i].pose, est[j].pose);
    const grid::Pose2 error = grid::Between(ref_motion, est_motion);
    translation.push_back(std::hypot(error.x_m, error.y_m) / delta_m);
    rotation.push_back(std::abs(grid::WrapAngle(error.yaw_rad)) / delta_m);
  }
  r.pairs = translation.size();
  r.translation_m_per_m = StatsOf(translation);
  r.rotation_rad_per_m = StatsOf(rotation);
  return r;
}

EndErrorResult EvaluateEndError(const Trajectory& estimate, const Trajectory& reference) {
  EndErrorResult r;
  if (estimate.size() < 2) return r;
  const auto ref_first = PoseAt(reference, estimate.front().stamp_s);
  const auto ref_last = PoseAt(reference, estimate.back().stamp_s);
  if (!ref_first || !ref_last) return r;
  const grid::Pose2 anchor = grid::Compose(*ref_first, grid::Between(estimate.front().pose, grid::Pose2{}));
  const grid::Pose2 end = grid::Compose(anchor, estimate.back().pose);
  r.valid = true;
  r.position_m = std::hypot(end.x_m - ref_last->x_m, end.y_m - ref_last->y_m);
  r.yaw_rad = grid::WrapAngle(end.yaw_rad - ref_last->yaw_rad);
  return r;
}

HeadingDriftResult EvaluateHeadingDrift(const Trajectory& estimate, const Trajectory& reference) {
  HeadingDriftResult r;
  if (estimate.empty()) return r;
  const auto ref_first = PoseAt(reference, estimate.front().stamp_s);
  if (!ref_first) return r;
  const double offset_rad = ref_first->yaw_rad - estimate.front().pose.yaw_rad;
  double sum_sq = 0;
  for (const StampedPose& p : estimate) {
    const auto ref = PoseAt(reference, p.stamp_s);
    if (!ref) continue;
    const double error = std::abs(grid::WrapAngle(p.pose.yaw_rad + offset_rad - ref->yaw_rad));
    sum_sq += error * error;
    r.max_rad = std::max(r.max_rad, error);
    ++r.poses;
  }
  if (r.poses > 0) r.rms_rad = std::sqrt(sum_sq / static_cast<double>(r.poses));
  return r;
}

}  // namespace ddslam::eval
