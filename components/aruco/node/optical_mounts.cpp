// Static 3D mounts (see optical_mounts.hpp).
#include "optical_mounts.hpp"

#include <cmath>

namespace ddslam::aruco {

size_t OpticalMounts::Add(const tf2_msgs::msg::dds_::TFMessage_& msg) {
  size_t ignored = 0;
  for (const auto& t : msg.transforms()) {
    const auto& p = t.transform().translation();
    const auto& q = t.transform().rotation();
    const Eigen::Quaterniond rotation(q.w(), q.x(), q.y(), q.z());
    const Eigen::Vector3d translation(p.x(), p.y(), p.z());
    const bool usable = translation.allFinite() && rotation.coeffs().allFinite() &&
                        std::abs(rotation.norm() - 1.0) < 1e-3 && !t.child_frame_id().empty() &&
                        t.child_frame_id() != t.header().frame_id();
    if (!usable) {
      ++ignored;
      continue;
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotation.normalized().toRotationMatrix();
    pose.translation() = translation;
    parents_[t.child_frame_id()] = {t.header().frame_id(), pose};
  }
  return ignored;
}

std::optional<Eigen::Isometry3d> OpticalMounts::Find(const std::string& frame) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::string at = frame;
  for (int depth = 0; depth < 32; ++depth) {  // a cycle in the tree ends here
    if (at == base_frame_) return pose;
    const auto it = parents_.find(at);
    if (it == parents_.end()) return std::nullopt;
    pose = it->second.second * pose;
    at = it->second.first;
  }
  return std::nullopt;
}

}  // namespace ddslam::aruco
