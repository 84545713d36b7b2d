// The pose graph: exact measurements are met exactly, a loop closure pulls a drifted loop back onto
// the truth, and with the robust loss a false closure barely moves it (without it, the map folds).
#include "posegraph/pose_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace ddslam::posegraph {
namespace {

Eigen::Matrix3d Information(double sigma_xy_m, double sigma_yaw_rad) {
  return Eigen::Vector3d(1 / (sigma_xy_m * sigma_xy_m), 1 / (sigma_xy_m * sigma_xy_m),
                         1 / (sigma_yaw_rad * sigma_yaw_rad))
      .asDiagonal();
}

// A square loop, 10 m a side, a node every metre, ending where it started.
std::vector<grid::Pose2> SquareLoop() {
  std::vector<grid::Pose2> truth;
  grid::Pose2 p{0, 0, 0};
  for (int side = 0; side < 4; ++side) {
    for (int i = 0; i < 10; ++i) {
      truth.push_back(p);
      p = grid::Compose(p, {1.0, 0.0, i == 9 ? M_PI / 2 : 0.0});
    }
  }
  truth.push_back(p);  // node 40: back at the start
  return truth;
}

double MaxError(const std::vector<grid::Pose2>& a, const std::vector<grid::Pose2>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::hypot(a[i].x_m - b[i].x_m, a[i].y_m - b[i].y_m));
  return worst;
}

// The loop with odometry edges corrupted by seeded noise and a heading bias; nodes initialised by
// chaining them (dead reckoning).
PoseGraph DriftedLoop(const std::vector<grid::Pose2>& truth, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  PoseGraph graph;
  graph.AddNode(truth[0]);
  grid::Pose2 chained = truth[0];
  for (size_t i = 1; i < truth.size(); ++i) {
    grid::Pose2 step = grid::Between(truth[i - 1], truth[i]);
    step.x_m += 0.02 * noise(rng);
    step.y_m += 0.02 * noise(rng);
    step.yaw_rad += 0.01 * noise(rng) + 0.01;  // 0.01 rad per metre of bias
    chained = grid::Compose(chained, step);
    graph.AddNode(chained);
    graph.AddEdge({i - 1, i, step, Information(0.05, 0.02), false});
  }
  return graph;
}

TEST(PoseGraph, ExactMeasurementsAreMetExactly) {
  const std::vector<grid::Pose2> truth = SquareLoop();
  PoseGraph graph;
  for (const grid::Pose2& p : truth) graph.AddNode({p.x_m + 0.3, p.y_m - 0.2, p.yaw_rad + 0.1});
  // Node 0 is the gauge: put it at the truth, every other node starts off.
  PoseGraph anchored;
  anchored.AddNode(truth[0]);
  for (size_t i = 1; i < truth.size(); ++i) anchored.AddNode(graph.pose(i));
  for (size_t i = 1; i < truth.size(); ++i) {
    anchored.AddEdge({i - 1, i, grid::Between(truth[i - 1], truth[i]), Information(0.05, 0.02), false});
  }
  anchored.AddEdge({0, 40, grid::Between(truth[0], truth[40]), Information(0.05, 0.02), true});
  const SolverSummary s = anchored.Optimize();
  EXPECT_TRUE(s.converged);
  EXPECT_GT(s.initial_cost, 1.0);
  EXPECT_LT(s.final_cost, 1e-12);
  EXPECT_LT(MaxError(anchored.poses(), truth), 1e-6);
}

TEST(PoseGraph, ALoopClosurePullsTheDriftedLoopOntoTheTruth) {
  const std::vector<grid::Pose2> truth = SquareLoop();
  PoseGraph graph = DriftedLoop(truth, 1);
  const double drifted = MaxError(graph.poses(), truth);
  // The closure: node 40 is node 0, measured well.
  graph.AddEdge({0, 40, grid::Pose2{}, Information(0.02, 0.01), true});
  const SolverSummary s = graph.Optimize();
  EXPECT_TRUE(s.converged);
  EXPECT_LT(s.final_cost, s.initial_cost);
  const double closed = MaxError(graph.poses(), truth);
  EXPECT_GT(drifted, 1.5);           // dead reckoning around the square
  EXPECT_LT(closed, 0.3 * drifted);  // the closure spreads the error around the loop
  EXPECT_LT(std::hypot(graph.pose(40).x_m, graph.pose(40).y_m), 0.05);
  EXPECT_NEAR(graph.edge_weights().back(), 1.0, 0.2);  // a consistent closure keeps its weight
}

TEST(PoseGraph, TheRobustLossKeepsAFalseClosureFromFoldingTheMap) {
  const std::vector<grid::Pose2> truth = SquareLoop();
  const auto solve = [&](bool robust) {
    PoseGraph graph = DriftedLoop(truth, 2);
    graph.AddEdge({0, 40, grid::Pose2{}, Information(0.02, 0.01), true});  // the true closure
    // A false closure: node 20 (the far corner) "seen" 1 m from node 5.
    graph.AddEdge({5, 20, grid::Pose2{1.0, 0.0, 0.0}, Information(0.02, 0.01), robust});
    graph.Optimize();
    return graph;
  };
  const PoseGraph robust = solve(true);
  const PoseGraph plain = solve(false);
  EXPECT_LT(MaxError(robust.poses(), truth), 0.5);
  EXPECT_GT(MaxError(plain.poses(), truth), 3.0);  // folded: the far corner pulled across the square
  EXPECT_LT(robust.edge_weights().back(), 0.01);   // the false closure is all but ignored
  EXPECT_GT(robust.edge_weights()[robust.edge_count() - 2], 0.5);
}

TEST(PoseGraph, BadEdgesAreRefusedWithTheReason) {
  PoseGraph graph;
  graph.AddNode({0, 0, 0});
  graph.AddNode({1, 0, 0});
  const auto refuses = [&](const Edge& e, const std::string& why) {
    try {
      graph.AddEdge(e);
      ADD_FAILURE() << "accepted an edge that should say: " << why;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(why), std::string::npos) << error.what();
    }
  };
  const Eigen::Matrix3d ok = Information(0.1, 0.1);
  refuses({0, 2, {}, ok, false}, "unknown node");
  refuses({1, 1, {}, ok, false}, "to itself");
  refuses({0, 1, {NAN, 0, 0}, ok, false}, "non-finite measurement");
  Eigen::Matrix3d negative = ok;
  negative(2, 2) = -1;
  refuses({0, 1, {}, negative, false}, "positive semi-definite");
  Eigen::Matrix3d asymmetric = ok;
  asymmetric(0, 1) = 5;
  refuses({0, 1, {}, asymmetric, false}, "symmetric");
  EXPECT_THROW(graph.AddNode({0, INFINITY, 0}), std::invalid_argument);
  EXPECT_EQ(graph.edge_count(), 0u);
  EXPECT_EQ(graph.node_count(), 2u);
}

}  // namespace
}  // namespace ddslam::posegraph
