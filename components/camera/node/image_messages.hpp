#pragma once
// sensor_msgs Image / CompressedImage / CameraInfo <-> OpenCV and the calibration struct, with the
// checks every receiver runs before it trusts a frame (shared by camera, aruco and the replay).
#include <opencv2/core.hpp>
#include <string>

#include "camera/calibration.hpp"
#include "sensor_msgs.h"

namespace ddslam::camera {

// Largest frame accepted from the wire (pixels per side): 8192 x 8192 covers any camera here.
inline constexpr uint32_t kMaxImageSidePx = 8192;

// A frame as 8-bit grey; "" on success, else why it was dropped (unknown encoding, data size that
// disagrees with width x height x channels or step, big-endian 16-bit, empty, oversized).
// Encodings: mono8, bgr8, rgb8, bgra8, rgba8.
std::string ToGrey(const sensor_msgs::msg::dds_::Image_& image, cv::Mat& grey);
// A compressed frame (jpeg or png: cv::imdecode) as grey; truncated or undecodable data is an error.
std::string ToGrey(const sensor_msgs::msg::dds_::CompressedImage_& image, cv::Mat& grey);

// An 8-bit grey (mono8) or BGR (bgr8) frame as a message.
sensor_msgs::msg::dds_::Image_ ToImageMsg(const cv::Mat& image, double stamp_s, const std::string& frame_id);
// JPEG at `quality` (format "jpeg", as image_transport's compressed publisher writes it); png when
// `png` is set (lossless, "png").
sensor_msgs::msg::dds_::CompressedImage_ ToCompressedMsg(const cv::Mat& image, double stamp_s,
                                                         const std::string& frame_id, int quality, bool png = false);

sensor_msgs::msg::dds_::CameraInfo_ ToCameraInfoMsg(const CameraCalibration& calibration, double stamp_s,
                                                    const std::string& frame_id);
// The calibration a CameraInfo carries; "" when it is usable, else why not (CheckCalibration; an
// all-zero K means "uncalibrated" in ROS).
std::string FromCameraInfoMsg(const sensor_msgs::msg::dds_::CameraInfo_& info, CameraCalibration& calibration);

}  // namespace ddslam::camera
