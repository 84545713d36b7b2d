#pragma once
// A sparse 2D pose graph: SE(2) poses as nodes, relative-pose measurements with information
// matrices as edges, solved by Levenberg-Marquardt over Eigen's sparse Cholesky (the loop-closure
// back end). For an edge from node i to node j measuring z (j's pose in i's frame) the error is
//   e_xy  = R_z^T (R_i^T (t_j - t_i) - t_z),   e_yaw = wrap(yaw_j - yaw_i - yaw_z)            (1)
// with the cost sum_k rho(e_k^T Omega_k e_k); rho is the identity, or for a robust edge Cauchy's
//   rho(s) = c^2 log(1 + s / c^2),   weight rho'(s) = 1 / (1 + s / c^2)                     (2)
// so that one false loop closure cannot fold the map (iteratively reweighted: each iteration solves
// the weighted normal equations), with the scale c lowered stage by stage from wide to the target
// (graduated non-convexity, see Optimize). The first node is held fixed (the gauge).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "grid/geometry.hpp"

namespace ddslam::posegraph {

// One relative-pose measurement.
struct Edge {
  size_t from = 0, to = 0;
  grid::Pose2 measured;         // `to` in the frame of `from`
  Eigen::Matrix3d information;  // x, y, yaw; symmetric positive semi-definite
  bool robust = false;          // Cauchy loss, Eq. (2)
};

// The solver's settings.
struct SolverOptions {
  int max_iterations = 50;
  double cauchy_scale = 3.0;         // c of Eq. (2), in standard deviations of the edge
  double relative_tolerance = 1e-9;  // stop when the cost falls by less than this fraction
  double initial_damping = 1e-4;     // Levenberg-Marquardt lambda, relative to H's diagonal
};

// What one Optimize did.
struct SolverSummary {
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
  bool converged = false;
};

class PoseGraph {
 public:
  // Returns the new node's index.
  size_t AddNode(const grid::Pose2& initial);
  // Throws std::invalid_argument for an unknown node, a self edge, a non-finite measurement or an
  // information matrix that is not finite, symmetric and positive semi-definite.
  void AddEdge(const Edge& edge);

  SolverSummary Optimize(const SolverOptions& options = {});

  // The cost of Eq. (1)-(2) at the current poses.
  double Cost(double cauchy_scale = SolverOptions{}.cauchy_scale) const;
  // The robust weight each edge had at the end of the last Optimize (1 for non-robust edges).
  const std::vector<double>& edge_weights() const { return weights_; }

  size_t node_count() const { return poses_.size(); }
  size_t edge_count() const { return edges_.size(); }
  const std::vector<Edge>& edges() const { return edges_; }
  const grid::Pose2& pose(size_t i) const { return poses_.at(i); }
  const std::vector<grid::Pose2>& poses() const { return poses_; }

 private:
  // Eq. (1) and its Jacobians with respect to (x_i, y_i, yaw_i) and (x_j, y_j, yaw_j).
  struct Linearised {
    Eigen::Vector3d error;
    Eigen::Matrix3d d_from, d_to;
  };
  Linearised Linearise(const Edge& edge, const std::vector<grid::Pose2>& poses) const;
  double CostAt(const std::vector<grid::Pose2>& poses, double cauchy_scale) const;
  // The normal equations' sparsity and the factorisation's ordering, built once per Optimize.
  struct Workspace;
  // Levenberg-Marquardt at one Cauchy scale `c`.
  SolverSummary OptimizeAtScale(const SolverOptions& options, double c, int max_iterations, Workspace& workspace);

  std::vector<grid::Pose2> poses_;
  std::vector<Edge> edges_;
  std::vector<double> weights_;
};

}  // namespace ddslam::posegraph
