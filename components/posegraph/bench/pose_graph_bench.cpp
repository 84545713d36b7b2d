// Pose graph solve time against the graph's size: laps of a 10 m square, a node every metre, odometry
// edges with seeded noise and a heading bias, and at every lap's corners a robust closure to the
// same corner of the first lap (the loop-closure back end's typical shape: a chain plus closures).
#include <benchmark/benchmark.h>

#include <random>

#include "posegraph/pose_graph.hpp"

namespace ddslam {
namespace {

void SquareLaps(benchmark::State& state) {
  const int laps = static_cast<int>(state.range(0));
  const Eigen::Matrix3d odometry = Eigen::Vector3d(400, 400, 2500).asDiagonal();    // 5 cm, 0.02 rad
  const Eigen::Matrix3d closure = Eigen::Vector3d(2500, 2500, 10000).asDiagonal();  // 2 cm, 0.01 rad
  size_t edges = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::mt19937_64 rng(1);
    std::normal_distribution<double> noise(0.0, 1.0);
    posegraph::PoseGraph graph;
    grid::Pose2 truth{0, 0, 0}, chained = truth;
    graph.AddNode(chained);
    for (int lap = 0; lap < laps; ++lap) {
      for (int i = 0; i < 40; ++i) {
        const grid::Pose2 step{1.0, 0.0, i % 10 == 9 ? M_PI / 2 : 0.0};
        truth = grid::Compose(truth, step);
        const grid::Pose2 measured{step.x_m + 0.02 * noise(rng), 0.02 * noise(rng),
                                   step.yaw_rad + 0.01 * noise(rng) + 0.01};
        chained = grid::Compose(chained, measured);
        const size_t node = graph.AddNode(chained);
        graph.AddEdge({node - 1, node, measured, odometry, false});
        if (lap > 0 && i % 10 == 9) graph.AddEdge({static_cast<size_t>(i + 1), node, grid::Pose2{}, closure, true});
      }
    }
    edges = graph.edge_count();
    state.ResumeTiming();
    benchmark::DoNotOptimize(graph.Optimize());
  }
  state.counters["nodes"] = 40.0 * laps + 1;
  state.counters["edges"] = static_cast<double>(edges);
}

BENCHMARK(SquareLaps)->Arg(5)->Arg(25)->Arg(50)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ddslam

BENCHMARK_MAIN();
