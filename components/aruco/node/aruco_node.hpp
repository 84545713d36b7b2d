#pragma once
// The aruco process: camera frames (sensor_msgs/Image or CompressedImage) and their CameraInfo (or
// a calibration file) in; per frame, the ArUco markers seen as range/bearing observations in
// base_link with a covariance on /landmarks (the observation message the replay and the simulator
// send, so fastslam takes either), rviz2/Foxglove markers on /aruco/markers, an optional annotated
// image, and a DetectorStatus with the counts.
#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <set>

#include "aruco/marker_detector.hpp"
#include "camera/calibration.hpp"
#include "common/log.hpp"
#include "ddslam_msgs.h"
#include "node_config.hpp"
#include "optical_mounts.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "transport/node.hpp"
#include "visualization_msgs.h"

namespace ddslam::aruco {

// Checks each frame, detects and measures its markers, publishes the observations.
class ArucoNode {
 public:
  ArucoNode(const NodeConfig& config, transport::Node& node);
  void Finish();

 private:
  // A frame waiting for the first camera_info or its mount.
  struct Pending {
    cv::Mat grey;
    std_msgs::msg::dds_::Header_ header;
    std::chrono::steady_clock::time_point arrived;
  };
  void OnFrame(const std::string& problem, cv::Mat grey, const std_msgs::msg::dds_::Header_& header);
  void OnCameraInfo(const sensor_msgs::msg::dds_::CameraInfo_& info);
  // Processes the held frames that can be (calibration and mount known, or the mount's wait over),
  // in order; drops those whose calibration wait is over; `at_end`: every wait is over.
  void FlushPending(bool at_end);
  bool MountKnown(const std::string& frame) const;
  void Process(const cv::Mat& grey, const std_msgs::msg::dds_::Header_& header);
  Eigen::Isometry3d MountOf(const std::string& frame);
  void Drop(const std::string& topic, const std::string& problem);
  void PublishStatus(const std_msgs::msg::dds_::Header_& header, uint32_t markers, double detect_s);

  const NodeConfig& config_;
  MarkerDetector detector_;
  std::optional<camera::CameraCalibration> calibration_;
  OpticalMounts mounts_;
  std::string mount_source_;                // what the last frame's mount came from (logged when it changes)
  std::set<std::string> waited_for_mount_;  // frames whose mount wait ran out: not waited for again
  std::deque<Pending> pending_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::LandmarkObservationArray_>> out_;
  std::unique_ptr<transport::Publisher<visualization_msgs::msg::dds_::MarkerArray_>> markers_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::DetectorStatus_>> status_;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::Image_>> debug_;
  RateLimitedLog bad_input_;       // frames
  RateLimitedLog bad_side_input_;  // camera_info, /tf_static
  std::string tf_static_topic_;    // as the node resolved it (for warnings)
  bool size_warned_ = false;
  uint64_t received_ = 0, processed_ = 0, dropped_ = 0, detected_ = 0;
  std::string last_drop_reason_;
};

}  // namespace ddslam::aruco
