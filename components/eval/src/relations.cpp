// The Kuemmerle et al. 2009 relations metric (see relations.hpp).
#include "eval/relations.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "eval/data_lines.hpp"

namespace ddslam::eval {

ErrorStats StatsOf(const std::vector<double>& values) {
  ErrorStats s;
  s.count = values.size();
  if (values.empty()) return s;
  for (double v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  for (double v : values) s.stddev += (v - s.mean) * (v - s.mean);
  s.stddev = std::sqrt(s.stddev / static_cast<double>(values.size()));
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

namespace {

bool IsTrajectoryStamp(const Trajectory& t, double stamp, double tolerance) {
  const auto it = std::lower_bound(t.begin(), t.end(), stamp - tolerance,
                                   [](const StampedPose& p, double s) { return p.stamp_s < s; });
  return it != t.end() && std::abs(it->stamp_s - stamp) <= tolerance;
}

}  // namespace

std::vector<Relation> ReadRelations(const std::string& path) {
  std::vector<Relation> relations;
  ForEachDataLine(path, "relations", [&](std::istringstream& fields, size_t number) {
    Relation r;
    double z, roll, pitch;
    if (!(fields >> r.t1_s >> r.t2_s >> r.delta.x_m >> r.delta.y_m >> z >> roll >> pitch >> r.delta.yaw_rad)) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected 't1 t2 x y z roll pitch yaw'");
    }
    relations.push_back(r);
  });
  return relations;
}

RelationsResult EvaluateRelations(const Trajectory& estimate, const std::vector<Relation>& relations,
                                  double exact_tolerance_s) {
  std::vector<double> trans, rot, trans_exact, rot_exact;
  RelationsResult result;
  for (const Relation& r : relations) {
    const auto p1 = PoseAt(estimate, r.t1_s), p2 = PoseAt(estimate, r.t2_s);
    if (!p1 || !p2) {
      ++result.outside;
      continue;
    }
    const grid::Pose2 delta = grid::Between(*p1, *p2);
    const grid::Pose2 error = grid::Between(r.delta, delta);  // delta*^-1 ⊕ delta
    const double t = std::hypot(error.x_m, error.y_m);
    const double a = std::abs(error.yaw_rad) * 180.0 / M_PI;
    trans.push_back(t);
    rot.push_back(a);
    if (IsTrajectoryStamp(estimate, r.t1_s, exact_tolerance_s) &&
        IsTrajectoryStamp(estimate, r.t2_s, exact_tolerance_s)) {
      trans_exact.push_back(t);
      rot_exact.push_back(a);
    }
  }
  result.translation_m = StatsOf(trans);
  result.rotation_deg = StatsOf(rot);
  result.translation_exact_m = StatsOf(trans_exact);
  result.rotation_exact_deg = StatsOf(rot_exact);
  return result;
}

}  // namespace ddslam::eval
