#pragma once
// Where a 3D sensor sits on the robot, from the static transforms a robot publishes on /tf_static
// (robot_state_publisher's chain base_footprint -> base_link -> velodyne, composed in 3D): the
// translation and the rotation as the slice takes them, R = Rz(yaw) Ry(pitch) Rx(roll) (ZYX Euler,
// tf2's convention). DDS-free: the process feeds it each transform.
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>

#include "lidar_ingest/cloud_slice.hpp"

namespace ddslam::lidar_ingest {

// The static transforms seen so far, child -> (parent, pose of the child in the parent).
class MountChain {
 public:
  // One transform; "" or why it was refused (not finite, a quaternion not of unit norm).
  std::string Add(const std::string& parent, const std::string& child, const Eigen::Vector3d& translation_m,
                  const Eigen::Quaterniond& rotation);
  // The pose of `frame` on `base` through the chain, if the transforms connect (at most 32 deep).
  std::optional<Mount3> MountOf(const std::string& base, const std::string& frame) const;

 private:
  struct Edge {
    std::string parent;
    Eigen::Isometry3d pose;
  };
  std::map<std::string, Edge> parents_;
};

// A rigid transform as the slice's mount (ZYX Euler angles), and back.
Mount3 ToMount(const Eigen::Isometry3d& pose);
Eigen::Isometry3d ToIsometry(const Mount3& mount);

}  // namespace ddslam::lidar_ingest
