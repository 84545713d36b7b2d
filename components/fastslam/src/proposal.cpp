// FastSLAM 2.0's proposal (see proposal.hpp). Eq. P-numbers are this project's, docs/fastslam.md.
#include "fastslam/proposal.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace ddslam::fastslam {

void PropagateMotion(PoseGaussian& gaussian, const grid::Pose2& odom_before, const grid::Pose2& odom_after,
                     const std::array<double, 4>& a) {
  const double dx = odom_after.x_m - odom_before.x_m, dy = odom_after.y_m - odom_before.y_m;
  const double trans = std::hypot(dx, dy);                                                             // Eq. 9
  const double rot1 = trans < 1e-9 ? 0.0 : grid::WrapAngle(std::atan2(dy, dx) - odom_before.yaw_rad);  // Eq. 8
  const double rot2 = grid::WrapAngle(odom_after.yaw_rad - odom_before.yaw_rad - rot1);                // Eq. 10
  grid::Pose2& x = gaussian.mean;
  const double heading = x.yaw_rad + rot1, c = std::cos(heading), s = std::sin(heading);
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 2) = -trans * s;
  F(1, 2) = trans * c;
  Eigen::Matrix3d V;
  V << -trans * s, c, 0, trans * c, s, 0, 1, 0, 1;
  const Eigen::Vector3d variances(a[0] * rot1 * rot1 + a[1] * trans * trans,                  // Eq. 11
                                  a[2] * trans * trans + a[3] * (rot1 * rot1 + rot2 * rot2),  // Eq. 12
                                  a[0] * rot2 * rot2 + a[1] * trans * trans);                 // Eq. 13
  gaussian.covariance = F * gaussian.covariance * F.transpose() + V * variances.asDiagonal() * V.transpose();
  x = {x.x_m + trans * c, x.y_m + trans * s, grid::WrapAngle(x.yaw_rad + rot1 + rot2)};  // Eqs. 14-16, no noise
}

Eigen::Matrix<double, 2, 3> PoseJacobian(const grid::Pose2& x, const Eigen::Vector2d& m) {
  const double dx = m.x() - x.x_m, dy = m.y() - x.y_m;
  const double q = dx * dx + dy * dy, r = std::sqrt(q);
  Eigen::Matrix<double, 2, 3> H;  // Eq. P1
  H << -dx / r, -dy / r, 0, dy / q, -dx / q, -1;
  return H;
}

namespace {

// The innovation and its covariance L under the pose Gaussian (Eq. P2).
struct Innovation {
  Eigen::Vector2d nu;
  Eigen::Matrix<double, 2, 3> Hx;
  Eigen::Matrix2d L;
};

Innovation InnovationOf(const PoseGaussian& g, const LandmarkEstimate& landmark, const Observation& z,
                        const Eigen::Matrix2d& Q) {
  const Eigen::Vector2d predicted = PredictMeasurement(g.mean, landmark.mean);
  Innovation in;
  in.nu = {z.range_m - predicted(0), grid::WrapAngle(z.bearing_rad - predicted(1))};
  in.Hx = PoseJacobian(g.mean, landmark.mean);
  const Eigen::Matrix2d Hm = MeasurementJacobian(g.mean, landmark.mean);
  in.L = in.Hx * g.covariance * in.Hx.transpose() + Hm * landmark.covariance * Hm.transpose() + Q;
  return in;
}

}  // namespace

ProposalFit FitUnderGaussian(const PoseGaussian& gaussian, const LandmarkEstimate& landmark, const Observation& z,
                             const Eigen::Matrix2d& Q) {
  const Innovation in = InnovationOf(gaussian, landmark, z, Q);
  ProposalFit fit;
  fit.mahalanobis2 = in.nu.dot(in.L.inverse() * in.nu);
  fit.log_normaliser = -0.5 * std::log((2.0 * M_PI * in.L).determinant());
  fit.log_likelihood = -0.5 * fit.mahalanobis2 + fit.log_normaliser;  // Eq. P5
  return fit;
}

double ConditionOnObservation(PoseGaussian& gaussian, const LandmarkEstimate& landmark, const Observation& z,
                              const Eigen::Matrix2d& Q) {
  const Innovation in = InnovationOf(gaussian, landmark, z, Q);
  const Eigen::Matrix2d L_inverse = in.L.inverse();
  const Eigen::Matrix<double, 3, 2> K = gaussian.covariance * in.Hx.transpose() * L_inverse;  // Eq. P3
  const Eigen::Vector3d step = K * in.nu;
  gaussian.mean = {gaussian.mean.x_m + step(0), gaussian.mean.y_m + step(1),
                   grid::WrapAngle(gaussian.mean.yaw_rad + step(2))};                     // Eq. P4
  gaussian.covariance = (Eigen::Matrix3d::Identity() - K * in.Hx) * gaussian.covariance;  // Eq. P4
  gaussian.covariance = 0.5 * (gaussian.covariance + gaussian.covariance.transpose());
  return -0.5 * in.nu.dot(L_inverse * in.nu) - 0.5 * std::log((2.0 * M_PI * in.L).determinant());  // Eq. P5
}

grid::Pose2 SamplePose(const PoseGaussian& gaussian, std::mt19937_64& rng) {
  // covariance = P^T L D L^T P (pivoted LDL^T, fine for a semi-definite one): offset = P^T L D^1/2 n.
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(gaussian.covariance);
  std::normal_distribution<double> unit(0.0, 1.0);
  Eigen::Vector3d draw;
  for (int i = 0; i < 3; ++i) draw(i) = std::sqrt(std::max(ldlt.vectorD()(i), 0.0)) * unit(rng);
  const Eigen::Vector3d offset = ldlt.transpositionsP().transpose() * (ldlt.matrixL() * draw);
  return {gaussian.mean.x_m + offset(0), gaussian.mean.y_m + offset(1),
          grid::WrapAngle(gaussian.mean.yaw_rad + offset(2))};
}

}  // namespace ddslam::fastslam
