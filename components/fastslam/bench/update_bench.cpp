// One FastSLAM step (odometry prediction + the observations of that step + resampling when Neff
// < M/2) for M particles and N landmarks already in the map (shared by all particles at the start,
// as after a resampling), with 1 or 5 observations per step. Reports the median and p99 step time
// and the peak RSS; time should grow with log N (the landmark trie's depth), not with N.
// GridScan: one scan into every particle's occupancy grid (90 beams in a 10 m x 10 m box, 0.05 m
// cells) with resampling every few scans, as on a robot; median and p99 per scan, the tiles each
// particle holds alone (copy-on-write), and the peak RSS.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "fastslam/fast_slam.hpp"

namespace {

using namespace ddslam;

// M particles, little motion noise, Q for 0.1 m and 0.03 rad.
fastslam::FastSlamConfig BenchConfig(int particles) {
  fastslam::FastSlamConfig config;
  config.particles = particles;
  config.alphas = {0.001, 0.001, 0.001, 0.001};
  config.range_variance_m2 = 0.01;
  config.bearing_variance_rad2 = 0.001;
  return config;
}

// One Predict + Update, timed: the benchmark's manual time and the per-step list.
void TimedStep(benchmark::State& state, fastslam::FastSlam& slam, const grid::Pose2& odometry,
               const std::vector<fastslam::Observation>& z, std::vector<double>& step_ms) {
  const auto start = std::chrono::steady_clock::now();
  slam.Predict(odometry);
  slam.Update(z);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  state.SetIterationTime(ms / 1e3);
  step_ms.push_back(ms);
}

// The median and p99 step time as counters.
void ReportSteps(benchmark::State& state, std::vector<double>& step_ms) {
  std::sort(step_ms.begin(), step_ms.end());
  state.counters["median_ms"] = step_ms[step_ms.size() / 2];
  state.counters["p99_ms"] = step_ms[std::min(step_ms.size() - 1, step_ms.size() * 99 / 100)];
}

void Step(benchmark::State& state) {
  const int particles = static_cast<int>(state.range(0));
  const int landmarks = static_cast<int>(state.range(1));
  const int per_step = static_cast<int>(state.range(2));
  fastslam::FastSlamConfig config = BenchConfig(particles);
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
    TimedStep(state, slam, truth, z, step_ms);
  }
  ReportSteps(state, step_ms);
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

// Unknown association (association ml, existence counters on): M particles, N landmarks 1 m apart
// on a grid already mapped (keys by cell), 5 sightings a frame of landmarks within 4 m of the robot
// driving a slow circle, FastSLAM 1.0 or 2.0 (proposal 1 / 2). The search per sighting looks only at
// the cells near it, so the time should not grow with N (target: 100 x 1000 under 2 ms a frame).
void MlStep(benchmark::State& state) {
  fastslam::FastSlamConfig config = BenchConfig(static_cast<int>(state.range(0)));
  const int landmarks = static_cast<int>(state.range(1));
  config.proposal = state.range(2) == 2 ? fastslam::Proposal::kFastSlam2 : fastslam::Proposal::kFastSlam1;
  config.association = fastslam::Association::kMaximumLikelihood;
  fastslam::FastSlam slam(config);
  const int side = static_cast<int>(std::ceil(std::sqrt(landmarks)));
  std::vector<Eigen::Vector2d> world;
  fastslam::LandmarkMap known;
  for (int i = 0; i < landmarks; ++i) {
    world.emplace_back(i % side - side / 2.0 + 0.5, i / side - side / 2.0 + 0.5);
    fastslam::LandmarkEstimate e;
    e.mean = world.back();
    e.covariance = Eigen::Matrix2d::Identity() * 0.01;
    e.label = i;
    e.label_votes = 1;
    e.existence = 50;
    known.Set(*slam.landmark_keys().FreeKey(known, e.mean), e);
  }
  slam.set_initial_landmarks(known);
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 0.02);
  grid::Pose2 truth{0, 0, 0};
  slam.set_initial_pose(truth);
  slam.Predict(truth);
  std::vector<double> step_ms;
  for (auto _ : state) {
    truth = grid::Compose(truth, {0.05, 0.0, 0.02});
    std::vector<size_t> near;
    for (size_t i = 0; i < world.size(); ++i) {
      if ((world[i] - Eigen::Vector2d(truth.x_m, truth.y_m)).norm() < 4.0) near.push_back(i);
    }
    std::shuffle(near.begin(), near.end(), rng);
    std::vector<fastslam::Observation> z;
    for (size_t k = 0; k < std::min<size_t>(5, near.size()); ++k) {
      const Eigen::Vector2d h = fastslam::PredictMeasurement(truth, world[near[k]]);
      z.push_back(
          {static_cast<uint32_t>(near[k]), std::max(0.05, h(0) + noise(rng)), grid::WrapAngle(h(1) + noise(rng))});
    }
    TimedStep(state, slam, truth, z, step_ms);
  }
  ReportSteps(state, step_ms);
  const auto& a = slam.association_stats();
  state.counters["wrong_pct"] =
      a.associated ? 100.0 * static_cast<double>(a.label_mismatches) / static_cast<double>(a.associated) : 0.0;
  state.counters["new_landmarks"] = static_cast<double>(a.new_landmarks);
  state.counters["landmarks"] = static_cast<double>(slam.best().landmarks.size());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}

// 300 frames each (one lap and a fifth of the circle), so that every run does the same work.
BENCHMARK(MlStep)
    ->ArgsProduct({{10, 100}, {100, 1000, 10000}, {1, 2}})
    ->ArgNames({"M", "N", "proposal"})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(300);

// Distance from (x, y) inside the box [-5, 5]^2 to its wall along yaw.
double BoxRange(double x, double y, double yaw) {
  const double dx = std::cos(yaw), dy = std::sin(yaw);
  const double tx = dx > 0 ? (5 - x) / dx : dx < 0 ? (-5 - x) / dx : 1e9;
  const double ty = dy > 0 ? (5 - y) / dy : dy < 0 ? (-5 - y) / dy : 1e9;
  return std::min(tx, ty);
}

void GridScan(benchmark::State& state) {
  fastslam::FastSlamConfig config;
  config.particles = static_cast<int>(state.range(0));
  config.alphas = {0.01, 0.01, 0.01, 0.01};
  config.range_variance_m2 = 0.01;
  config.bearing_variance_rad2 = 0.001;
  config.grid.enabled = true;
  config.grid.resolution_m = 0.05;
  config.grid.size_m = 20;
  config.grid.beams = 90;
  fastslam::FastSlam slam(config);
  grid::Pose2 truth{-3, -3, 0};
  slam.set_initial_pose(truth);
  slam.Predict(truth);
  std::vector<double> scan_ms;
  int step = 0;
  for (auto _ : state) {
    truth = grid::Compose(truth, {0.08, 0.0, 0.03});  // a slow circle inside the box
    slam.Predict(truth);
    if (++step % 5 == 0) slam.Update({{1, 2.0, 0.1 * std::sin(step)}});  // weights move: resampling happens
    fastslam::LaserRays rays;
    for (int i = 0; i < 360; ++i) {
      const double a = -M_PI + i * (2 * M_PI / 360);
      const double r = BoxRange(truth.x_m, truth.y_m, truth.yaw_rad + a);
      rays.hits_m.push_back({r * std::cos(a), r * std::sin(a)});
    }
    const auto start = std::chrono::steady_clock::now();
    slam.AddScan(rays, step * 0.2);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(ms / 1e3);
    scan_ms.push_back(ms);
  }
  std::sort(scan_ms.begin(), scan_ms.end());
  state.counters["median_ms"] = scan_ms[scan_ms.size() / 2];
  state.counters["p99_ms"] = scan_ms[std::min(scan_ms.size() - 1, scan_ms.size() * 99 / 100)];
  double own = 0;
  for (const auto& p : slam.particles()) own += static_cast<double>(p.grid.unshared_tiles());
  state.counters["own_tiles_per_particle"] = own / static_cast<double>(slam.particles().size());
  state.counters["tiles_of_best"] = static_cast<double>(slam.best().grid.tiles());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}

// 60 scans each (12 s of a 5 Hz laser): the first, when every particle fills its own tiles, counts in p99.
BENCHMARK(GridScan)
    ->Arg(30)
    ->Arg(100)
    ->Arg(1000)
    ->ArgName("M")
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(60);

}  // namespace

BENCHMARK_MAIN();
