#pragma once
// Cooperative localization in the merge (MRCLAM's own purpose): robots that see each other tie
// their map frames together, with no landmark or wall in common. A sighting at t by robot i of
// robot j, range r and bearing b, says
//   (C1) T_i (P_i(t) + R(P_i(t)) (r cos b, r sin b)) = T_j p_j(t),
// P_i(t) robot i's pose in its own map frame at t (its trajectory, interpolated), p_j(t) robot j's
// position in its own, T_i and T_j the two map frames in the merged frame. With one of the two
// placed, each sighting is one point pair between the other's frame and the merged frame (i seeing
// j, or j seeing i, the same either way round); the unplaced robot's frame is the alignment of the
// pairs as landmark_merge.hpp aligns shared landmarks (M1-M3: every two-pair hypothesis, the most
// inliers, a weighted Procrustes refit, the covariance), each pair a landmark of its own whose
// place is known to sigma_m (the range and bearing and the two poses together). Never uses
// ground truth.
#include <optional>
#include <string>
#include <vector>

#include "grid/geometry.hpp"
#include "map_merge/landmark_merge.hpp"

namespace ddslam::map_merge {

// One pose of a robot's trajectory, in its map frame.
struct TimedPose {
  double stamp_s = 0;
  grid::Pose2 pose;
};
using RobotTrajectory = std::vector<TimedPose>;  // ascending stamps

// Robot `seer` saw robot `seen` (indices into the merge's robots) at `stamp_s`.
struct RobotSighting {
  double stamp_s = 0;
  size_t seer = 0, seen = 0;
  double range_m = 0, bearing_rad = 0;
};

struct SightingOptions {
  int min_sightings = 10;          // fewer pairs with the placed robots: the robot stays apart
  double sigma_m = 0.3;            // how well a pair's two points are known (C1)
  double inlier_distance_m = 1.0;  // M1: a pair within this after the fit agrees
  double min_baseline_m = 1.0;     // M1: a hypothesis's two pairs at least this far apart
  int max_pairs = 150;             // taken evenly in time (M1 tries every two of them)
  double max_gap_s = 1.0;          // a trajectory interpolated only between poses this close
};

// The pose at `stamp_s`, interpolated between the two poses around it when they are at most
// `max_gap_s` apart; nullopt outside the trajectory or across a gap.
std::optional<grid::Pose2> PoseAtStamp(const RobotTrajectory& trajectory, double stamp_s, double max_gap_s);

// Robot `robot`'s map frame in the merged frame from the sightings between it and the placed robots
// (`placed[k]`: robot k's map frame in the merged frame; the robot's own entry is ignored). `shared`
// counts the pairs, `inliers` those agreeing with the fit; aligned false (why_apart) when fewer
// than min_sightings pairs or no consistent fit. The result does not depend on the order of
// `sightings` (they are taken in stamp order).
RobotAlignment AlignBySightings(const std::vector<RobotSighting>& sightings,
                                const std::vector<RobotTrajectory>& trajectories,
                                const std::vector<std::optional<grid::Pose2>>& placed, size_t robot,
                                const std::string& robot_name, const SightingOptions& options);

}  // namespace ddslam::map_merge
