#pragma once
// A dataset's records as the messages a robot's drivers would publish.
#include "datasets/dataset.hpp"
#include "ddslam_msgs.h"
#include "geometry_msgs.h"
#include "nav_msgs.h"
#include "sensor_msgs.h"

namespace ddslam::replay {

// Odometry in the dataset's odom -> base frames; velocity-only odometry marks its pose "not
// provided" (covariance[0] = -1), so the odometry process's `input: auto` integrates the twist.
nav_msgs::msg::dds_::Odometry_ ToMessage(const datasets::OdometryRecord& r, const datasets::Dataset& d);
// One observation set in the base frame (covariance 0: unspecified, the backend's own applies).
ddslam_msgs::msg::dds_::LandmarkObservationArray_ ToMessage(const datasets::LandmarkRecord& r,
                                                            const datasets::Dataset& d);
// The true pose in the `world` frame.
geometry_msgs::msg::dds_::PoseStamped_ ToMessage(const datasets::GroundTruthRecord& r);
// The two wheels' raw encoder counts (the odometry process's wheel_ticks input).
sensor_msgs::msg::dds_::JointState_ ToMessage(const datasets::WheelTicksRecord& r, const datasets::Dataset& d);
// A multi-ring laser's organised cloud in the laser's frame: x, y, z FLOAT32, one row per ring.
sensor_msgs::msg::dds_::PointCloud2_ ToMessage(const datasets::CloudRecord& r, const datasets::Dataset& d);
// An IMU sample in the base frame: the yaw rate, the acceleration and, when the record has one, its
// yaw as the orientation (else orientation_covariance[0] = -1: not provided, REP 145); the roll and
// pitch rates 0.
sensor_msgs::msg::dds_::Imu_ ToMessage(const datasets::ImuRecord& r, const datasets::Dataset& d);

}  // namespace ddslam::replay
