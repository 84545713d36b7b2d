#pragma once
// Conversions between the ROS 2 message classes and the cores' plain types, and the checks every
// node applies to a received message before a core sees it.
#include <array>
#include <string>

#include "builtin_interfaces.h"
#include "ddslam_msgs.h"
#include "geometry_msgs.h"
#include "grid/geometry.hpp"
#include "grid/laser_scan.hpp"
#include "grid/map_io.hpp"
#include "grid/occupancy_grid.hpp"
#include "nav_msgs.h"
#include "sensor_msgs.h"
#include "tf2_msgs.h"

namespace ddslam::msgs {

double ToSeconds(const builtin_interfaces::msg::dds_::Time_& t);
builtin_interfaces::msg::dds_::Time_ ToTime(double seconds);

// Yaw of a quaternion (rotation about z), and the quaternion of a yaw.
double YawOf(const geometry_msgs::msg::dds_::Quaternion_& q);
geometry_msgs::msg::dds_::Quaternion_ QuaternionOfYaw(double yaw_rad);

// A front end's counts, stamped now (system clock).
ddslam_msgs::msg::dds_::FrontEndStatus_ ToFrontEndStatus(const std::string& node_name, uint64_t forwarded,
                                                         uint64_t dropped);

grid::Pose2 ToPose2(const geometry_msgs::msg::dds_::Pose_& pose);
geometry_msgs::msg::dds_::Pose_ ToPose(const grid::Pose2& pose);

// Empty if the scan is usable: finite angles, non-zero increment, a range count that matches
// angle_min/angle_max/angle_increment, finite range_min < range_max, a finite time_increment whose
// sweep is at most 1 s; otherwise the reason.
std::string CheckLaserScan(const sensor_msgs::msg::dds_::LaserScan_& scan);
// Empty if the odometry pose is finite with a unit quaternion; otherwise the reason.
std::string CheckOdometry(const nav_msgs::msg::dds_::Odometry_& odom);
// Empty if the IMU sample's field a reader takes is usable: the angular velocity finite and
// provided, or (`orientation`) the orientation a finite unit quaternion and provided (REP 145: a
// covariance[0] of -1 marks a field the IMU does not give); otherwise the reason.
std::string CheckImu(const sensor_msgs::msg::dds_::Imu_& imu, bool orientation);
// An initial pose (geometry_msgs/PoseWithCovarianceStamped, as rviz2's "2D Pose Estimate" and nav2
// send it): empty if it can be used in `map_frame` (finite, with an orientation, in that frame),
// else why not, naming `map_frame_key` (the config key that sets the frame).
std::string CheckInitialPose(const geometry_msgs::msg::dds_::PoseWithCovarianceStamped_& msg,
                             const std::string& map_frame, const std::string& map_frame_key);
// The x, y, yaw rows and columns of its 6x6 covariance, row-major.
std::array<double, 9> PlanarCovariance(const geometry_msgs::msg::dds_::PoseWithCovarianceStamped_& msg);
// Empty if the map is consistent: a frame id (1..256 characters), finite resolution > 0, width * height cells, values
// -1..100, a finite origin with a unit quaternion; otherwise the reason.
std::string CheckOccupancyGrid(const nav_msgs::msg::dds_::OccupancyGrid_& map);

// A checked LaserScan message as the project's scan type (mount: the laser's pose on the robot), and
// a scan as the message (time_increment carried; scan_time 0: the cores do not know it).
grid::LaserScan ToLaserScan(const sensor_msgs::msg::dds_::LaserScan_& msg, const grid::Pose2& mount = {});
sensor_msgs::msg::dds_::LaserScan_ ToLaserScanMsg(const grid::LaserScan& scan, const std::string& frame_id);

// One transform parent -> child (REP 105 frames) stamped `stamp`: the planar pose, or a full pose.
geometry_msgs::msg::dds_::TransformStamped_ ToTransform(const builtin_interfaces::msg::dds_::Time_& stamp,
                                                        const std::string& parent_frame, const std::string& child_frame,
                                                        const grid::Pose2& pose);
geometry_msgs::msg::dds_::TransformStamped_ ToTransform(const builtin_interfaces::msg::dds_::Time_& stamp,
                                                        const std::string& parent_frame, const std::string& child_frame,
                                                        const geometry_msgs::msg::dds_::Pose_& pose);
// A TFMessage holding one transform.
tf2_msgs::msg::dds_::TFMessage_ ToTfMessage(const geometry_msgs::msg::dds_::TransformStamped_& transform);

// A checked OccupancyGrid message as the map I/O library's plain map, and back. `session_start_s`
// goes to info.map_load_time: the wall-clock start of the SLAM session that built the map (a resumed
// session keeps its start), so map_server can tell a growing map from one of another session.
grid::OccupancyMap ToOccupancyMap(const nav_msgs::msg::dds_::OccupancyGrid_& msg);
nav_msgs::msg::dds_::OccupancyGrid_ ToOccupancyGridMsg(const grid::OccupancyMap& map, const std::string& frame_id,
                                                       double stamp_s, double session_start_s);
// A SLAM core's grid as the message (REP 103 cell order, -1 unknown, 0..100).
nav_msgs::msg::dds_::OccupancyGrid_ ToOccupancyGridMsg(const grid::OccupancyGrid& grid, const std::string& frame_id,
                                                       double stamp_s, double session_start_s);

}  // namespace ddslam::msgs
