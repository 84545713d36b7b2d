// Hand-eye calibration of a laser's mount in SE(2) (see mount_calibration.hpp).
#include "eval/mount_calibration.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ddslam::eval {
namespace {

// The two rows of Eq. (1) for one step: coefficients of x and the right-hand side.
struct Rows {
  std::array<Eigen::Vector4d, 2> a;
  std::array<double, 2> b;
};

Rows RowsOf(const MountStep& step) {
  const double tlx = step.laser.x_m, tly = step.laser.y_m;
  const double c = std::cos(step.odometry.yaw_rad), s = std::sin(step.odometry.yaw_rad);
  Rows r;
  r.a[0] << tlx, -tly, -(c - 1), s;
  r.a[1] << tly, tlx, -s, -(c - 1);
  r.b = {step.odometry.x_m, step.odometry.y_m};
  return r;
}

bool Finite(const grid::Pose2& p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad); }

double Median(std::vector<double> v) {
  const auto middle = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), middle, v.end());
  return *middle;
}

}  // namespace

MountCalibration EstimateLaserMount(const std::vector<MountStep>& steps) {
  if (steps.size() < 3)
    throw std::invalid_argument("mount calibration: needs at least 3 steps, got " + std::to_string(steps.size()));
  std::vector<Rows> rows;
  rows.reserve(steps.size());
  MountCalibration result;
  double travelled_m = 0;
  for (size_t i = 0; i < steps.size(); ++i) {
    if (!Finite(steps[i].odometry) || !Finite(steps[i].laser))
      throw std::invalid_argument("mount calibration: step " + std::to_string(i) + " is not finite");
    rows.push_back(RowsOf(steps[i]));
    result.turned_rad += std::abs(grid::WrapAngle(steps[i].odometry.yaw_rad));
    travelled_m += std::hypot(steps[i].laser.x_m, steps[i].laser.y_m);
  }
  if (travelled_m <= 0) throw std::runtime_error("mount calibration: the laser does not move in any step");

  std::vector<double> weights(2 * rows.size(), 1.0);
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  double huber_k = 0, sigma = 0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    normal.setZero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    for (size_t i = 0; i < rows.size(); ++i) {
      for (size_t j = 0; j < 2; ++j) {
        const double w = weights[2 * i + j];
        normal += w * rows[i].a[j] * rows[i].a[j].transpose();
        rhs += w * rows[i].b[j] * rows[i].a[j];
      }
    }
    // The m block sees only turns: refuse a system whose m directions carry (almost) nothing.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(normal);
    if (!(eigen.eigenvalues().minCoeff() > 1e-9 * std::max(1.0, eigen.eigenvalues().maxCoeff())))
      throw std::runtime_error("mount calibration: the motion does not constrain the mount (turned " +
                               std::to_string(result.turned_rad) + " rad in all, travelled " +
                               std::to_string(travelled_m) + " m): it needs turns and travel");
    const Eigen::Vector4d next = normal.ldlt().solve(rhs);
    std::vector<double> residuals;
    residuals.reserve(weights.size());
    for (const Rows& r : rows) {
      for (size_t j = 0; j < 2; ++j) residuals.push_back(std::abs(r.a[j].dot(next) - r.b[j]));
    }
    sigma = std::max(1.4826 * Median(residuals), 1e-9);
    huber_k = 1.345 * sigma;
    for (size_t i = 0; i < residuals.size(); ++i) weights[i] = residuals[i] <= huber_k ? 1.0 : huber_k / residuals[i];
    const bool settled = (next - x).norm() < 1e-12 * std::max(1.0, next.norm());
    x = next;
    if (settled) break;
  }

  const double s = std::hypot(x(0), x(1));
  if (!(s > 0)) throw std::runtime_error("mount calibration: no consistent scale between the odometry and the laser");
  result.odometry_scale = s;
  result.mount = {x(2) / s, x(3) / s, std::atan2(x(1), x(0))};
  // Covariance of x: sigma^2 (A^T W A)^-1; to the mount's terms to first order (s near its value).
  const Eigen::Matrix4d covariance = sigma * sigma * normal.inverse();
  result.sigma_x_m = std::sqrt(covariance(2, 2)) / s;
  result.sigma_y_m = std::sqrt(covariance(3, 3)) / s;
  const Eigen::Vector2d d_yaw(-x(1) / (s * s), x(0) / (s * s));  // d atan2(x1, x0) / d(x0, x1)
  result.sigma_yaw_rad = std::sqrt(d_yaw.dot(covariance.topLeftCorner<2, 2>() * d_yaw));
  result.steps = steps.size();
  double full_sum = 0;
  size_t full = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    bool downweighted = false;
    for (size_t j = 0; j < 2; ++j) {
      const double r = rows[i].a[j].dot(x) - rows[i].b[j];
      if (std::abs(r) > huber_k) {
        downweighted = true;
      } else {
        full_sum += r * r;
        ++full;
      }
    }
    result.downweighted_steps += downweighted;
  }
  result.residual_rms_m = full == 0 ? 0 : std::sqrt(full_sum / static_cast<double>(full));
  return result;
}

}  // namespace ddslam::eval
