// fastslam checkpoints: a filter restored from a checkpoint (through the file encoding) continues
// exactly as the original, particles, landmarks, random draws and grid alike.
#include "checkpoint.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ddslam::fastslam {
namespace {

FastSlamConfig Config() {
  FastSlamConfig c;
  c.particles = 20;
  c.seed = 7;
  c.grid.enabled = true;
  c.grid.size_m = 8.0;
  c.grid.resolution_m = 0.1;
  return c;
}

// A robot driving a circle, seeing two landmarks and a wall.
void Step(FastSlam& slam, int i) {
  const double t = 0.1 * i;
  slam.Predict({std::cos(t), std::sin(t), t + M_PI / 2});
  slam.Update({{3, 2.0 + 0.01 * (i % 5), 0.3}, {9, 1.5, -0.4 + 0.002 * i}});
  LaserRays rays;
  for (int b = 0; b < 30; ++b) rays.hits_m.push_back({2.0, -1.5 + 0.1 * b});
  slam.AddScan(rays, t);
}

TEST(FastSlamCheckpoint, ARestoredFilterContinuesExactlyAsTheOriginal) {
  FastSlam original(Config());
  for (int i = 0; i < 30; ++i) Step(original, i);

  FastSlamCheckpoint state;
  state.map_frame = "map";
  CaptureFilter(original, state);
  FastSlamCheckpoint decoded = DecodeCheckpoint(EncodeCheckpoint(state), "f.ckpt");
  ASSERT_EQ(decoded.particles.size(), 20u);
  ASSERT_FALSE(decoded.grid_tiles.empty());
  FastSlam restored(Config());
  RestoreFilter(decoded, Config(), true, restored);
  EXPECT_EQ(restored.best().grid.ToOccupancy(1.0), original.best().grid.ToOccupancy(1.0));

  for (int i = 30; i < 60; ++i) {
    Step(original, i);
    Step(restored, i);
  }
  ASSERT_EQ(restored.resample_count(), original.resample_count());
  for (size_t k = 0; k < original.particles().size(); ++k) {
    const Particle& a = original.particles()[k];
    const Particle& b = restored.particles()[k];
    EXPECT_EQ(a.pose.x_m, b.pose.x_m) << k;
    EXPECT_EQ(a.pose.yaw_rad, b.pose.yaw_rad) << k;
    EXPECT_EQ(a.log_weight, b.log_weight) << k;
    ASSERT_NE(b.landmarks.Find(9), nullptr);
    EXPECT_EQ(a.landmarks.Find(9)->mean, b.landmarks.Find(9)->mean) << k;
    EXPECT_EQ(a.landmarks.Find(3)->covariance, b.landmarks.Find(3)->covariance) << k;
  }
}

TEST(FastSlamCheckpoint, UnknownAssociationAndFastSlam2ContinueExactlyToo) {
  // Association ml (cell keys, labels, existence counters, the measured reach and p_D) and
  // FastSLAM 2.0 (each particle's motion covariance between draws).
  FastSlamConfig config = Config();
  config.association = Association::kMaximumLikelihood;
  config.proposal = Proposal::kFastSlam2;
  config.existence.view_fraction = 1;
  FastSlam original(config);
  for (int i = 0; i < 30; ++i) Step(original, i);
  original.Predict({std::cos(3.05), std::sin(3.05), 3.05 + M_PI / 2});  // a motion covariance pending
  FastSlamCheckpoint state;
  state.map_frame = "map";
  CaptureFilter(original, state);
  FastSlamCheckpoint decoded = DecodeCheckpoint(EncodeCheckpoint(state), "f.ckpt");
  FastSlam restored(config);
  RestoreFilter(decoded, config, true, restored);
  EXPECT_EQ(restored.detection_probability(), original.detection_probability());
  EXPECT_EQ(restored.association_stats().associated, original.association_stats().associated);
  for (int i = 31; i < 60; ++i) {
    Step(original, i);
    Step(restored, i);
  }
  EXPECT_GT(original.association_stats().associated, 0u);
  for (size_t k = 0; k < original.particles().size(); ++k) {
    const Particle& a = original.particles()[k];
    const Particle& b = restored.particles()[k];
    EXPECT_EQ(a.pose.x_m, b.pose.x_m) << k;
    EXPECT_EQ(a.log_weight, b.log_weight) << k;
    EXPECT_EQ(a.motion_covariance, b.motion_covariance) << k;
    std::vector<std::pair<uint32_t, LandmarkEstimate>> mine, theirs;
    a.landmarks.ForEach([&](uint32_t key, const LandmarkEstimate& e) { mine.emplace_back(key, e); });
    b.landmarks.ForEach([&](uint32_t key, const LandmarkEstimate& e) { theirs.emplace_back(key, e); });
    ASSERT_EQ(mine.size(), theirs.size()) << k;
    for (size_t j = 0; j < mine.size(); ++j) {
      EXPECT_EQ(mine[j].first, theirs[j].first);
      EXPECT_EQ(mine[j].second.mean, theirs[j].second.mean);
      EXPECT_EQ(mine[j].second.label, theirs[j].second.label);
      EXPECT_EQ(mine[j].second.existence, theirs[j].second.existence);
    }
  }
}

TEST(FastSlamCheckpoint, ALandmarkOnlyFilterRoundTrips) {
  FastSlamConfig c = Config();
  c.grid.enabled = false;
  c.particles = 1;
  FastSlam original(c);
  for (int i = 0; i < 5; ++i) Step(original, i);
  original.Update({{20, 1.0, 0.1}, {21, 1.0, 0.2}, {22, 1.0, 0.3}, {23, 1.0, 0.4}});
  FastSlamCheckpoint state;
  CaptureFilter(original, state);
  FastSlamCheckpoint decoded = DecodeCheckpoint(EncodeCheckpoint(state), "f.ckpt");
  ASSERT_EQ(decoded.particles.size(), 1u);
  EXPECT_EQ(decoded.particles[0].landmarks.size(), 6u);
  EXPECT_EQ(decoded.grid_tiles_per_side, 0);
}

TEST(FastSlamCheckpoint, ACheckpointThatDoesNotFitTheConfigurationIsRefused) {
  FastSlam original(Config());
  for (int i = 0; i < 5; ++i) Step(original, i);
  FastSlamCheckpoint state;
  CaptureFilter(original, state);
  FastSlamConfig fewer = Config();
  fewer.particles = 10;
  FastSlam other(fewer);
  FastSlamCheckpoint copy = DecodeCheckpoint(EncodeCheckpoint(state), "f.ckpt");
  EXPECT_THROW(RestoreFilter(copy, fewer, true, other), std::invalid_argument);
  FastSlamConfig bigger_grid = Config();
  bigger_grid.grid.size_m = 16.0;
  FastSlam big(bigger_grid);
  copy = DecodeCheckpoint(EncodeCheckpoint(state), "f.ckpt");
  EXPECT_THROW(RestoreFilter(copy, bigger_grid, true, big), std::invalid_argument);

  std::vector<uint8_t> payload = EncodeCheckpoint(state);
  payload.resize(payload.size() / 2);
  EXPECT_THROW(DecodeCheckpoint(payload, "f.ckpt"), CheckpointError);
}

}  // namespace
}  // namespace ddslam::fastslam
