// The matcher undoes known pose offsets in a synthetic world (within one cell and one degree).
#include "tinyslam/scan_matcher.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_world.hpp"
#include "tinyslam/tiny_slam.hpp"

namespace ddslam::tinyslam {
namespace {

constexpr double kCell = 0.05;
constexpr double kDegree = M_PI / 180.0;

// The paper's front end: every scan matched against the one global grid (with loop closure's local
// front end the three-scan map would be drawn in a grid turned by the first pose's 0.3 rad, whose
// stair-stepped walls are what these bounds would then measure).
TinySlamConfig Config() {
  TinySlamConfig c;
  c.map.resolution_m = kCell;
  c.map.initial_size_m = 12.0;
  c.loop_closure.local_front_end = false;
  return c;
}

struct Offset {
  double dx_m, dy_m, dyaw_rad;
};

class MatcherUndoesOffset : public ::testing::TestWithParam<Offset> {
 protected:
  const grid::Pose2 truth_{3.4, 2.6, 0.45};
  // Maps the room from three poses close to the first one with exact odometry; then the robot moves
  // to truth_ and odometry reports the move with the parameter's error. Returns that scan's update.
  TinySlam::Update SecondMove(uint64_t seed, bool fusion) const {
    const auto world = testing::Room();
    TinySlamConfig config = Config();
    config.matcher.seed = seed;
    config.odometry_fusion.enabled = fusion;
    TinySlam slam(config);
    for (const grid::Pose2& p :
         {grid::Pose2{3.0, 2.5, 0.3}, grid::Pose2{3.1, 2.5, 0.35}, grid::Pose2{3.2, 2.55, 0.4}}) {
      EXPECT_TRUE(slam.AddScan(world.ScanFrom(p, 360, 2 * M_PI * 359 / 360, 12.0), p).accepted);
    }
    const Offset o = GetParam();
    const grid::Pose2 reported{truth_.x_m + o.dx_m, truth_.y_m + o.dy_m, truth_.yaw_rad + o.dyaw_rad};
    return slam.AddScan(world.ScanFrom(truth_, 360, 2 * M_PI * 359 / 360, 12.0), reported);
  }
};

TEST_P(MatcherUndoesOffset, SecondScanLandsOnTheTruePose) {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto update = SecondMove(seed, false);  // the matcher alone
    ASSERT_TRUE(update.accepted);
    EXPECT_TRUE(update.corrected);
    EXPECT_NEAR(update.pose.x_m, truth_.x_m, kCell);
    EXPECT_NEAR(update.pose.y_m, truth_.y_m, kCell);
    EXPECT_NEAR(grid::WrapAngle(update.pose.yaw_rad - truth_.yaw_rad), 0.0, kDegree);
    EXPECT_LE(update.iterations, Config().matcher.max_iterations);
  }
}

TEST_P(MatcherUndoesOffset, WeighedAgainstOdometryTheSlipCostsAtMostTwoCells) {
  // The same offsets through the odometry fusion (odometry_fusion.hpp): a 0.1 m error on a 0.2 m
  // step is 8 sigma of the default odometry noise, so the Cauchy weight leaves the odometry a
  // little pull, and the noise scale starts at 1 (nothing learned yet on a 4-scan map).
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto update = SecondMove(seed, true);
    ASSERT_TRUE(update.accepted);
    EXPECT_NEAR(update.pose.x_m, truth_.x_m, 2 * kCell);
    EXPECT_NEAR(update.pose.y_m, truth_.y_m, 2 * kCell);
    EXPECT_NEAR(grid::WrapAngle(update.pose.yaw_rad - truth_.yaw_rad), 0.0, 2 * kDegree);
    // Closer to the truth than the odometry was.
    const Offset o = GetParam();
    EXPECT_LT(std::hypot(update.pose.x_m - truth_.x_m, update.pose.y_m - truth_.y_m) +
                  std::abs(grid::WrapAngle(update.pose.yaw_rad - truth_.yaw_rad)),
              std::hypot(o.dx_m, o.dy_m) + std::abs(o.dyaw_rad));
  }
}

INSTANTIATE_TEST_SUITE_P(Offsets, MatcherUndoesOffset,
                         ::testing::Values(Offset{0.12, 0, 0}, Offset{-0.1, 0, 0}, Offset{0, 0.12, 0},
                                           Offset{0, -0.1, 0}, Offset{0, 0, 4 * kDegree}, Offset{0, 0, -4 * kDegree},
                                           Offset{0.08, -0.06, 3 * kDegree}));

TEST(ScanMatcher, IterationLimitIsExplicitAndRunsAreReproducible) {
  const auto world = testing::Room();
  TinySlamConfig c = Config();
  c.matcher.max_iterations = 25;
  const grid::Pose2 p{3.0, 2.5, 0.3};
  const Scan scan = world.ScanFrom(p, 180, 2 * M_PI * 179 / 180, 12.0);
  const auto run = [&] {
    TinySlam slam(c);
    slam.AddScan(scan, p);
    return slam.AddScan(scan, grid::Pose2{p.x_m + 0.1, p.y_m, p.yaw_rad});
  };
  const auto a = run(), b = run();
  EXPECT_LE(a.iterations, 25);
  EXPECT_DOUBLE_EQ(a.pose.x_m, b.pose.x_m);
  EXPECT_DOUBLE_EQ(a.pose.yaw_rad, b.pose.yaw_rad);
}

}  // namespace
}  // namespace ddslam::tinyslam

namespace ddslam::tinyslam {
namespace {

TEST(ScanMatcher, CoarseSweepRecoversHeadingErrorsBeyondTheWalk) {
  const auto world = testing::Room();
  const grid::Pose2 first{3.0, 2.5, 0.3};
  const grid::Pose2 truth{3.2, 2.6, 0.4};
  const grid::Pose2 reported{truth.x_m + 0.05, truth.y_m - 0.04, truth.yaw_rad + 30 * kDegree};
  const auto run = [&](double yaw_window_rad) {
    TinySlamConfig c = Config();
    c.matcher.coarse_yaw_window_rad = yaw_window_rad;
    c.matcher.coarse_xy_window_m = 0.1;
    TinySlam slam(c);
    slam.AddScan(world.ScanFrom(first, 360, 2 * M_PI * 359 / 360, 12.0), first);
    return slam.AddScan(world.ScanFrom(truth, 360, 2 * M_PI * 359 / 360, 12.0), reported);
  };
  const auto without = run(0.0);
  const auto with = run(0.6);
  EXPECT_GT(std::abs(grid::WrapAngle(without.pose.yaw_rad - truth.yaw_rad)), 5 * kDegree);
  EXPECT_NEAR(grid::WrapAngle(with.pose.yaw_rad - truth.yaw_rad), 0.0, kDegree);
  EXPECT_NEAR(with.pose.x_m, truth.x_m, kCell);
  EXPECT_NEAR(with.pose.y_m, truth.y_m, kCell);
  EXPECT_TRUE(with.corrected);
}

}  // namespace
}  // namespace ddslam::tinyslam

namespace ddslam::tinyslam {
namespace {

// A 12 m x 2 m corridor whose ends lie beyond the laser's 4 m range: nothing fixes x.
testing::SyntheticWorld Corridor() {
  std::vector<std::string> rows(40, "#" + std::string(238, ' ') + "#");
  rows.front() = rows.back() = std::string(240, '#');
  return testing::SyntheticWorld(rows, kCell);
}

TEST(ScanMatcher, OdometryPriorHoldsTheFlatDirectionOfACorridor) {
  // The second scan sees 0.5 m of wall the map does not hold yet; without the prior the search
  // slides back along the corridor to put those end points on known wall. (The map's end 4 m ahead
  // is a real feature here, so the odometry fusion would follow the slide as well.)
  const auto world = Corridor();
  const grid::Pose2 first{5.0, 1.0, 0.0};
  const grid::Pose2 truth{5.5, 1.02, 0.01};
  const auto run = [&](uint64_t seed, double prior_xy_per_m2) {
    TinySlamConfig c = Config();
    c.matcher.seed = seed;
    c.matcher.odometry_prior_xy_per_m2 = prior_xy_per_m2;
    c.odometry_fusion.enabled = false;  // the matcher's own prior, alone
    TinySlam slam(c);
    EXPECT_TRUE(slam.AddScan(world.ScanFrom(first, 360, 2 * M_PI * 359 / 360, 4.0), first).accepted);
    return slam.AddScan(world.ScanFrom(truth, 360, 2 * M_PI * 359 / 360, 4.0), truth);
  };
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto held = run(seed, MatcherConfig{}.odometry_prior_xy_per_m2);
    ASSERT_TRUE(held.accepted);
    EXPECT_NEAR(held.pose.x_m, truth.x_m, 2 * kCell);
    EXPECT_NEAR(held.pose.y_m, truth.y_m, kCell);  // fixed by the walls
    EXPECT_NEAR(grid::WrapAngle(held.pose.yaw_rad - truth.yaw_rad), 0.0, kDegree);
    EXPECT_LT(run(seed, 0.0).pose.x_m, truth.x_m - 3 * kCell);
  }
}

}  // namespace
}  // namespace ddslam::tinyslam
