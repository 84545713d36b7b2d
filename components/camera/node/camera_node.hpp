#pragma once
// The camera process, like ROS 2's v4l2_camera / usb_cam: frames from a V4L2 device, a video file
// or an image folder -> /camera/image_raw (bgr8 or mono8) and/or /camera/image_raw/compressed
// (jpeg), /camera/camera_info with each frame (from a calibration file of either format), and the
// mount base_link -> camera_link -> camera_optical_frame on /tf_static.
#include <memory>
#include <optional>

#include "camera/calibration.hpp"
#include "camera/image_source.hpp"
#include "common/log.hpp"
#include "node_config.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam::camera {

// Reads frames at their rate and publishes them with their camera_info.
class CameraNode {
 public:
  CameraNode(const NodeConfig& config, transport::Node& node);
  void Finish();

 private:
  void Poll();
  bool Open();
  void Publish(const Frame& frame);

  const NodeConfig& config_;
  transport::Node& node_;
  std::unique_ptr<ImageSource> source_;
  CameraCalibration calibration_;
  bool calibrated_ = false, size_checked_ = false;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::Image_>> raw_;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::CompressedImage_>> compressed_;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::CameraInfo_>> info_;
  std::unique_ptr<transport::Publisher<tf2_msgs::msg::dds_::TFMessage_>> tf_static_;
  bool device_ = false;
  double next_open_s_ = 0;                        // monotonic
  double start_wall_s_ = -1, first_stamp_s_ = 0;  // file pacing
  std::optional<Frame> next_;                     // a file's frame read ahead, waiting for its time
  uint64_t published_ = 0, failures_ = 0;
  RateLimitedLog log_;
};

}  // namespace ddslam::camera
