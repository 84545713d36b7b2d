// Map frames tied by the robots' sightings of each other (see robot_sightings.hpp).
#include "map_merge/robot_sightings.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace ddslam::map_merge {

std::optional<grid::Pose2> PoseAtStamp(const RobotTrajectory& trajectory, double stamp_s, double max_gap_s) {
  const auto after = std::lower_bound(trajectory.begin(), trajectory.end(), stamp_s,
                                      [](const TimedPose& p, double t) { return p.stamp_s < t; });
  if (after == trajectory.end()) return std::nullopt;
  if (after->stamp_s == stamp_s) return after->pose;
  if (after == trajectory.begin()) return std::nullopt;
  const TimedPose& before = *(after - 1);
  if (after->stamp_s - before.stamp_s > max_gap_s) return std::nullopt;
  return grid::Interpolate(before.pose, after->pose, (stamp_s - before.stamp_s) / (after->stamp_s - before.stamp_s));
}

RobotAlignment AlignBySightings(const std::vector<RobotSighting>& sightings,
                                const std::vector<RobotTrajectory>& trajectories,
                                const std::vector<std::optional<grid::Pose2>>& placed, size_t robot,
                                const std::string& robot_name, const SightingOptions& o) {
  // C1: each sighting between `robot` and a placed robot as a point pair (merged frame, robot frame).
  // In stamp order whatever order they came in (the robots' streams interleave as they arrive).
  std::vector<RobotSighting> ordered = sightings;
  std::sort(ordered.begin(), ordered.end(), [](const RobotSighting& a, const RobotSighting& b) {
    return std::tie(a.stamp_s, a.seer, a.seen, a.range_m, a.bearing_rad) <
           std::tie(b.stamp_s, b.seer, b.seen, b.range_m, b.bearing_rad);
  });
  std::vector<std::pair<grid::Point2, grid::Point2>> pairs;
  for (const RobotSighting& s : ordered) {
    if (s.seer == s.seen || (s.seer != robot && s.seen != robot)) continue;
    const size_t other = s.seer == robot ? s.seen : s.seer;
    if (other >= placed.size() || !placed[other] || s.seer >= trajectories.size() || s.seen >= trajectories.size())
      continue;
    const auto seer = PoseAtStamp(trajectories[s.seer], s.stamp_s, o.max_gap_s);
    const auto seen = PoseAtStamp(trajectories[s.seen], s.stamp_s, o.max_gap_s);
    if (!seer || !seen) continue;
    const grid::Point2 seen_from_seer = grid::Transform(
        *seer, {s.range_m * std::cos(s.bearing_rad), s.range_m * std::sin(s.bearing_rad)});  // seer's map frame
    const grid::Point2 seen_itself{seen->x_m, seen->y_m};                                    // seen's map frame
    if (s.seen == robot) {
      pairs.emplace_back(grid::Transform(*placed[other], seen_from_seer), seen_itself);
    } else {
      pairs.emplace_back(grid::Transform(*placed[other], seen_itself), seen_from_seer);
    }
  }
  RobotAlignment a;
  a.robot = robot_name;
  a.shared = static_cast<int>(pairs.size());
  if (a.shared < o.min_sightings) {
    a.why_apart =
        std::to_string(pairs.size()) + " sightings with placed robots, " + std::to_string(o.min_sightings) + " needed";
    return a;
  }
  // Evenly in time, at most max_pairs (M1 tries every two).
  const size_t stride = (pairs.size() + static_cast<size_t>(o.max_pairs) - 1) / static_cast<size_t>(o.max_pairs);
  std::vector<LandmarkEstimate> merged_side;
  RobotLandmarkMap robot_side{robot_name, {}};
  const double variance = o.sigma_m * o.sigma_m;
  for (size_t k = 0; k < pairs.size(); k += std::max<size_t>(1, stride)) {
    LandmarkEstimate q, p;
    q.id = p.id = static_cast<int>(k);
    q.x_m = pairs[k].first.x_m, q.y_m = pairs[k].first.y_m;
    p.x_m = pairs[k].second.x_m, p.y_m = pairs[k].second.y_m;
    q.covariance_m2[0] = q.covariance_m2[3] = p.covariance_m2[0] = p.covariance_m2[3] = variance / 2;
    q.observations = p.observations = 1;
    merged_side.push_back(q);
    robot_side.landmarks.push_back(p);
  }
  AlignmentOptions fit;
  fit.min_shared_landmarks = std::min(o.min_sightings, static_cast<int>(merged_side.size()));
  fit.inlier_distance_m = o.inlier_distance_m;
  fit.min_baseline_m = o.min_baseline_m;
  RobotAlignment found = AlignLandmarkMap(merged_side, robot_side, fit);
  found.robot = robot_name;
  found.shared = a.shared;
  if (!found.aligned) {
    found.why_apart = std::to_string(found.inliers) + " of " + std::to_string(merged_side.size()) +
                      " sightings taken agree on one alignment, " + std::to_string(fit.min_shared_landmarks) +
                      " needed";
  }
  return found;
}

}  // namespace ddslam::map_merge
