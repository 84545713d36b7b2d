// A 3D sensor's mount from static transforms (see mount_chain.hpp).
#include "lidar_ingest/mount_chain.hpp"

#include <algorithm>
#include <cmath>

namespace ddslam::lidar_ingest {

std::string MountChain::Add(const std::string& parent, const std::string& child, const Eigen::Vector3d& translation_m,
                            const Eigen::Quaterniond& rotation) {
  if (!translation_m.allFinite() || !rotation.coeffs().allFinite()) return "a transform that is not finite";
  if (std::abs(rotation.norm() - 1.0) > 1e-3) return "a rotation quaternion not of unit norm";
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation.normalized().toRotationMatrix();
  pose.translation() = translation_m;
  parents_[child] = {parent, pose};
  return "";
}

std::optional<Mount3> MountChain::MountOf(const std::string& base, const std::string& frame) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::string at = frame;
  for (int depth = 0; depth < 32; ++depth) {
    if (at == base) return ToMount(pose);
    const auto it = parents_.find(at);
    if (it == parents_.end()) return std::nullopt;
    pose = it->second.pose * pose;
    at = it->second.parent;
  }
  return std::nullopt;
}

Mount3 ToMount(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  Mount3 m;
  m.x_m = pose.translation().x();
  m.y_m = pose.translation().y();
  m.z_m = pose.translation().z();
  // R = Rz(yaw) Ry(pitch) Rx(roll): r(2,0) = -sin(pitch), r(2,1) = cos(pitch) sin(roll), ...
  m.pitch_rad = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  m.roll_rad = std::atan2(r(2, 1), r(2, 2));
  m.yaw_rad = std::atan2(r(1, 0), r(0, 0));
  return m;
}

Eigen::Isometry3d ToIsometry(const Mount3& mount) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(mount.yaw_rad, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(mount.pitch_rad, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(mount.roll_rad, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(mount.x_m, mount.y_m, mount.z_m);
  return pose;
}

}  // namespace ddslam::lidar_ingest
