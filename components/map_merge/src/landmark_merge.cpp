// Landmark maps aligned and fused (see landmark_merge.hpp, Eqs. M1-M5).
#include "map_merge/landmark_merge.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

namespace ddslam::map_merge {
namespace {

using Eigen::Matrix2d;
using Eigen::Matrix3d;
using Eigen::Vector2d;

Matrix2d CovarianceOf(const LandmarkEstimate& l) {
  Matrix2d s;
  s << l.covariance_m2[0], l.covariance_m2[1], l.covariance_m2[2], l.covariance_m2[3];
  return 0.5 * (s + s.transpose());
}

Matrix2d Rotation(double yaw_rad) {
  Matrix2d r;
  r << std::cos(yaw_rad), -std::sin(yaw_rad), std::sin(yaw_rad), std::cos(yaw_rad);
  return r;
}

// One shared landmark: its place in the robot's map (p) and in the merged map (q).
struct Pair {
  Vector2d p, q;
  Matrix2d p_cov, q_cov;
};

Vector2d Apply(const grid::Pose2& t, const Vector2d& p) { return Rotation(t.yaw_rad) * p + Vector2d(t.x_m, t.y_m); }

// d(R p + t) / d(x, y, yaw): [I | dR/dtheta p] (Eqs. M3, M4).
Eigen::Matrix<double, 2, 3> PoseJacobian(const grid::Pose2& t, const Vector2d& p) {
  Eigen::Matrix<double, 2, 3> j;
  j << 1, 0, -std::sin(t.yaw_rad) * p.x() - std::cos(t.yaw_rad) * p.y(), 0, 1,
      std::cos(t.yaw_rad) * p.x() - std::sin(t.yaw_rad) * p.y();
  return j;
}

// M2: the weighted Procrustes fit of the pairs `use`.
grid::Pose2 FitPairs(const std::vector<Pair>& pairs, const std::vector<size_t>& use) {
  double w_sum = 0;
  Vector2d p_bar = Vector2d::Zero(), q_bar = Vector2d::Zero();
  std::vector<double> w(use.size());
  for (size_t k = 0; k < use.size(); ++k) {
    const Pair& pair = pairs[use[k]];
    w[k] = 2.0 / std::max(1e-9, pair.p_cov.trace() + pair.q_cov.trace());
    w_sum += w[k];
    p_bar += w[k] * pair.p;
    q_bar += w[k] * pair.q;
  }
  p_bar /= w_sum;
  q_bar /= w_sum;
  double cross = 0, dot = 0;
  for (size_t k = 0; k < use.size(); ++k) {
    const Vector2d a = pairs[use[k]].p - p_bar, b = pairs[use[k]].q - q_bar;
    cross += w[k] * (a.x() * b.y() - a.y() * b.x());
    dot += w[k] * (a.x() * b.x() + a.y() * b.y());
  }
  const double yaw = std::atan2(cross, dot);
  const Vector2d t = q_bar - Rotation(yaw) * p_bar;
  return {t.x(), t.y(), yaw};
}

std::vector<size_t> InliersOf(const std::vector<Pair>& pairs, const grid::Pose2& t, double inlier_distance_m) {
  std::vector<size_t> inliers;
  for (size_t i = 0; i < pairs.size(); ++i) {
    if ((Apply(t, pairs[i].p) - pairs[i].q).norm() < inlier_distance_m) inliers.push_back(i);
  }
  return inliers;
}

// M1: the two-landmark hypothesis with the most inliers (ties: the smaller residual).
std::vector<size_t> BestHypothesisInliers(const std::vector<Pair>& pairs, const AlignmentOptions& o) {
  std::vector<size_t> best;
  double best_residual = 0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    for (size_t j = i + 1; j < pairs.size(); ++j) {
      if ((pairs[i].p - pairs[j].p).norm() < o.min_baseline_m) continue;
      const grid::Pose2 t = FitPairs(pairs, {i, j});
      const std::vector<size_t> inliers = InliersOf(pairs, t, o.inlier_distance_m);
      double residual = 0;
      for (size_t k : inliers) residual += (Apply(t, pairs[k].p) - pairs[k].q).norm();
      if (inliers.size() > best.size() || (inliers.size() == best.size() && residual < best_residual)) {
        best = inliers;
        best_residual = residual;
      }
    }
  }
  return best;
}

// M3: the fit's covariance from its information.
void FitCovariance(const std::vector<Pair>& pairs, const std::vector<size_t>& inliers, const grid::Pose2& t,
                   double covariance[9]) {
  const Matrix2d r = Rotation(t.yaw_rad);
  Matrix3d information = Matrix3d::Zero();
  for (size_t k : inliers) {
    const Pair& pair = pairs[k];
    const Eigen::Matrix<double, 2, 3> j = PoseJacobian(t, pair.p);
    const Matrix2d w = (pair.q_cov + r * pair.p_cov * r.transpose()).inverse();
    information += j.transpose() * w * j;
  }
  const Matrix3d c = information.inverse();
  for (int i = 0; i < 9; ++i) covariance[i] = c(i / 3, i % 3);
}

// M4: robot landmark `l` in the merged frame, with the alignment's uncertainty.
void ToMerged(const LandmarkEstimate& l, const RobotAlignment& a, Vector2d& mean, Matrix2d& covariance) {
  const grid::Pose2& t = a.robot_in_merged;
  const Matrix2d r = Rotation(t.yaw_rad);
  const Vector2d p(l.x_m, l.y_m);
  mean = Apply(t, p);
  const Eigen::Matrix<double, 2, 3> j = PoseJacobian(t, p);
  Matrix3d pose_cov;
  for (int i = 0; i < 9; ++i) pose_cov(i / 3, i % 3) = a.covariance[i];
  covariance = r * CovarianceOf(l) * r.transpose() + j * pose_cov * j.transpose();
}

// M5: every aligned robot's estimates of each landmark, fused by information.
std::vector<LandmarkEstimate> Fuse(const std::vector<RobotLandmarkMap>& maps,
                                   const std::vector<RobotAlignment>& aligned) {
  struct Sum {
    Matrix2d information = Matrix2d::Zero();
    Vector2d weighted = Vector2d::Zero();
    uint32_t observations = 0;
  };
  std::map<int, Sum> sums;
  for (size_t m = 0; m < maps.size(); ++m) {
    if (!aligned[m].aligned) continue;
    for (const LandmarkEstimate& l : maps[m].landmarks) {
      Vector2d mean;
      Matrix2d covariance;
      ToMerged(l, aligned[m], mean, covariance);
      const Matrix2d information = (covariance + 1e-12 * Matrix2d::Identity()).inverse();
      Sum& s = sums[l.id];
      s.information += information;
      s.weighted += information * mean;
      s.observations += l.observations;
    }
  }
  std::vector<LandmarkEstimate> fused;
  for (const auto& [id, s] : sums) {
    const Matrix2d covariance = s.information.inverse();
    const Vector2d mean = covariance * s.weighted;
    LandmarkEstimate l;
    l.id = id;
    l.x_m = mean.x();
    l.y_m = mean.y();
    for (int i = 0; i < 4; ++i) l.covariance_m2[i] = covariance(i / 2, i % 2);
    l.observations = s.observations;
    fused.push_back(l);
  }
  return fused;
}

}  // namespace

RobotAlignment AlignLandmarkMap(const std::vector<LandmarkEstimate>& merged, const RobotLandmarkMap& robot,
                                const AlignmentOptions& options) {
  RobotAlignment a;
  a.robot = robot.robot;
  std::map<int, const LandmarkEstimate*> by_id;
  for (const LandmarkEstimate& l : merged) by_id[l.id] = &l;
  std::vector<Pair> pairs;
  for (const LandmarkEstimate& l : robot.landmarks) {
    const auto it = by_id.find(l.id);
    if (it == by_id.end()) continue;
    pairs.push_back({Vector2d(l.x_m, l.y_m), Vector2d(it->second->x_m, it->second->y_m), CovarianceOf(l),
                     CovarianceOf(*it->second)});
  }
  a.shared = static_cast<int>(pairs.size());
  if (a.shared < options.min_shared_landmarks) {
    a.why_apart = std::to_string(a.shared) + " landmarks shared with the merged map, " +
                  std::to_string(options.min_shared_landmarks) + " needed";
    return a;
  }
  std::vector<size_t> inliers = BestHypothesisInliers(pairs, options);
  grid::Pose2 t;
  for (int round = 0; round < 10 && static_cast<int>(inliers.size()) >= options.min_shared_landmarks; ++round) {
    t = FitPairs(pairs, inliers);
    const std::vector<size_t> again = InliersOf(pairs, t, options.inlier_distance_m);
    if (again == inliers) break;
    inliers = again;
  }
  a.inliers = static_cast<int>(inliers.size());
  if (a.inliers < options.min_shared_landmarks) {
    a.why_apart = std::to_string(a.inliers) + " of " + std::to_string(a.shared) +
                  " shared landmarks agree on one alignment, " + std::to_string(options.min_shared_landmarks) +
                  " needed";
    return a;
  }
  a.aligned = true;
  a.robot_in_merged = t;
  double sum_m2 = 0;
  for (size_t k : inliers) sum_m2 += (Apply(t, pairs[k].p) - pairs[k].q).squaredNorm();
  a.rms_m = std::sqrt(sum_m2 / static_cast<double>(inliers.size()));
  FitCovariance(pairs, inliers, t, a.covariance);
  return a;
}

MergedLandmarkMap MergeLandmarkMaps(const std::vector<RobotLandmarkMap>& maps, const AlignmentOptions& options) {
  MergedLandmarkMap out;
  for (const RobotLandmarkMap& m : maps) {
    RobotAlignment a;
    a.robot = m.robot;
    a.why_apart = m.landmarks.empty() ? "no landmarks yet" : "shares too little with the merged map";
    out.alignments.push_back(a);
  }
  const auto reference = std::find_if(maps.begin(), maps.end(), [](const auto& m) { return !m.landmarks.empty(); });
  if (reference == maps.end()) return out;
  RobotAlignment& first = out.alignments[static_cast<size_t>(reference - maps.begin())];
  first.aligned = true;  // the merged frame: identity, exact
  first.why_apart.clear();
  first.shared = first.inliers = static_cast<int>(reference->landmarks.size());
  out.landmarks = Fuse(maps, out.alignments);
  for (bool progress = true; progress;) {
    progress = false;
    for (size_t m = 0; m < maps.size(); ++m) {
      if (out.alignments[m].aligned || maps[m].landmarks.empty()) continue;
      RobotAlignment a = AlignLandmarkMap(out.landmarks, maps[m], options);
      if (!a.aligned) {
        out.alignments[m] = a;
        continue;
      }
      out.alignments[m] = a;
      out.landmarks = Fuse(maps, out.alignments);
      progress = true;
    }
  }
  return out;
}

}  // namespace ddslam::map_merge
