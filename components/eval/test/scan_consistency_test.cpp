// Scan consistency (eval/scan_consistency.hpp) on scans ray-cast in a rectangular room.
#include "eval/scan_consistency.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ddslam::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The returns, in the robot frame, of 360 beams from `pose` inside the room [0, 8] x [0, 5].
std::vector<grid::Point2> RoomScan(const grid::Pose2& pose) {
  std::vector<grid::Point2> returns;
  for (int i = 0; i < 360; ++i) {
    const double a = 2 * kPi * i / 360, world = pose.yaw_rad + a;
    const double dx = std::cos(world), dy = std::sin(world);
    double range = 1e9;
    if (dx > 1e-9) range = std::min(range, (8 - pose.x_m) / dx);
    if (dx < -1e-9) range = std::min(range, -pose.x_m / dx);
    if (dy > 1e-9) range = std::min(range, (5 - pose.y_m) / dy);
    if (dy < -1e-9) range = std::min(range, -pose.y_m / dy);
    returns.push_back({range * std::cos(a), range * std::sin(a)});
  }
  return returns;
}

// 30 scans along a loop inside the room, each placed at `placed(true pose, index)`.
template <typename Placement>
std::vector<PlacedScan> Loop(const Placement& placed) {
  std::vector<PlacedScan> scans;
  for (int k = 0; k < 30; ++k) {
    const double t = 2 * kPi * k / 30;
    const grid::Pose2 truth{4 + 2.5 * std::cos(t), 2.5 + 1.2 * std::sin(t), t + kPi / 2};
    scans.push_back({placed(truth, k), RoomScan(truth)});
  }
  return scans;
}

TEST(ScanConsistency, TruePosesScoreLowerThanNoisyOnesAndMoreNoiseScoresHigher) {
  const auto truth = [](const grid::Pose2& p, int) { return p; };
  const ConsistencyResult exact = EvaluateScanConsistency(Loop(truth), {});
  EXPECT_EQ(exact.scans, 30u);
  EXPECT_EQ(exact.returns, 30u * 360u);
  // Only the beam spacing is left: returns of different scans fall between each other on the walls.
  EXPECT_LT(exact.mean_m, 0.03);
  double previous_m = exact.mean_m;
  for (double sigma_m : {0.02, 0.05, 0.1}) {
    std::mt19937 random(7);
    std::normal_distribution<double> noise(0.0, 1.0);
    const auto noisy = [&](const grid::Pose2& p, int) {
      return grid::Pose2{p.x_m + sigma_m * noise(random), p.y_m + sigma_m * noise(random),
                         p.yaw_rad + sigma_m / 4 * noise(random)};
    };
    const ConsistencyResult r = EvaluateScanConsistency(Loop(noisy), {});
    EXPECT_GT(r.mean_m, previous_m + 0.004) << "sigma " << sigma_m;
    previous_m = r.mean_m;
  }
}

TEST(ScanConsistency, AMisplacedScanIsTheWorstScanAndARigidMotionChangesNothing) {
  const auto one_off = [](const grid::Pose2& p, int k) {
    return k == 11 ? grid::Pose2{p.x_m + 0.2, p.y_m - 0.1, p.yaw_rad + 0.05} : p;
  };
  const ConsistencyResult r = EvaluateScanConsistency(Loop(one_off), {});
  const auto worst = std::max_element(r.per_scan_m.begin(), r.per_scan_m.end());
  EXPECT_EQ(worst - r.per_scan_m.begin(), 11);
  EXPECT_GT(*worst, 0.1);
  // Eq. (1) sees only how the scans lie relative to each other.
  const grid::Pose2 motion{-3.0, 7.0, 1.1};
  const auto moved = [&](const grid::Pose2& p, int k) { return grid::Compose(motion, one_off(p, k)); };
  EXPECT_NEAR(EvaluateScanConsistency(Loop(moved), {}).mean_m, r.mean_m, 1e-9);
}

TEST(ScanConsistency, OnlyScansWithinReachAreComparedAndTheCapBoundsEachReturn) {
  // Two scans 10 m apart, beyond near_m: nothing to compare.
  std::vector<PlacedScan> apart{{{0, 0, 0}, {{1, 0}}}, {{10, 0, 0}, {{-9, 0.05}}}};
  ConsistencyResult r = EvaluateScanConsistency(apart, {});
  EXPECT_EQ(r.scans, 0u);
  EXPECT_EQ(r.mean_m, 0.0);
  // Within reach: both returns at (1, 0) and (1, 0.05), each 0.05 m from the other's.
  r = EvaluateScanConsistency(apart, {12.0, 0.3});
  EXPECT_EQ(r.scans, 2u);
  EXPECT_NEAR(r.mean_m, 0.05, 1e-9);
  // A return farther than the cap from every other costs the cap.
  r = EvaluateScanConsistency({{{0, 0, 0}, {{1, 0}}}, {{0, 0, 0}, {{1, 2}}}}, {3.0, 0.3});
  EXPECT_NEAR(r.mean_m, 0.3, 1e-12);
  EXPECT_THROW(EvaluateScanConsistency(apart, {0.0, 0.3}), std::invalid_argument);
  EXPECT_THROW(EvaluateScanConsistency(apart, {3.0, std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace ddslam::eval
