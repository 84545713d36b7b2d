// One tinySLAM scan update (Monte-Carlo match + insertion) on a 4000 x 4000 map, for a 682-beam
// URG-04LX-like scan (240 degrees) and a 1081-beam UTM-30LX-like scan (270 degrees), along a path
// through the synthetic room. Peak memory is reported as a counter.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>

#include "synthetic_world.hpp"
#include "tinyslam/tiny_slam.hpp"

namespace {

using namespace ddslam;

void ScanUpdate(benchmark::State& state) {
  const int beams = static_cast<int>(state.range(0));
  const double fov = (beams == 682 ? 240.0 : 270.0) * M_PI / 180.0;
  const auto world = tinyslam::testing::Room();
  // 120 poses along a loop in the room, with scans precomputed.
  std::vector<grid::Pose2> path;
  std::vector<tinyslam::Scan> scans;
  for (int i = 0; i < 120; ++i) {
    const double t = i * 2 * M_PI / 120;
    path.push_back({4.0 + 2.0 * std::cos(t), 3.0 + 1.2 * std::sin(t), t + M_PI / 2});
    scans.push_back(world.ScanFrom(path.back(), beams, fov, 30.0));
  }
  tinyslam::TinySlamConfig config;
  config.odometry_fusion.enabled = state.range(1) != 0;  // the baseline: the matcher alone
  config.map.growable = false;
  config.map.initial_size_m = 4000 * config.map.resolution_m;  // 4000 x 4000 cells
  tinyslam::TinySlam slam(config);
  slam.AddScan(scans[0], path[0]);
  size_t i = 1;
  double iterations = 0;
  for (auto _ : state) {
    // Odometry with a small error, so the matcher has something to correct.
    const grid::Pose2 odom = grid::Compose(path[i % path.size()], {0.02, -0.01, 0.005});
    const auto update = slam.AddScan(scans[i % scans.size()], odom);
    iterations += update.iterations;
    benchmark::DoNotOptimize(update);
    ++i;
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  state.counters["match_iterations"] = iterations / static_cast<double>(i - 1);
  state.counters["map_MB"] = static_cast<double>(slam.map()->MemoryBytes()) / 1e6;
}

// Args: beams, odometry fusion (1: on, the default; 0: the matcher alone, the baseline).
BENCHMARK(ScanUpdate)->Args({682, 1})->Args({1081, 1})->Args({1081, 0})->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
