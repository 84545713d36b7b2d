#pragma once
// The camera's mount as ROS drivers send it on /tf_static (no OpenCV: the replay of a simulated
// camera world sends it in builds without the camera parts too).
#include <string>

#include "tf2_msgs.h"

namespace ddslam::camera {

// The camera's mount in one message: base_frame -> camera_frame (level, at x, y, z, yaw) and
// camera_frame -> optical_frame (x right, y down, z forward: the fixed rotation of REP 103's camera
// convention).
tf2_msgs::msg::dds_::TFMessage_ CameraMountTransforms(double stamp_s, const std::string& base_frame,
                                                      const std::string& camera_frame, const std::string& optical_frame,
                                                      double x_m, double y_m, double z_m, double yaw_rad);

}  // namespace ddslam::camera
