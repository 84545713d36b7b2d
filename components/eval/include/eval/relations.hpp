#pragma once
// The relations metric of Kuemmerle et al. 2009 ("On measuring the accuracy of SLAM algorithms"):
// for each reference relation (t1, t2, delta*), the estimated relative motion delta = P(t1)^-1 P(t2)
// is compared with delta*; the error is delta*^-1 delta. Poses at t1, t2 are interpolated.
#include <string>
#include <vector>

#include "eval/trajectory.hpp"

namespace ddslam::eval {

struct Relation {
  double t1_s = 0, t2_s = 0;
  grid::Pose2 delta;  // pose at t2 in the frame of the pose at t1
};

// Reads `t1 t2 x y z roll pitch yaw` lines; throws std::runtime_error("FILE:LINE: ...").
std::vector<Relation> ReadRelations(const std::string& path);

// Mean and standard deviation of the absolute errors.
struct ErrorStats {
  size_t count = 0;
  double mean = 0, stddev = 0, max = 0;
};
ErrorStats StatsOf(const std::vector<double>& values);

struct RelationsResult {
  ErrorStats translation_m;  // over every relation both of whose stamps the trajectory spans
  ErrorStats rotation_deg;
  ErrorStats translation_exact_m;  // the subset whose both stamps are trajectory stamps
  ErrorStats rotation_exact_deg;
  size_t outside = 0;  // relations outside the trajectory's span (not counted)
};

// `exact_tolerance_s`: how close a relation stamp must be to a trajectory stamp to count as exact.
RelationsResult EvaluateRelations(const Trajectory& estimate, const std::vector<Relation>& relations,
                                  double exact_tolerance_s = 1e-3);

}  // namespace ddslam::eval
