#pragma once
// A rosbag2 recording (or a ROS 1 bag, read as one: rosbag/ros1_bag.hpp) as a dataset (datasets/dataset.hpp) for
// `ddslam replay` and `ddslam run`: laser scans, odometry (nav_msgs/Odometry, or the odom -> base transform on /tf),
// camera frames with their camera_info, the recorded /tf_static, the laser's mount composed from it and the frame names
// of the recording. Topics are chosen by type (the driver's topic first: /scan_raw, then /scan; /odom_raw, then /odom;
// /camera/image_raw, then .../compressed; /imu, then /imu/data, /imu_data; /points, then /velodyne_points,
// /points_raw) unless named. Every message is checked
// against its IDL; scans, odometry messages, IMU samples, point clouds, frames and camera_info are then forwarded as
// their recorded bytes (datasets::ForwardedRecord), in header-stamp order. Types ddslam has no IDL for are skipped and
// named.
#include <optional>
#include <string>

#include "datasets/dataset.hpp"
#include "grid/geometry.hpp"

namespace ddslam::rosbag {

// What to take from the bag.
struct BagDatasetOptions {
  std::string scan_topic;          // empty: chosen by type
  std::string odom_topic;          // empty: chosen by type, else /tf
  std::string image_topic;         // empty: chosen by type (Image, else CompressedImage)
  bool skip_bad_messages = false;  // malformed messages and a cut-off MCAP are skipped and counted
  // The laser on the base for a recording without a /tf_static chain base -> laser (a ROS 1 bag
  // recorded without /tf, say); refused when the recording has one.
  std::optional<grid::Pose2> laser_mount;
};

// Throws datasets::DatasetError("FILE: ...") naming the message or what is missing.
datasets::Dataset ReadBagDataset(const std::string& path, const BagDatasetOptions& options = {});

}  // namespace ddslam::rosbag
