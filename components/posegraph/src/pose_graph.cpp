// Levenberg-Marquardt over a sparse 2D pose graph (see pose_graph.hpp).
#include "posegraph/pose_graph.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ddslam::posegraph {
namespace {

// s = e^T Omega e of one edge, and its robust weight, Eq. (2).
double Squared(const Eigen::Vector3d& e, const Eigen::Matrix3d& information) { return e.dot(information * e); }
double RobustCost(double s, double c) { return c * c * std::log1p(s / (c * c)); }
double RobustWeight(double s, double c) { return 1.0 / (1.0 + s / (c * c)); }

}  // namespace

size_t PoseGraph::AddNode(const grid::Pose2& initial) {
  if (!std::isfinite(initial.x_m) || !std::isfinite(initial.y_m) || !std::isfinite(initial.yaw_rad)) {
    throw std::invalid_argument("pose graph: node " + std::to_string(poses_.size()) + " has a non-finite pose");
  }
  poses_.push_back(initial);
  return poses_.size() - 1;
}

void PoseGraph::AddEdge(const Edge& edge) {
  const std::string name = "pose graph: edge " + std::to_string(edge.from) + " -> " + std::to_string(edge.to);
  if (edge.from >= poses_.size() || edge.to >= poses_.size()) throw std::invalid_argument(name + ": unknown node");
  if (edge.from == edge.to) throw std::invalid_argument(name + ": an edge from a node to itself");
  if (!std::isfinite(edge.measured.x_m) || !std::isfinite(edge.measured.y_m) || !std::isfinite(edge.measured.yaw_rad)) {
    throw std::invalid_argument(name + ": a non-finite measurement");
  }
  if (!edge.information.allFinite() || !edge.information.isApprox(edge.information.transpose(), 1e-9) ||
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(edge.information).eigenvalues().minCoeff() <
          -1e-9 * edge.information.norm()) {
    throw std::invalid_argument(name + ": the information matrix is not finite, symmetric and positive semi-definite");
  }
  edges_.push_back(edge);
  weights_.push_back(1.0);
}

PoseGraph::Linearised PoseGraph::Linearise(const Edge& edge, const std::vector<grid::Pose2>& poses) const {
  const grid::Pose2& a = poses[edge.from];
  const grid::Pose2& b = poses[edge.to];
  const double ca = std::cos(a.yaw_rad), sa = std::sin(a.yaw_rad);
  const double cz = std::cos(edge.measured.yaw_rad), sz = std::sin(edge.measured.yaw_rad);
  const Eigen::Matrix2d rotation_a_t = (Eigen::Matrix2d() << ca, sa, -sa, ca).finished();
  const Eigen::Matrix2d rotation_z_t = (Eigen::Matrix2d() << cz, sz, -sz, cz).finished();
  const Eigen::Matrix2d d_rotation_a_t = (Eigen::Matrix2d() << -sa, ca, -ca, -sa).finished();  // d R_a^T / d yaw_a
  const Eigen::Vector2d d(b.x_m - a.x_m, b.y_m - a.y_m);
  const Eigen::Vector2d t_z(edge.measured.x_m, edge.measured.y_m);
  Linearised l;
  l.error.head<2>() = rotation_z_t * (rotation_a_t * d - t_z);
  l.error(2) = grid::WrapAngle(b.yaw_rad - a.yaw_rad - edge.measured.yaw_rad);
  l.d_from.setZero();
  l.d_to.setZero();
  l.d_from.block<2, 2>(0, 0) = -rotation_z_t * rotation_a_t;
  l.d_from.block<2, 1>(0, 2) = rotation_z_t * d_rotation_a_t * d;
  l.d_from(2, 2) = -1;
  l.d_to.block<2, 2>(0, 0) = rotation_z_t * rotation_a_t;
  l.d_to(2, 2) = 1;
  return l;
}

double PoseGraph::CostAt(const std::vector<grid::Pose2>& poses, double cauchy_scale) const {
  double cost = 0;
  for (const Edge& edge : edges_) {
    const double s = Squared(Linearise(edge, poses).error, edge.information);
    cost += edge.robust ? RobustCost(s, cauchy_scale) : s;
  }
  return cost;
}

double PoseGraph::Cost(double cauchy_scale) const { return CostAt(poses_, cauchy_scale); }

// The normal equations' sparsity, fixed for one Optimize: the unknowns are nodes 1..n-1 (node 0 is
// the gauge), three each, and every edge adds a full 3 x 3 block for each pair of its non-gauge
// nodes. Built once, so each iteration adds into the stored values instead of sorting triplets
// again, and the fill-reducing ordering is computed once for every stage.
struct PoseGraph::Workspace {
  Eigen::SparseMatrix<double> hessian;
  // Per edge, per (p, q) in {from, to}^2: where the block's column c starts in the value array
  // (its 3 rows follow), or -1 when a node is the gauge.
  std::vector<std::array<std::array<int, 3>, 4>> block_starts;
  std::vector<int> diagonal;           // the value index of each unknown's diagonal entry
  Eigen::SparseMatrix<double> damped;  // the hessian's pattern, the values damped
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;

  Workspace(const std::vector<Edge>& edges, int unknowns) {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(edges.size() * 36 + static_cast<size_t>(unknowns));
    for (int i = 0; i < unknowns; ++i) triplets.emplace_back(i, i, 0.0);
    for (const Edge& edge : edges) {
      for (const size_t a : {edge.from, edge.to}) {
        for (const size_t b : {edge.from, edge.to}) {
          if (a == 0 || b == 0) continue;
          for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c)
              triplets.emplace_back(3 * static_cast<int>(a - 1) + r, 3 * static_cast<int>(b - 1) + c, 0.0);
          }
        }
      }
    }
    hessian.resize(unknowns, unknowns);
    hessian.setFromTriplets(triplets.begin(), triplets.end());
    hessian.makeCompressed();
    const auto index_of = [&](int row, int col) {
      const int* rows = hessian.innerIndexPtr();
      const int* found =
          std::lower_bound(rows + hessian.outerIndexPtr()[col], rows + hessian.outerIndexPtr()[col + 1], row);
      return static_cast<int>(found - rows);
    };
    block_starts.resize(edges.size());
    for (size_t k = 0; k < edges.size(); ++k) {
      const size_t nodes[2] = {edges[k].from, edges[k].to};
      for (int p = 0; p < 2; ++p) {
        for (int q = 0; q < 2; ++q) {
          for (int c = 0; c < 3; ++c) {
            block_starts[k][static_cast<size_t>(2 * p + q)][static_cast<size_t>(c)] =
                nodes[p] == 0 || nodes[q] == 0
                    ? -1
                    : index_of(3 * static_cast<int>(nodes[p] - 1), 3 * static_cast<int>(nodes[q] - 1) + c);
          }
        }
      }
    }
    diagonal.resize(static_cast<size_t>(unknowns));
    for (int i = 0; i < unknowns; ++i) diagonal[static_cast<size_t>(i)] = index_of(i, i);
    damped = hessian;
    solver.analyzePattern(damped);
  }
};

SolverSummary PoseGraph::Optimize(const SolverOptions& options) {
  // Graduated non-convexity: a robust closure far from the dead-reckoned estimate (metres of drift
  // against centimetres of closure sigma) would get no weight at the target scale from the start.
  // The scale starts wide enough for every robust edge to count (the loss almost quadratic), and
  // halves per stage down to the target: the consistent closures pull the graph together first,
  // and the one that contradicts them ends with a large error and no weight.
  double widest_s = 0;
  for (const Edge& edge : edges_) {
    if (edge.robust) widest_s = std::max(widest_s, Squared(Linearise(edge, poses_).error, edge.information));
  }
  SolverSummary summary;
  summary.initial_cost = CostAt(poses_, options.cauchy_scale);
  if (poses_.size() < 2 || edges_.empty()) {
    summary.final_cost = summary.initial_cost;
    summary.converged = true;
    return summary;
  }
  Workspace workspace(edges_, 3 * static_cast<int>(poses_.size() - 1));
  for (double c = std::max(options.cauchy_scale, 2 * std::sqrt(widest_s)); c > options.cauchy_scale;) {
    const SolverSummary stage = OptimizeAtScale(options, c, 10, workspace);
    summary.iterations += stage.iterations;
    c = std::max(options.cauchy_scale, c / 2);
    if (c == options.cauchy_scale) break;
  }
  const SolverSummary last = OptimizeAtScale(options, options.cauchy_scale, options.max_iterations, workspace);
  summary.iterations += last.iterations;
  summary.final_cost = last.final_cost;
  summary.converged = last.converged;
  return summary;
}

SolverSummary PoseGraph::OptimizeAtScale(const SolverOptions& options, double c, int max_iterations,
                                         Workspace& normal) {
  SolverSummary summary;
  summary.initial_cost = summary.final_cost = CostAt(poses_, c);
  const int unknowns = 3 * static_cast<int>(poses_.size() - 1);
  double* values = normal.hessian.valuePtr();
  double damping = options.initial_damping;
  double cost_before = summary.initial_cost;
  for (summary.iterations = 0; summary.iterations < max_iterations;) {
    std::fill(values, values + normal.hessian.nonZeros(), 0.0);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(unknowns);
    for (size_t k = 0; k < edges_.size(); ++k) {
      const Edge& edge = edges_[k];
      const Linearised l = Linearise(edge, poses_);
      const double s = Squared(l.error, edge.information);
      weights_[k] = edge.robust ? RobustWeight(s, c) : 1.0;
      const Eigen::Matrix3d omega = weights_[k] * edge.information;
      const size_t nodes[2] = {edge.from, edge.to};
      const Eigen::Matrix3d* jacobians[2] = {&l.d_from, &l.d_to};
      for (int p = 0; p < 2; ++p) {
        if (nodes[p] == 0) continue;
        const Eigen::Matrix3d weighted = jacobians[p]->transpose() * omega;  // J_p^T Omega
        gradient.segment<3>(3 * static_cast<Eigen::Index>(nodes[p] - 1)) += weighted * l.error;
        for (int q = 0; q < 2; ++q) {
          if (nodes[q] == 0) continue;
          const Eigen::Matrix3d block = weighted * *jacobians[q];
          const std::array<int, 3>& starts = normal.block_starts[k][static_cast<size_t>(2 * p + q)];
          for (int col = 0; col < 3; ++col) {
            double* column = values + starts[static_cast<size_t>(col)];
            for (int r = 0; r < 3; ++r) column[r] += block(r, col);
          }
        }
      }
    }
    bool improved = false;
    // Levenberg-Marquardt: raise the damping until a step lowers the cost.
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      double* damped_values = normal.damped.valuePtr();
      std::copy(values, values + normal.hessian.nonZeros(), damped_values);
      for (const int i : normal.diagonal) damped_values[i] += damping * (values[i] + 1e-9);
      normal.solver.factorize(normal.damped);
      if (normal.solver.info() != Eigen::Success) {
        damping *= 10;
        continue;
      }
      const Eigen::VectorXd step = normal.solver.solve(-gradient);
      std::vector<grid::Pose2> trial = poses_;
      for (size_t n = 1; n < trial.size(); ++n) {
        const Eigen::Index at = 3 * static_cast<Eigen::Index>(n - 1);
        trial[n].x_m += step(at);
        trial[n].y_m += step(at + 1);
        trial[n].yaw_rad = grid::WrapAngle(trial[n].yaw_rad + step(at + 2));
      }
      const double cost_after = CostAt(trial, c);
      if (cost_after <= cost_before) {
        poses_.swap(trial);
        damping = std::max(damping / 10, 1e-12);
        improved = true;
        ++summary.iterations;
        summary.final_cost = cost_after;
        const bool converged =
            cost_before - cost_after <= options.relative_tolerance * cost_before || cost_after < 1e-20;
        cost_before = cost_after;
        if (converged) {
          summary.converged = true;
          return summary;
        }
      } else {
        damping *= 10;
      }
    }
    if (!improved) {  // no step lowers the cost: a minimum, as far as the damping can tell
      summary.converged = true;
      return summary;
    }
  }
  return summary;
}

}  // namespace ddslam::posegraph
