// Our solver against an independent one: Ceres, on the same cost (reference/ceres_reference.hpp),
// reaches the same poses from the same start, with and without a false closure.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ceres_reference.hpp"
#include "posegraph/pose_graph.hpp"

namespace ddslam::posegraph {
namespace {

// `laps` times around a 6 m square (a node every metre), odometry with seeded noise and a heading
// bias, a closure to the first lap at every corner of the later laps; optionally one false closure
// across the square.
PoseGraph Laps(int laps, bool false_closure) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::Matrix3d odometry = Eigen::Vector3d(400, 400, 2500).asDiagonal();
  const Eigen::Matrix3d closure = Eigen::Vector3d(2500, 2500, 10000).asDiagonal();
  PoseGraph graph;
  grid::Pose2 chained{0, 0, 0};
  graph.AddNode(chained);
  for (int lap = 0; lap < laps; ++lap) {
    for (int i = 0; i < 24; ++i) {
      const grid::Pose2 measured{1.0 + 0.02 * noise(rng), 0.02 * noise(rng),
                                 (i % 6 == 5 ? M_PI / 2 : 0.0) + 0.01 * noise(rng) + 0.01};
      chained = grid::Compose(chained, measured);
      const size_t node = graph.AddNode(chained);
      graph.AddEdge({node - 1, node, measured, odometry, false});
      if (lap > 0 && i % 6 == 5) graph.AddEdge({static_cast<size_t>(i + 1), node, grid::Pose2{}, closure, true});
    }
  }
  if (false_closure) graph.AddEdge({3, 15, grid::Pose2{1.0, 0.0, 0.0}, closure, true});
  return graph;
}

// Both solve `start`; returns our solution.
PoseGraph ExpectSameSolution(const PoseGraph& start) {
  PoseGraph ours = start;
  ours.Optimize();
  int ceres_iterations = 0;
  const std::vector<grid::Pose2> reference = SolveWithCeres(start, SolverOptions{}.cauchy_scale, ceres_iterations);
  EXPECT_EQ(reference.size(), ours.node_count());
  if (reference.size() != ours.node_count()) return ours;
  double worst_m = 0, worst_rad = 0;
  for (size_t i = 0; i < reference.size(); ++i) {
    worst_m = std::max(worst_m, std::hypot(ours.pose(i).x_m - reference[i].x_m, ours.pose(i).y_m - reference[i].y_m));
    worst_rad = std::max(worst_rad, std::abs(grid::WrapAngle(ours.pose(i).yaw_rad - reference[i].yaw_rad)));
  }
  PoseGraph at_reference;
  for (const grid::Pose2& p : reference) at_reference.AddNode(p);
  for (const Edge& e : start.edges()) at_reference.AddEdge(e);
  std::printf("%zu nodes, %zu edges: cost %.6f ours, %.6f Ceres (from %.1f); poses within %.2e m, %.2e rad\n",
              start.node_count(), start.edge_count(), ours.Cost(), at_reference.Cost(), start.Cost(), worst_m,
              worst_rad);
  EXPECT_LT(ours.Cost(), 0.2 * start.Cost());  // the problem is not solved at the start
  EXPECT_NEAR(ours.Cost(), at_reference.Cost(), 1e-6 * at_reference.Cost() + 1e-9);
  EXPECT_LT(worst_m, 1e-4);
  EXPECT_LT(worst_rad, 1e-5);
  return ours;
}

TEST(PoseGraphAgainstCeres, TheSameGraphGivesTheSamePoses) { ExpectSameSolution(Laps(4, false)); }

TEST(PoseGraphAgainstCeres, AFalseClosureIsRejectedTheSameWay) {
  const PoseGraph ours = ExpectSameSolution(Laps(4, true));
  EXPECT_LT(ours.edge_weights().back(), 0.01);  // the false closure, all but ignored
}

}  // namespace
}  // namespace ddslam::posegraph
