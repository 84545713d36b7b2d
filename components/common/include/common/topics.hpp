#pragma once
// The project's one topic-name table (ROS 2 names): every component publishes and subscribes
// through these defaults, which its configuration may rename. They are relative, as ROS 2 nodes'
// are: a process in namespace /robot2 (dds.namespace) uses /robot2/scan, one in the root /scan.
#include <string_view>

namespace ddslam::topics {

inline constexpr std::string_view kScanRaw = "scan_raw";
inline constexpr std::string_view kScan = "scan";
inline constexpr std::string_view kOdomRaw = "odom_raw";
inline constexpr std::string_view kPoints = "points";  // a 3D lidar's sensor_msgs/PointCloud2
inline constexpr std::string_view kOdom = "odom";
inline constexpr std::string_view kJointStates = "joint_states";
inline constexpr std::string_view kImu = "imu";  // sensor_msgs/Imu (the TurtleBot3 publishes it at 200 Hz)
inline constexpr std::string_view kCameraImage = "camera/image_raw";
inline constexpr std::string_view kCameraImageCompressed = "camera/image_raw/compressed";
inline constexpr std::string_view kCameraInfo = "camera/camera_info";
inline constexpr std::string_view kCameraGroundTruth = "camera/ground_truth";
inline constexpr std::string_view kArucoDebugImage = "aruco/debug_image";
inline constexpr std::string_view kArucoStatus = "aruco/status";
inline constexpr std::string_view kLandmarksRaw = "landmarks_raw";
inline constexpr std::string_view kLandmarks = "landmarks";
// Sightings of the other robots (ddslam_msgs/LandmarkObservationArray, marker_id: the robot seen).
inline constexpr std::string_view kRobotSightings = "robot_sightings";
inline constexpr std::string_view kArucoMarkers = "aruco/markers";
inline constexpr std::string_view kGroundTruth = "ground_truth";
inline constexpr std::string_view kPose = "pose";
inline constexpr std::string_view kInitialPose = "initialpose";
inline constexpr std::string_view kTrajectory = "trajectory";
inline constexpr std::string_view kMap = "map";
inline constexpr std::string_view kLandmarkMap = "landmark_map";
inline constexpr std::string_view kLandmarkMarkers = "landmark_map/markers";
inline constexpr std::string_view kParticles = "particles";
inline constexpr std::string_view kTf = "tf";
inline constexpr std::string_view kTfStatic = "tf_static";
inline constexpr std::string_view kSlamStatus = "slam/status";
inline constexpr std::string_view kLidarIngestStatus = "lidar_ingest/status";
inline constexpr std::string_view kOdometryStatus = "odometry/status";
inline constexpr std::string_view kSaveMapRequest = "map_server/save_map/request";
inline constexpr std::string_view kSaveMapResponse = "map_server/save_map/response";

}  // namespace ddslam::topics
