#pragma once
// Several robots' landmark maps into one (no DDS): each robot's map frame aligned onto the merged
// frame from the landmarks they share (ids known, as MRCLAM's markers), robustly and with the
// alignment's covariance, then every landmark seen by several robots fused by its information.
// The merged frame is the first robot's map frame that has landmarks; a robot sharing too few
// landmarks (or none consistently) stays apart until its map grows. Never uses ground truth.
//
// Alignment (robot map -> merged map, pose T = (R(theta), t)), over the shared ids i:
//   (M1) hypotheses: T from each pair of shared landmarks at least min_baseline_m apart; inliers:
//        |R p_i + t - q_i| < inlier_distance_m; the hypothesis with the most inliers wins;
//   (M2) refit on its inliers: weighted Procrustes, w_i = 2 / (tr S_p,i + tr S_q,i),
//        theta = atan2(sum w (a_x b_y - a_y b_x), sum w (a_x b_x + a_y b_y)), t = q_bar - R p_bar
//        (a, b: p, q minus their weighted centroids), repeated while the inliers change;
//   (M3) covariance: (sum J_i^T W_i J_i)^-1, J_i = [I | dR/dtheta p_i], W_i = (S_q,i + R S_p,i R^T)^-1.
// Fusion of the estimates k of one landmark in the merged frame:
//   (M4) mu_k = R_k p + t_k, S_k = R_k S_p R_k^T + J S_T,k J^T (the alignment's uncertainty, M3);
//   (M5) S = (sum S_k^-1)^-1, mu = S sum S_k^-1 mu_k.
#include <optional>
#include <string>
#include <vector>

#include "grid/geometry.hpp"

namespace ddslam::map_merge {

// One landmark of a robot's map (or of the merged map): its id, place and 2x2 covariance.
struct LandmarkEstimate {
  int id = 0;
  double x_m = 0, y_m = 0;
  double covariance_m2[4] = {0.01, 0, 0, 0.01};  // row-major xx, xy, yx, yy
  uint32_t observations = 0;
};

// One robot's landmark map, named by the robot (its namespace, e.g. "robot2").
struct RobotLandmarkMap {
  std::string robot;
  std::vector<LandmarkEstimate> landmarks;
};

struct AlignmentOptions {
  int min_shared_landmarks = 3;    // fewer shared ids: the robot stays apart
  double inlier_distance_m = 0.6;  // M1: a shared landmark within this of its partner is an inlier
  double min_baseline_m = 0.5;     // M1: the two landmarks of a hypothesis at least this far apart
};

// A robot map's place in the merged frame (M1-M3), or why it has none yet.
struct RobotAlignment {
  std::string robot;
  bool aligned = false;
  grid::Pose2 robot_in_merged;  // merged_frame -> robot's map frame
  double covariance[9] = {};    // of (x_m, y_m, yaw_rad), row-major
  int shared = 0, inliers = 0;  // ids in both maps; of them, agreeing with the fit
  double rms_m = 0;             // residual of the inliers after the fit
  std::string why_apart;        // when not aligned
};

struct MergedLandmarkMap {
  std::vector<RobotAlignment> alignments;   // in the order of the input maps
  std::vector<LandmarkEstimate> landmarks;  // merged frame, ascending id
};

// Aligns `robot` onto `merged` (M1-M3); nullopt-like result (aligned false, why_apart) when too few
// landmarks are shared or no hypothesis has min_shared_landmarks inliers.
RobotAlignment AlignLandmarkMap(const std::vector<LandmarkEstimate>& merged, const RobotLandmarkMap& robot,
                                const AlignmentOptions& options);

// The merged map of `maps` (the first with landmarks is the merged frame): robots aligned one by one
// onto what is merged so far, until no more can be; the aligned ones' landmarks fused (M4, M5).
MergedLandmarkMap MergeLandmarkMaps(const std::vector<RobotLandmarkMap>& maps, const AlignmentOptions& options);

}  // namespace ddslam::map_merge
