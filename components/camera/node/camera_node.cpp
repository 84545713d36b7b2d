// The camera process (see camera_node.hpp).
#include "camera_node.hpp"

#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "camera/calibration_file.hpp"
#include "camera_mounts.hpp"
#include "common/monotonic_clock.hpp"
#include "image_messages.hpp"
#include "runtime/msg_conversions.hpp"
#include "runtime/node_runner.hpp"

namespace ddslam::camera {

using transport::QosProfile;

CameraNode::CameraNode(const NodeConfig& config, transport::Node& node) : config_(config), node_(node) {
  if (!config.calibration_file.empty()) {
    try {
      calibration_ = LoadCalibrationFile(config.calibration_file);
      calibrated_ = true;
    } catch (const CalibrationError& e) {
      throw InputError(std::string("camera.calibration_file: ") + e.what());
    }
  }
  if (config.publish_raw)
    raw_ = node.CreatePublisher<sensor_msgs::msg::dds_::Image_>(config.image_topic, QosProfile::kSensor);
  if (config.publish_compressed) {
    compressed_ =
        node.CreatePublisher<sensor_msgs::msg::dds_::CompressedImage_>(config.compressed_topic, QosProfile::kSensor);
  }
  info_ = node.CreatePublisher<sensor_msgs::msg::dds_::CameraInfo_>(config.camera_info_topic, QosProfile::kSensor);
  if (config.publish_mount) {
    tf_static_ = node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(topics::kTfStatic, QosProfile::kLatched);
    tf_static_->Publish(CameraMountTransforms(WallSeconds(), config.base_frame, config.camera_frame, config.frame_id,
                                              config.mount_x_m, config.mount_y_m, config.mount_z_m,
                                              config.mount_yaw_rad));
  }
  const std::string& s = config.source;
  device_ = s.rfind("device:", 0) == 0 || s.rfind("/dev/", 0) == 0;
  if (!device_) {
    try {
      source_ = OpenImageSource(s, config.settings);
    } catch (const std::runtime_error& e) {
      throw InputError(std::string("camera.source: ") + e.what());
    }
    LogInfo("publishing ", source_->Describe(), " at x", config.playback_rate, " -> ",
            config.publish_raw ? config.image_topic : config.compressed_topic);
  }
  if (!calibrated_) LogWarn("no camera.calibration_file: camera_info goes out uncalibrated (K all zero)");
  node.AddTimer(std::chrono::milliseconds(1), [this] { Poll(); });
}

bool CameraNode::Open() {
  const double now_s = MonotonicSeconds();
  if (now_s < next_open_s_) return false;
  next_open_s_ = now_s + config_.reconnect_period_s;
  try {
    source_ = OpenImageSource(config_.source, config_.settings);
  } catch (const std::runtime_error& e) {
    log_.Warn(e.what(), "; retrying every ", config_.reconnect_period_s, " s");
    return false;
  }
  LogInfo("opened ", source_->Describe());
  return true;
}

void CameraNode::Poll() {
  if (!source_ && !(device_ && Open())) return;
  if (device_) {  // a device paces itself: read blocks until its next frame
    std::optional<Frame> frame = source_->Next();
    if (!frame) {
      ++failures_;
      LogWarn(source_->error(), "; reopening every ", config_.reconnect_period_s, " s");
      source_.reset();
      return;
    }
    Publish(*frame);
    return;
  }
  if (!next_) {
    next_ = source_->Next();
    if (!next_) {
      LogInfo(source_->Describe(), ": end after ", published_, " frames");
      if (config_.exit_at_end) node_.Stop();
      source_.reset();
      return;
    }
  }
  // Files are paced by their own clock from the first frame, scaled by the playback rate.
  const double now_s = MonotonicSeconds();
  if (start_wall_s_ < 0) start_wall_s_ = now_s, first_stamp_s_ = next_->stamp_s;
  if (now_s < start_wall_s_ + (next_->stamp_s - first_stamp_s_) / config_.playback_rate) return;
  Publish(*next_);
  next_.reset();
}

void CameraNode::Publish(const Frame& frame) {
  if (!size_checked_ && calibrated_) {
    const std::string warning = CheckFrameSize(calibration_, frame.image.cols, frame.image.rows);
    if (!warning.empty()) LogWarn(config_.calibration_file, ": ", warning);
  }
  size_checked_ = true;
  const double stamp_s = device_ || !config_.use_file_stamps ? WallSeconds() : frame.stamp_s;
  cv::Mat image = frame.image;
  if (config_.mono && image.channels() == 3) cv::cvtColor(image, image, cv::COLOR_BGR2GRAY);
  if (!config_.mono && image.channels() == 1) cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
  const CameraCalibration info = CalibrationForFrame(calibrated_ ? &calibration_ : nullptr, image.cols, image.rows);
  info_->Publish(ToCameraInfoMsg(info, stamp_s, config_.frame_id));
  if (raw_) raw_->Publish(ToImageMsg(image, stamp_s, config_.frame_id));
  if (compressed_) compressed_->Publish(ToCompressedMsg(image, stamp_s, config_.frame_id, config_.jpeg_quality));
  ++published_;
}

void CameraNode::Finish() {
  if (raw_) raw_->WaitForAcknowledgments(std::chrono::seconds(10));
  if (compressed_) compressed_->WaitForAcknowledgments(std::chrono::seconds(10));
  LogInfo("published ", published_, " frames",
          failures_ > 0 ? ", " + std::to_string(failures_) + " device failures" : "");
}

}  // namespace ddslam::camera
