// Our Levenberg-Marquardt (posegraph/pose_graph.hpp) against Ceres on the same graphs: the same
// residual (Eq. 1 of pose_graph.hpp, whitened by the information's Cholesky factor), the same Cauchy
// loss on the closures with the same graduated non-convexity schedule, node 0 held fixed, one
// thread each. Reported: the time of a full solve and the final cost, both evaluated by our
// PoseGraph::Cost so that they compare. The graphs: laps of a 10 m square (a node every metre,
// odometry with seeded noise and a heading bias) with a closure to the first lap at every corner
// ("corners") or at every node ("every node": a small room driven again and again, where nearly
// every search closes).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "ceres_reference.hpp"
#include "posegraph/pose_graph.hpp"

namespace ddslam {
namespace {

posegraph::PoseGraph SquareLaps(int laps, bool closure_at_every_node) {
  const Eigen::Matrix3d odometry = Eigen::Vector3d(400, 400, 2500).asDiagonal();    // 5 cm, 0.02 rad
  const Eigen::Matrix3d closure = Eigen::Vector3d(2500, 2500, 10000).asDiagonal();  // 2 cm, 0.01 rad
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  posegraph::PoseGraph graph;
  grid::Pose2 chained{0, 0, 0};
  graph.AddNode(chained);
  for (int lap = 0; lap < laps; ++lap) {
    for (int i = 0; i < 40; ++i) {
      const grid::Pose2 step{1.0, 0.0, i % 10 == 9 ? M_PI / 2 : 0.0};
      const grid::Pose2 measured{step.x_m + 0.02 * noise(rng), 0.02 * noise(rng),
                                 step.yaw_rad + 0.01 * noise(rng) + 0.01};
      chained = grid::Compose(chained, measured);
      const size_t node = graph.AddNode(chained);
      graph.AddEdge({node - 1, node, measured, odometry, false});
      if (lap > 0 && (closure_at_every_node || i % 10 == 9))
        graph.AddEdge({static_cast<size_t>(i + 1), node, grid::Pose2{}, closure, true});
    }
  }
  return graph;
}

// Our cost of `poses` on `graph`'s edges.
double CostOf(const posegraph::PoseGraph& graph, const std::vector<grid::Pose2>& poses) {
  posegraph::PoseGraph at;
  for (const grid::Pose2& p : poses) at.AddNode(p);
  for (const posegraph::Edge& e : graph.edges()) at.AddEdge(e);
  return at.Cost();
}

void Ours(benchmark::State& state) {
  const posegraph::PoseGraph start = SquareLaps(static_cast<int>(state.range(0)), state.range(1) != 0);
  double cost = 0;
  int iterations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    posegraph::PoseGraph graph = start;
    state.ResumeTiming();
    iterations = graph.Optimize().iterations;
    state.PauseTiming();
    cost = graph.Cost();
    state.ResumeTiming();
  }
  state.counters["nodes"] = static_cast<double>(start.node_count());
  state.counters["edges"] = static_cast<double>(start.edge_count());
  state.counters["final_cost"] = cost;
  state.counters["iterations"] = iterations;
}

void Ceres(benchmark::State& state) {
  const posegraph::PoseGraph start = SquareLaps(static_cast<int>(state.range(0)), state.range(1) != 0);
  double cost = 0;
  int iterations = 0;
  for (auto _ : state) {
    const std::vector<grid::Pose2> solved =
        posegraph::SolveWithCeres(start, posegraph::SolverOptions{}.cauchy_scale, iterations);
    state.PauseTiming();
    cost = CostOf(start, solved);
    state.ResumeTiming();
  }
  state.counters["nodes"] = static_cast<double>(start.node_count());
  state.counters["edges"] = static_cast<double>(start.edge_count());
  state.counters["final_cost"] = cost;
  state.counters["iterations"] = iterations;
}

// {laps, closure at every node}
#define DDSLAM_GRAPHS                                                                                             \
  ->Args({5, 0})->Args({25, 0})->Args({50, 0})->Args({5, 1})->Args({25, 1})->Args({50, 1})->Args({150, 1})->Unit( \
      benchmark::kMillisecond)
BENCHMARK(Ours) DDSLAM_GRAPHS;
BENCHMARK(Ceres) DDSLAM_GRAPHS;

}  // namespace
}  // namespace ddslam

BENCHMARK_MAIN();
