#pragma once
// Where a camera's optical frame sits on the robot in 3D: the chain of /tf_static transforms from
// base_frame to the image's frame_id (e.g. base_link -> camera_link -> camera_optical_frame, as a
// robot_state_publisher or the camera process sends them), composed with Eigen; a configured
// mount when /tf_static does not connect them.
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>

#include "tf2_msgs.h"

namespace ddslam::aruco {

class OpticalMounts {
 public:
  explicit OpticalMounts(std::string base_frame) : base_frame_(std::move(base_frame)) {}
  // Takes every finite transform with a unit quaternion; returns how many were ignored.
  size_t Add(const tf2_msgs::msg::dds_::TFMessage_& msg);
  // base_frame <- frame, if the static transforms connect them.
  std::optional<Eigen::Isometry3d> Find(const std::string& frame) const;

 private:
  std::string base_frame_;
  std::map<std::string, std::pair<std::string, Eigen::Isometry3d>> parents_;  // child -> parent, parent_T_child
};

}  // namespace ddslam::aruco
