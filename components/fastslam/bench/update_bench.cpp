// One FastSLAM step (odometry prediction + the observations of that step + resampling when Neff
// < M/2) for M particles and N landmarks already in the map (shared by all particles at the start,
// as after a resampling), with 1 or 5 observations per step. Reports the median and p99 step time
// and the peak RSS; time should grow with log N (the landmark trie's depth), not with N.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "fastslam/fast_slam.hpp"

namespace {

using namespace ddslam;

void Step(benchmark::State& state) {
  const int particles = static_cast<int>(state.range(0));
  const int landmarks = static_cast<int>(state.range(1));
  const int per_step = static_cast<int>(state.range(2));
  fastslam::FastSlamConfig config;
  config.particles = particles;
  config.alphas = {0.001, 0.001, 0.001, 0.001};
  config.range_variance_m2 = 0.01;
  config.bearing_variance_rad2 = 0.001;
  fastslam::FastSlam slam(config);
  // N landmarks on a grid 1 m apart around the origin, known to every particle.
  const int side = static_cast<int>(std::ceil(std::sqrt(landmarks)));
  std::vector<Eigen::Vector2d> world;
  fastslam::LandmarkMap known;
  for (int i = 0; i < landmarks; ++i) {
    world.emplace_back(i % side - side / 2.0, i / side - side / 2.0);
    fastslam::LandmarkEstimate e;
    e.mean = world.back();
    e.covariance = Eigen::Matrix2d::Identity() * 0.01;
    known.Set(static_cast<uint32_t>(i), e);
  }
  slam.set_initial_landmarks(known);
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<int> pick(0, landmarks - 1);
  std::normal_distribution<double> noise(0.0, 0.02);
  grid::Pose2 truth{0, 0, 0};
  slam.Predict(truth);
  std::vector<double> step_ms;
  for (auto _ : state) {
    truth = grid::Compose(truth, {0.05, 0.0, 0.02});
    std::vector<fastslam::Observation> z;
    for (int k = 0; k < per_step; ++k) {
      const int id = pick(rng);
      const Eigen::Vector2d h = fastslam::PredictMeasurement(truth, world[static_cast<size_t>(id)]);
      z.push_back({static_cast<uint32_t>(id), std::max(0.05, h(0) + noise(rng)), grid::WrapAngle(h(1) + noise(rng))});
    }
    const auto start = std::chrono::steady_clock::now();
    slam.Predict(truth);
    slam.Update(z);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(ms / 1e3);
    step_ms.push_back(ms);
  }
  std::sort(step_ms.begin(), step_ms.end());
  state.counters["median_ms"] = step_ms[step_ms.size() / 2];
  state.counters["p99_ms"] = step_ms[std::min(step_ms.size() - 1, step_ms.size() * 99 / 100)];
  state.counters["resamples"] = static_cast<double>(slam.resample_count());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}

BENCHMARK(Step)
    ->ArgsProduct({{30, 100, 1000, 10000}, {15, 100, 1000}, {1, 5}})
    ->ArgNames({"M", "N", "obs"})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

}  // namespace

BENCHMARK_MAIN();
