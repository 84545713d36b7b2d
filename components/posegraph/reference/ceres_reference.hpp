#pragma once
// A reference solver for the pose graph: the same problem solved by Ceres (Debian libceres-dev),
// for the comparison benchmark and the agreement test. Header-only, used only where Ceres is
// found (components/posegraph/CMakeLists.txt).
#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "posegraph/pose_graph.hpp"

namespace ddslam::posegraph {

// Eq. (1) of pose_graph.hpp, whitened: L^T e with information = L L^T.
class RelativePoseResidual {
 public:
  RelativePoseResidual(const grid::Pose2& measured, const Eigen::Matrix3d& information)
      : measured_(measured), sqrt_information_(information.llt().matrixL().transpose()) {}

  template <typename T>
  bool operator()(const T* a, const T* b, T* residual) const {
    using std::cos, std::sin, std::floor;
    const T ca = cos(a[2]), sa = sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    const T in_a_x = ca * dx + sa * dy - measured_.x_m, in_a_y = -sa * dx + ca * dy - measured_.y_m;
    const double cz = std::cos(measured_.yaw_rad), sz = std::sin(measured_.yaw_rad);
    Eigen::Matrix<T, 3, 1> error;
    error(0) = cz * in_a_x + sz * in_a_y;
    error(1) = -sz * in_a_x + cz * in_a_y;
    const T yaw = b[2] - a[2] - measured_.yaw_rad;
    error(2) = yaw - 2 * M_PI * floor((yaw + M_PI) / (2 * M_PI));
    const Eigen::Matrix<T, 3, 1> whitened = sqrt_information_.cast<T>() * error;
    for (int i = 0; i < 3; ++i) residual[i] = whitened(i);
    return true;
  }

 private:
  grid::Pose2 measured_;
  Eigen::Matrix3d sqrt_information_;
};

// The same graduated non-convexity as PoseGraph::Optimize: the scale starts wide enough for every
// closure to count and halves per stage (10 iterations each) down to the target (50 iterations).
inline std::vector<grid::Pose2> SolveWithCeres(const PoseGraph& graph, double cauchy_scale, int& iterations) {
  std::vector<std::array<double, 3>> poses;
  for (const grid::Pose2& p : graph.poses()) poses.push_back({p.x_m, p.y_m, p.yaw_rad});
  double widest_s = 0;
  for (const Edge& e : graph.edges()) {
    if (!e.robust) continue;
    const grid::Pose2 d = grid::Between(grid::Between(graph.pose(e.from), graph.pose(e.to)), e.measured);
    const Eigen::Vector3d error(d.x_m, d.y_m, grid::WrapAngle(d.yaw_rad));
    widest_s = std::max(widest_s, error.dot(e.information * error));
  }
  double c = std::max(cauchy_scale, 2 * std::sqrt(widest_s));
  ceres::Problem problem;
  auto* loss = new ceres::LossFunctionWrapper(new ceres::CauchyLoss(c), ceres::TAKE_OWNERSHIP);
  for (const Edge& e : graph.edges()) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseResidual, 3, 3, 3>(
        new RelativePoseResidual(e.measured, e.information));
    problem.AddResidualBlock(cost, e.robust ? loss : nullptr, poses[e.from].data(), poses[e.to].data());
  }
  problem.SetParameterBlockConstant(poses[0].data());
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.num_threads = 1;
  options.function_tolerance = SolverOptions{}.relative_tolerance;
  iterations = 0;
  while (true) {
    const bool last = c <= cauchy_scale;
    loss->Reset(new ceres::CauchyLoss(c), ceres::TAKE_OWNERSHIP);
    options.max_num_iterations = last ? SolverOptions{}.max_iterations : 10;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    iterations += static_cast<int>(summary.iterations.size()) - 1;
    if (last) break;
    c = std::max(cauchy_scale, c / 2);
  }
  std::vector<grid::Pose2> solved;
  for (const auto& p : poses) solved.push_back({p[0], p[1], grid::WrapAngle(p[2])});
  return solved;
}

}  // namespace ddslam::posegraph
