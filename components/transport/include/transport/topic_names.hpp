#pragma once
// ROS 2 topic names and their DDS spelling (`/scan` <-> `rt/scan`), and the project's topic table.
#include <optional>
#include <string>
#include <string_view>

namespace ddslam::transport {

// "/scan" -> "rt/scan". Throws std::invalid_argument naming the topic when it is not a valid
// fully qualified ROS 2 name (leading '/', [A-Za-z0-9_/] only, no empty or digit-led tokens).
std::string DdsTopicName(std::string_view ros_name);

// "rt/scan" -> "/scan"; nullopt for DDS topics that are not ROS topics (no "rt/" prefix).
std::optional<std::string> RosTopicName(std::string_view dds_name);

// The one topic-name table: every component publishes and subscribes through these defaults.
namespace topics {
inline constexpr std::string_view kScanRaw = "/scan_raw";
inline constexpr std::string_view kScan = "/scan";
inline constexpr std::string_view kOdomRaw = "/odom_raw";
inline constexpr std::string_view kOdom = "/odom";
inline constexpr std::string_view kJointStates = "/joint_states";
inline constexpr std::string_view kImageCompressed = "/image_raw/compressed";
inline constexpr std::string_view kLandmarksRaw = "/landmarks_raw";
inline constexpr std::string_view kLandmarks = "/landmarks";
inline constexpr std::string_view kArucoMarkers = "/aruco/markers";
inline constexpr std::string_view kGroundTruth = "/ground_truth";
inline constexpr std::string_view kPose = "/pose";
inline constexpr std::string_view kTrajectory = "/trajectory";
inline constexpr std::string_view kMap = "/map";
inline constexpr std::string_view kLandmarkMap = "/landmark_map";
inline constexpr std::string_view kLandmarkMarkers = "/landmark_map/markers";
inline constexpr std::string_view kParticles = "/particles";
inline constexpr std::string_view kTf = "/tf";
inline constexpr std::string_view kTfStatic = "/tf_static";
inline constexpr std::string_view kSlamStatus = "/slam/status";
inline constexpr std::string_view kSaveMapRequest = "/map_server/save_map/request";
inline constexpr std::string_view kSaveMapResponse = "/map_server/save_map/response";
}  // namespace topics

}  // namespace ddslam::transport
