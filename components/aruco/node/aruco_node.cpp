// The aruco process (see aruco_node.hpp).
#include "aruco_node.hpp"

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "aruco/marker_measurement.hpp"
#include "camera/calibration_file.hpp"
#include "image_messages.hpp"
#include "runtime/msg_conversions.hpp"
#include "runtime/node_runner.hpp"

namespace ddslam::aruco {

using transport::QosProfile;
namespace dm = ddslam_msgs::msg::dds_;

ArucoNode::ArucoNode(const NodeConfig& config, transport::Node& node)
    : config_(config),
      detector_(config.detector),
      mounts_(config.base_frame),
      out_(node.CreatePublisher<dm::LandmarkObservationArray_>(config.output_topic, QosProfile::kSensor)),
      markers_(
          node.CreatePublisher<visualization_msgs::msg::dds_::MarkerArray_>(config.markers_topic, QosProfile::kSensor)),
      status_(node.CreatePublisher<dm::DetectorStatus_>(config.status_topic, QosProfile::kState)) {
  if (config.debug_image) {
    debug_ = node.CreatePublisher<sensor_msgs::msg::dds_::Image_>(config.debug_image_topic, QosProfile::kSensor);
  }
  if (!config.calibration_file.empty()) {
    try {
      calibration_ = camera::LoadCalibrationFile(config.calibration_file);
    } catch (const camera::CalibrationError& e) {
      throw InputError(std::string("aruco.calibration_file: ") + e.what());
    }
    LogInfo("calibration from ", config.calibration_file, " (fx ", calibration_->fx(), ", fy ", calibration_->fy(),
            ")");
  } else {
    node.Subscribe<sensor_msgs::msg::dds_::CameraInfo_>(
        config.camera_info_topic, QosProfile::kSensor,
        [this](const sensor_msgs::msg::dds_::CameraInfo_& m, const transport::MessageInfo&) { OnCameraInfo(m); });
  }
  if (config.mount_from_tf_static) {
    tf_static_topic_ = node.Resolve(topics::kTfStatic);
    node.Subscribe<tf2_msgs::msg::dds_::TFMessage_>(
        topics::kTfStatic, QosProfile::kLatched, [this](const tf2_msgs::msg::dds_::TFMessage_& m, const auto&) {
          if (const size_t ignored = mounts_.Add(m); ignored > 0) {
            bad_side_input_.Warn(tf_static_topic_, ": ignored ", ignored, " non-finite or non-unit transforms");
          }
          FlushPending(false);
        });
  }
  if (config.compressed_input) {
    node.Subscribe<sensor_msgs::msg::dds_::CompressedImage_>(
        config.compressed_topic, QosProfile::kSensor,
        [this](const sensor_msgs::msg::dds_::CompressedImage_& m, const transport::MessageInfo&) {
          cv::Mat grey;
          const std::string problem = camera::ToGrey(m, grey);
          OnFrame(problem, std::move(grey), m.header());
        });
  } else {
    node.Subscribe<sensor_msgs::msg::dds_::Image_>(
        config.image_topic, QosProfile::kSensor,
        [this](const sensor_msgs::msg::dds_::Image_& m, const transport::MessageInfo&) {
          cv::Mat grey;
          const std::string problem = camera::ToGrey(m, grey);
          OnFrame(problem, std::move(grey), m.header());
        });
  }
  node.AddTimer(std::chrono::milliseconds(20), [this] { FlushPending(false); });
  LogInfo("detecting ", config.dictionary, " markers of ", config.marker_size_m, " m on ",
          config.compressed_input ? config.compressed_topic : config.image_topic, " -> ", config.output_topic);
}

void ArucoNode::Drop(const std::string& topic, const std::string& problem) {
  ++dropped_;
  last_drop_reason_ = topic + ": " + problem;
  bad_input_.Warn(topic, ": dropped a frame: ", problem);
}

void ArucoNode::OnFrame(const std::string& problem, cv::Mat grey, const std_msgs::msg::dds_::Header_& header) {
  ++received_;
  const std::string& topic = config_.compressed_input ? config_.compressed_topic : config_.image_topic;
  std::string bad = problem;
  if (bad.empty()) {
    const double stamp_s = msgs::ToSeconds(header.stamp());
    if (!std::isfinite(stamp_s) || stamp_s < 0) bad = "stamp is not a valid time";
  }
  if (!bad.empty()) {
    Drop(topic, bad);
    PublishStatus(header, 0, 0);
    return;
  }
  // Held until the first camera_info and the camera's mount (discovery order must not lose
  // frames, nor measure them from the wrong place); in arrival order.
  if (!pending_.empty() || !calibration_ || !MountKnown(header.frame_id())) {
    if (pending_.size() >= 64) {  // bounded: the oldest goes now, measured if it can be
      if (calibration_) {
        Process(pending_.front().grey, pending_.front().header);
      } else {
        Drop(topic, "no camera_info yet and 64 frames already waiting");
        PublishStatus(pending_.front().header, 0, 0);
      }
      pending_.pop_front();
    }
    pending_.push_back({std::move(grey), header, std::chrono::steady_clock::now()});
    FlushPending(false);
    return;
  }
  Process(grey, header);
}

bool ArucoNode::MountKnown(const std::string& frame) const {
  return !config_.mount_from_tf_static || mounts_.Find(frame).has_value() || waited_for_mount_.count(frame) > 0;
}

void ArucoNode::OnCameraInfo(const sensor_msgs::msg::dds_::CameraInfo_& info) {
  camera::CameraCalibration calibration;
  const std::string problem = camera::FromCameraInfoMsg(info, calibration);
  if (!problem.empty()) {
    bad_side_input_.Warn(config_.camera_info_topic, ": ignored a camera_info: ", problem);
    return;
  }
  if (!calibration_) {
    LogInfo("calibration from ", config_.camera_info_topic, ": ", calibration.width_px, "x", calibration.height_px,
            ", fx ", calibration.fx(), ", fy ", calibration.fy());
  }
  const bool size_changed = calibration_ && (calibration_->width_px != calibration.width_px ||
                                             calibration_->height_px != calibration.height_px);
  if (size_changed) size_warned_ = false;
  calibration_ = calibration;
  FlushPending(false);
}

void ArucoNode::FlushPending(bool at_end) {
  const auto now = std::chrono::steady_clock::now();
  while (!pending_.empty()) {
    Pending& front = pending_.front();
    const double waited_s = std::chrono::duration<double>(now - front.arrived).count();
    if (!calibration_) {
      if (!at_end && waited_s < config_.calibration_wait_s) return;
      Drop(config_.camera_info_topic, "no camera_info within calibration_wait_s (" +
                                          std::to_string(config_.calibration_wait_s) + " s) of the frame");
      PublishStatus(front.header, 0, 0);
    } else if (MountKnown(front.header.frame_id()) || at_end || waited_s >= config_.mount_wait_s) {
      // Past mount_wait_s: with aruco.camera_mount (logged), and this frame's later images wait no more.
      if (!MountKnown(front.header.frame_id())) waited_for_mount_.insert(front.header.frame_id());
      Process(front.grey, front.header);
    } else {
      return;
    }
    pending_.pop_front();
  }
}
Eigen::Isometry3d ArucoNode::MountOf(const std::string& frame) {
  std::optional<Eigen::Isometry3d> mount;
  if (config_.mount_from_tf_static) mount = mounts_.Find(frame);
  const std::string source = mount ? "/tf_static (" + config_.base_frame + " -> " + frame + ")" : "aruco.camera_mount";
  if (source != mount_source_) {
    mount_source_ = source;
    LogInfo("camera mount from ", source);
  }
  return mount ? *mount : OpticalMount(config_.mount_x_m, config_.mount_y_m, config_.mount_z_m, config_.mount_yaw_rad);
}

void ArucoNode::Process(const cv::Mat& grey, const std_msgs::msg::dds_::Header_& header) {
  const camera::CameraCalibration& calibration = *calibration_;
  if (!size_warned_) {
    const std::string warning = camera::CheckFrameSize(calibration, grey.cols, grey.rows);
    if (!warning.empty()) LogWarn(config_.image_topic, ": ", warning);
    size_warned_ = true;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Detection> detections = detector_.Detect(grey);
  const Eigen::Isometry3d mount = MountOf(header.frame_id());
  dm::LandmarkObservationArray_ out;
  out.header().stamp(header.stamp());
  out.header().frame_id(config_.base_frame);
  visualization_msgs::msg::dds_::MarkerArray_ markers;
  for (const Detection& d : detections) {
    const auto size = config_.marker_sizes_m.find(d.id);
    const double side_m = size != config_.marker_sizes_m.end() ? size->second : config_.marker_size_m;
    const std::optional<MarkerMeasurement> m = MeasureMarker(d, side_m, calibration, mount, config_.noise);
    if (!m || m->range_m > config_.max_range_m) continue;
    dm::LandmarkObservation_ o;
    o.marker_id(d.id);
    o.range_m(m->range_m);
    o.bearing_rad(m->bearing_rad);
    o.covariance({m->covariance[0], m->covariance[1], m->covariance[2], m->covariance[3]});
    o.has_marker_pose(true);
    o.marker_pose().position().x(m->position_m.x());
    o.marker_pose().position().y(m->position_m.y());
    o.marker_pose().position().z(m->position_m.z());
    o.marker_pose().orientation().x(m->orientation.x());
    o.marker_pose().orientation().y(m->orientation.y());
    o.marker_pose().orientation().z(m->orientation.z());
    o.marker_pose().orientation().w(m->orientation.w());
    out.observations().push_back(o);
    visualization_msgs::msg::dds_::Marker_ v;
    v.header() = out.header();
    v.ns("aruco");
    v.id(d.id);
    v.type(1);    // CUBE: the marker's plate
    v.action(0);  // ADD
    v.pose(o.marker_pose());
    v.scale().x(side_m);
    v.scale().y(side_m);
    v.scale().z(0.01);
    v.color().r(1.0f);
    v.color().g(0.6f);
    v.color().a(0.9f);
    v.lifetime().nanosec(500000000);  // gone half a second after the marker was last seen
    v.text(std::to_string(d.id));
    markers.markers().push_back(v);
  }
  const double detect_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++processed_;
  detected_ += out.observations().size();
  out_->Publish(out);
  if (!markers.markers().empty()) markers_->Publish(markers);
  if (debug_) {
    cv::Mat annotated;
    cv::cvtColor(grey, annotated, cv::COLOR_GRAY2BGR);
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    for (const Detection& d : detections) {
      corners.emplace_back(d.corners.begin(), d.corners.end());
      ids.push_back(d.id);
    }
    cv::aruco::drawDetectedMarkers(annotated, corners, ids);
    debug_->Publish(camera::ToImageMsg(annotated, msgs::ToSeconds(header.stamp()), header.frame_id()));
  }
  PublishStatus(header, static_cast<uint32_t>(out.observations().size()), detect_s);
}

void ArucoNode::PublishStatus(const std_msgs::msg::dds_::Header_& header, uint32_t markers, double detect_s) {
  dm::DetectorStatus_ s;
  s.header().stamp(header.stamp());
  s.header().frame_id(config_.base_frame);
  s.frames_received(static_cast<uint32_t>(received_));
  s.frames_processed(static_cast<uint32_t>(processed_));
  s.frames_dropped(static_cast<uint32_t>(dropped_));
  s.markers_detected(static_cast<uint32_t>(detected_));
  s.markers_last_frame(markers);
  s.detect_time_s(detect_s);
  s.last_drop_reason(last_drop_reason_);
  status_->Publish(s);
}

void ArucoNode::Finish() {
  FlushPending(true);  // what waits for a mount is measured with the configured one; without a calibration, dropped
  // Lossless graphs: every observation is acknowledged before leaving.
  out_->WaitForAcknowledgments(std::chrono::seconds(30));
  const auto& c = detector_.counters();
  LogInfo("received ", received_, " frames, processed ", processed_, ", dropped ", dropped_, "; ", detected_,
          " markers (extra passes found: contrast ", c.found_contrast, ", upscaled ", c.found_upscaled, ", tracked ",
          c.found_tracked, ")");
}

}  // namespace ddslam::aruco
