// Chained pose covariances (tinyslam/drift_covariance.hpp).
#include "tinyslam/drift_covariance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ddslam::tinyslam {
namespace {

// n steps of 1 m straight ahead, each with yaw variance q: the lateral variance is the sum over the
// steps of q times the squared distance still to go, q * sum_{i=1}^{n-1} i^2, and the yaw's n * q.
TEST(ComposeCovariance, AHeadingErrorGrowsIntoALateralOneWithTheDistanceDriven) {
  const double q = 1e-4;
  const Eigen::Matrix3d step_covariance = Eigen::Vector3d(0, 0, q).asDiagonal();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  grid::Pose2 pose{};
  const int n = 10;
  for (int i = 0; i < n; ++i) {
    covariance = ComposeCovariance(covariance, pose, {1.0, 0.0, 0.0}, step_covariance);
    pose = grid::Compose(pose, {1.0, 0.0, 0.0});
  }
  double lateral = 0;
  for (int i = 1; i < n; ++i) lateral += q * i * i;
  EXPECT_NEAR(covariance(1, 1), lateral, 1e-12);
  EXPECT_NEAR(covariance(2, 2), n * q, 1e-12);
  EXPECT_NEAR(covariance(0, 0), 0.0, 1e-12);  // along the track: no error from the heading
}

// The step's covariance is in the robot's frame: a robot facing +y that is unsure along its own x is
// unsure along the map's y.
TEST(ComposeCovariance, TheStepsCovarianceTurnsWithThePose) {
  const Eigen::Matrix3d step_covariance = Eigen::Vector3d(0.04, 0.0, 0.0).asDiagonal();
  const Eigen::Matrix3d covariance =
      ComposeCovariance(Eigen::Matrix3d::Zero(), {0.0, 0.0, M_PI / 2}, {1.0, 0.0, 0.0}, step_covariance);
  EXPECT_NEAR(covariance(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(covariance(1, 1), 0.04, 1e-12);
}

TEST(MahalanobisSquared, ScalesEachDirectionByItsVarianceAndRefusesASingularOne) {
  const Eigen::Matrix3d covariance = Eigen::Vector3d(0.01, 0.04, 0.0025).asDiagonal();
  EXPECT_NEAR(MahalanobisSquared({0.1, 0.2, 0.05}, covariance), 1.0 + 1.0 + 1.0, 1e-9);
  const Eigen::Matrix3d singular = Eigen::Vector3d(0.01, 0.0, 0.01).asDiagonal();
  EXPECT_EQ(MahalanobisSquared({0.1, 0.1, 0.0}, singular), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace ddslam::tinyslam
