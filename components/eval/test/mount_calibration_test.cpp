// The laser mount's hand-eye calibration on steps generated from a known mount and odometry scale.
#include "eval/mount_calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace ddslam::eval {
namespace {

grid::Pose2 Inverse(const grid::Pose2& p) { return grid::Between(p, grid::Pose2{}); }

struct StepOptions {
  double laser_sigma_m = 0, laser_sigma_rad = 0;
  double slip_fraction = 0;  // steps whose odometry is 0.3 m off (a wheel slipping)
  bool turns = true;
};

// Base steps of a robot driving and turning (some turns in place); the laser at `mount` moves as
// mount^-1 * step * mount; the odometry reports `scale` times the translation.
std::vector<MountStep> Steps(const grid::Pose2& mount, double scale, const StepOptions& o, int count = 400) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> forward(0.0, 0.5), turn(-0.6, 0.6), unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<MountStep> steps;
  for (int i = 0; i < count; ++i) {
    const bool in_place = o.turns && i % 5 == 0;
    const grid::Pose2 base{in_place ? 0.0 : forward(rng), in_place ? 0.0 : 0.02 * noise(rng),
                           o.turns ? turn(rng) : 0.0};
    grid::Pose2 laser = grid::Compose(grid::Compose(Inverse(mount), base), mount);
    laser.x_m += o.laser_sigma_m * noise(rng);
    laser.y_m += o.laser_sigma_m * noise(rng);
    laser.yaw_rad += o.laser_sigma_rad * noise(rng);
    grid::Pose2 odometry{scale * base.x_m, scale * base.y_m, base.yaw_rad};
    if (unit(rng) < o.slip_fraction) odometry.x_m += 0.3;
    steps.push_back({odometry, laser});
  }
  return steps;
}

TEST(MountCalibration, RecoversAnExactMountAndScale) {
  const grid::Pose2 mount{0.2, -0.05, 0.1};
  const MountCalibration c = EstimateLaserMount(Steps(mount, 1.03, {}));
  EXPECT_NEAR(c.mount.x_m, 0.2, 1e-9);
  EXPECT_NEAR(c.mount.y_m, -0.05, 1e-9);
  EXPECT_NEAR(c.mount.yaw_rad, 0.1, 1e-9);
  EXPECT_NEAR(c.odometry_scale, 1.03, 1e-9);
  EXPECT_LT(c.residual_rms_m, 1e-9);
  EXPECT_EQ(c.steps, 400u);
}

TEST(MountCalibration, RecoversTheMountThroughNoiseAndSlip) {
  StepOptions o;
  o.laser_sigma_m = 0.005;
  o.laser_sigma_rad = 0.003;
  o.slip_fraction = 0.05;
  const grid::Pose2 mount{0.096, 0.0, -0.03};
  const MountCalibration c = EstimateLaserMount(Steps(mount, 1.035, o));
  EXPECT_NEAR(c.mount.x_m, 0.096, 0.01);
  EXPECT_NEAR(c.mount.y_m, 0.0, 0.01);
  EXPECT_NEAR(c.mount.yaw_rad, -0.03, 0.005);
  EXPECT_NEAR(c.odometry_scale, 1.035, 0.005);
  // The slipping steps were set aside, and the sigmas say how far to trust the figures.
  EXPECT_GT(c.downweighted_steps, 10u);
  EXPECT_GT(c.sigma_x_m, 0.0);
  EXPECT_LT(c.sigma_x_m, 0.01);
  EXPECT_LT(std::abs(c.mount.x_m - 0.096), 4 * c.sigma_x_m + 0.002);
}

TEST(MountCalibration, AMountAtTheRotationCentreComesOutAtZero) {
  StepOptions o;
  o.laser_sigma_m = 0.003;
  const MountCalibration c = EstimateLaserMount(Steps({}, 1.0, o));
  EXPECT_NEAR(c.mount.x_m, 0.0, 0.005);
  EXPECT_NEAR(c.mount.y_m, 0.0, 0.005);
  EXPECT_NEAR(c.mount.yaw_rad, 0.0, 0.005);
}

TEST(MountCalibration, RefusesMotionThatCannotTellTheMount) {
  StepOptions straight;
  straight.turns = false;
  try {
    EstimateLaserMount(Steps({0.1, 0, 0}, 1.0, straight));
    FAIL() << "straight driving cannot show the mount";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("needs turns"), std::string::npos) << e.what();
  }
  EXPECT_THROW(EstimateLaserMount(Steps({0.1, 0, 0}, 1.0, {}, 2)), std::invalid_argument);
  std::vector<MountStep> bad = Steps({0.1, 0, 0}, 1.0, {});
  bad[7].laser.x_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(EstimateLaserMount(bad), std::invalid_argument);
}

}  // namespace
}  // namespace ddslam::eval
