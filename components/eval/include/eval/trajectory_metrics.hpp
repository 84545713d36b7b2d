#pragma once
// Trajectory accuracy against a reference: absolute trajectory error after a rigid SE(2) alignment
// (ATE), and relative pose error per distance travelled (RPE, m/m and rad/m, as the FastSLAM paper
// reports it).
#include <vector>

#include "eval/relations.hpp"
#include "eval/trajectory.hpp"

namespace ddslam::eval {

struct AteResult {
  size_t pairs = 0;       // estimate poses whose stamp the reference spans
  grid::Pose2 alignment;  // applied to the estimate
  double rmse_m = 0, mean_m = 0, max_m = 0;
  std::vector<double> errors_m;  // per pair, in estimate order
  std::vector<double> stamps_s;
};

// Pairs each estimate pose with the reference interpolated at its stamp, aligns the estimate's
// positions onto the reference's (Kabsch) and measures the position residuals.
AteResult EvaluateAte(const Trajectory& estimate, const Trajectory& reference);

struct RpeResult {
  size_t pairs = 0;  // (i, j) pairs whose reference path length from i to j first reaches delta
  double delta_m = 0;
  ErrorStats translation_m_per_m;  // |translation of (Ref_i^-1 Ref_j)^-1 (Est_i^-1 Est_j)| / delta
  ErrorStats rotation_rad_per_m;   // |its rotation| / delta
};

// For every estimate pose i, the first later pose j at which the reference has travelled
// `delta_m`; both trajectories are taken at the estimate's stamps (reference interpolated).
RpeResult EvaluateRpe(const Trajectory& estimate, const Trajectory& reference, double delta_m);

// Where a trajectory ends, against the reference, once its first pose is put on the reference's
// (the drift a robot owner sees: the loop that should close and does not).
struct EndErrorResult {
  bool valid = false;  // both trajectories span the estimate's first and last stamps
  double position_m = 0;
  double yaw_rad = 0;  // wrapped, signed
};

// Anchors the estimate at its first stamp, T = Ref(t0) Est(t0)^-1, and compares T Est(tN) with
// Ref(tN) at its last stamp (reference interpolated).
EndErrorResult EvaluateEndError(const Trajectory& estimate, const Trajectory& reference);

// The heading's drift over the whole way, anchored as EvaluateEndError anchors: the yaw error of every
// estimate pose the reference spans (dead reckoning's heading is what a gyro fixes).
struct HeadingDriftResult {
  size_t poses = 0;  // 0: no pose to compare
  double rms_rad = 0;
  double max_rad = 0;  // of |error|
};
HeadingDriftResult EvaluateHeadingDrift(const Trajectory& estimate, const Trajectory& reference);

}  // namespace ddslam::eval
