// The measurement model against finite differences and hand values, bearing wrap-around, the EKF
// update's fixed points, and the motion model's mean and spread.
#include "fastslam/models.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ddslam::fastslam {
namespace {

TEST(Models, JacobianMatchesFiniteDifferences) {
  const grid::Pose2 x{1.0, -2.0, 0.7};
  for (const Eigen::Vector2d& m : {Eigen::Vector2d(4.0, 1.5), Eigen::Vector2d(-3.0, -2.5), Eigen::Vector2d(1.2, 5.0)}) {
    const Eigen::Matrix2d H = MeasurementJacobian(x, m);
    const double h = 1e-6;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d up = m, down = m;
      up(j) += h;
      down(j) -= h;
      const Eigen::Vector2d a = PredictMeasurement(x, up), b = PredictMeasurement(x, down);
      EXPECT_NEAR(H(0, j), (a(0) - b(0)) / (2 * h), 1e-7);
      EXPECT_NEAR(H(1, j), grid::WrapAngle(a(1) - b(1)) / (2 * h), 1e-7);
    }
  }
}

TEST(Models, MeasurementAndItsInverse) {
  const grid::Pose2 x{1.0, 1.0, M_PI / 2};
  const Eigen::Vector2d z = PredictMeasurement(x, {1.0, 3.0});  // straight ahead, 2 m
  EXPECT_NEAR(z(0), 2.0, 1e-12);
  EXPECT_NEAR(z(1), 0.0, 1e-12);
  const Eigen::Vector2d m = InverseMeasurement(x, 2.0, M_PI / 2);  // 2 m to the left
  EXPECT_NEAR(m.x(), -1.0, 1e-12);
  EXPECT_NEAR(m.y(), 1.0, 1e-12);
}

TEST(Models, BearingResidualIsWrappedAcrossPi) {
  // The landmark is just behind the robot on one side; the measurement just behind on the other:
  // the residual is 0.02 rad, not 2 pi - 0.02.
  const grid::Pose2 x{0, 0, 0};
  LandmarkEstimate prior;
  prior.mean = InverseMeasurement(x, 3.0, M_PI - 0.01);
  prior.covariance = Eigen::Matrix2d::Identity() * 0.01;
  const Eigen::Matrix2d Q = Eigen::Vector2d(0.01, 0.01).asDiagonal();
  const EkfUpdate u = UpdateLandmark(x, prior, {1, 3.0, -M_PI + 0.01}, Q);
  const Eigen::Vector2d moved = PredictMeasurement(x, u.estimate.mean);
  EXPECT_GT(std::abs(moved(1)), M_PI - 0.011);  // moved towards +-pi, not across the robot
  EXPECT_LT((u.estimate.mean - prior.mean).norm(), 0.1);
  EXPECT_GT(u.log_likelihood, -5.0);
}

TEST(Models, ExactObservationKeepsTheMeanAndShrinksTheCovariance) {
  const grid::Pose2 x{0.5, -0.5, 0.3};
  LandmarkEstimate prior;
  prior.mean = {3.0, 2.0};
  prior.covariance = Eigen::Matrix2d::Identity() * 0.5;
  const Eigen::Vector2d z = PredictMeasurement(x, prior.mean);
  const Eigen::Matrix2d Q = Eigen::Vector2d(0.1, 0.01).asDiagonal();
  const EkfUpdate u = UpdateLandmark(x, prior, {7, z(0), z(1)}, Q);
  EXPECT_NEAR((u.estimate.mean - prior.mean).norm(), 0.0, 1e-12);
  EXPECT_LT(u.estimate.covariance.determinant(), prior.covariance.determinant());
  // Zero innovation: the log-likelihood is -log|2 pi S| / 2 with S = H Sigma H^T + Q.
  const Eigen::Matrix2d H = MeasurementJacobian(x, prior.mean);
  const Eigen::Matrix2d S = H * prior.covariance * H.transpose() + Q;
  EXPECT_NEAR(u.log_likelihood, -0.5 * std::log((2 * M_PI * S).determinant()), 1e-12);
  EXPECT_EQ(u.estimate.observations, 1u);
}

TEST(Models, NewLandmarkCovarianceIsTheInverseModelsAndFloored) {
  const grid::Pose2 x{0, 0, 0};
  const Eigen::Matrix2d Q = Eigen::Vector2d(0.04, 0.0001).asDiagonal();
  const LandmarkEstimate e = InitialiseLandmark(x, {3, 2.0, 0.0}, Q, 0.0);
  EXPECT_NEAR(e.mean.x(), 2.0, 1e-12);
  EXPECT_NEAR(e.covariance(0, 0), 0.04, 1e-12);          // along the beam: the range variance
  EXPECT_NEAR(e.covariance(1, 1), 4.0 * 0.0001, 1e-12);  // across: r^2 times the bearing variance
  EXPECT_NEAR(InitialiseLandmark(x, {3, 2.0, 0.0}, Q, 0.01).covariance(1, 1), 0.01, 1e-12);
}

TEST(Models, MotionSamplesCentreOnTheOdometryMotion) {
  std::mt19937_64 rng(7);
  const grid::Pose2 before{1, 1, 0.2}, after{2, 1.5, 0.6};
  const grid::Pose2 start{-3, 4, 1.0};
  const grid::Pose2 exact = grid::Compose(start, grid::Between(before, after));
  const std::array<double, 4> alphas{0.01, 0.01, 0.01, 0.01};
  double sx = 0, sy = 0, sxx = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const grid::Pose2 p = SampleMotionOdometry(start, before, after, alphas, rng);
    sx += p.x_m;
    sy += p.y_m;
    sxx += (p.x_m - exact.x_m) * (p.x_m - exact.x_m);
  }
  EXPECT_NEAR(sx / n, exact.x_m, 0.01);
  EXPECT_NEAR(sy / n, exact.y_m, 0.01);
  EXPECT_GT(sxx / n, 1e-4);  // noisy
  // Noise-free alphas reproduce the odometry motion exactly, turning on the spot included.
  const std::array<double, 4> none{0, 0, 0, 0};
  const grid::Pose2 p = SampleMotionOdometry(start, before, after, none, rng);
  EXPECT_NEAR(p.x_m, exact.x_m, 1e-12);
  EXPECT_NEAR(p.y_m, exact.y_m, 1e-12);
  EXPECT_NEAR(grid::WrapAngle(p.yaw_rad - exact.yaw_rad), 0, 1e-12);
  const grid::Pose2 turned = SampleMotionOdometry(start, before, {1, 1, 2.0}, none, rng);
  EXPECT_NEAR(turned.x_m, start.x_m, 1e-12);
  EXPECT_NEAR(grid::WrapAngle(turned.yaw_rad - (start.yaw_rad + 1.8)), 0, 1e-12);
}

}  // namespace
}  // namespace ddslam::fastslam
