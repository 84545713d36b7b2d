// The lidar_ingest process (see lidar_ingest_node.hpp).
#include "lidar_ingest_node.hpp"

#include <chrono>

#include "common/monotonic_clock.hpp"
#include "common/topics.hpp"
#include "lidar_ingest/lds01_protocol.hpp"
#include "lidar_ingest/scan_filter.hpp"
#include "lidar_ingest/scip2_protocol.hpp"
#include "runtime/msg_conversions.hpp"

namespace ddslam::lidar_ingest {

using transport::QosProfile;

LidarIngestNode::LidarIngestNode(const NodeConfig& config, transport::Node& node)
    : config_(config),
      out_(node.CreatePublisher<sensor_msgs::msg::dds_::LaserScan_>(config.output_topic, QosProfile::kSensor)),
      status_(node.CreatePublisher<ddslam_msgs::msg::dds_::FrontEndStatus_>(topics::kLidarIngestStatus,
                                                                            QosProfile::kState)) {
  if (config.publish_mount) {
    tf_static_ = node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(topics::kTfStatic, QosProfile::kLatched);
  }
  if (config.source == NodeConfig::Source::kCloud) {
    node.Subscribe<sensor_msgs::msg::dds_::PointCloud2_>(
        config.cloud.topic, QosProfile::kSensor,
        [this](const sensor_msgs::msg::dds_::PointCloud2_& in, const transport::MessageInfo&) { OnCloud(in); });
    LogInfo("slicing ", config.cloud.topic, " (heights ", config.cloud.slice.min_height_m, " to ",
            config.cloud.slice.max_height_m, " m on ", config.base_frame, ", ", SliceBeams(config.cloud.slice),
            " beams) -> ", config.output_topic);
    return;
  }
  if (config.source != NodeConfig::Source::kTopic) {
    serial_ = std::make_unique<SerialPort>(config.serial_device, config.serial_baud);
    const bool lds01 = config.source == NodeConfig::Source::kLds01;
    if (lds01) {
      protocol_ = std::make_unique<Lds01Parser>();
    } else {
      protocol_ = std::make_unique<Scip2Parser>(config.scip2);
    }
    node.AddTimer(std::chrono::milliseconds(5), [this] { PollSerial(); });
    LogInfo("reading ", lds01 ? "an LDS-01" : "a SCIP 2.0 lidar", " on ", config.serial_device, " at ",
            config.serial_baud, " baud -> ", config.output_topic);
    return;
  }
  node.Subscribe<sensor_msgs::msg::dds_::LaserScan_>(
      config.input_topic, QosProfile::kSensor,
      [this](const sensor_msgs::msg::dds_::LaserScan_& in, const transport::MessageInfo&) { OnScan(in); });
  LogInfo("forwarding ", config.input_topic, " -> ", config.output_topic);
}

void LidarIngestNode::PollSerial() {
  // Retries run on the monotonic clock (a system clock step must not stall them); scans are stamped
  // with the system clock, as a ROS driver stamps them.
  const double retry_now_s = MonotonicSeconds();
  if (!serial_->is_open()) {
    if (retry_now_s < next_open_s_) return;
    next_open_s_ = retry_now_s + config_.reconnect_period_s;
    if (!serial_->Open()) {
      serial_log_.Warn(serial_->error(), "; retrying every ", config_.reconnect_period_s, " s");
      return;
    }
    ++connects_;
    serial_->Write(protocol_->StartCommand());
    LogInfo(serial_->device(), ": connected; measurement started");
  }
  uint8_t buffer[8192];
  for (int reads = 0; reads < 16; ++reads) {
    const long n = serial_->Read(buffer, sizeof buffer);
    if (n < 0) {
      ++disconnects_;
      protocol_->Reset();
      next_open_s_ = retry_now_s + config_.reconnect_period_s;
      LogWarn(serial_->error(), ": disconnected; retrying every ", config_.reconnect_period_s, " s");
      return;
    }
    if (n == 0) return;
    for (const grid::LaserScan& scan : protocol_->Feed(buffer, static_cast<size_t>(n), WallSeconds())) {
      // A turn of the head: scan_time is the time from one turn to the next.
      const auto turn_s = static_cast<float>(scan.time_increment_s * static_cast<double>(scan.ranges_m.size()));
      Forward(scan, config_.frame_id.empty() ? "laser" : config_.frame_id, nullptr, turn_s);
    }
  }
}

void LidarIngestNode::OnScan(const sensor_msgs::msg::dds_::LaserScan_& in) {
  const std::string problem = msgs::CheckLaserScan(in);
  if (!problem.empty()) {
    CountDrop();
    bad_input_.Warn(config_.input_topic, ": dropped a scan: ", problem);
    return;
  }
  const grid::LaserScan as_sent = msgs::ToLaserScan(in);
  const BeamTimingConfig timing = EffectiveTiming(config_.beam_timing, as_sent, in.scan_time());
  if (config_.beam_timing.driver == BeamTimingDriver::kAuto && timing.Rewrites() && !driver_timing_told_) {
    driver_timing_told_ = true;
    LogInfo(config_.input_topic,
            " is declared as the LDS-01's ROS 2 driver declares its scans (360 beams of 1 deg from 0, ",
            "range_max 3.5 m, time_increment ", as_sent.time_increment_s,
            " s, scan_time 0): its beams are retimed as that driver measures them (a 0.2 s turn, the array reversed, ",
            "stamped after the turn; lidar.timing=lds01_ros2). lidar.timing=declared keeps the message's timing");
  }
  const grid::LaserScan scan = RetimeScan(as_sent, timing);  // the first beam's stamp from here on
  // A turn of the head, as the serial sources give it, when the sweep is configured.
  const float scan_time_s = timing.sweep_s > 0
                                ? static_cast<float>(scan.time_increment_s * static_cast<double>(scan.ranges_m.size()))
                                : in.scan_time();
  Forward(scan, config_.frame_id.empty() ? in.header().frame_id() : config_.frame_id,
          scan.stamp_s == as_sent.stamp_s ? &in.header().stamp() : nullptr, scan_time_s);
}

void LidarIngestNode::OnCloud(const sensor_msgs::msg::dds_::PointCloud2_& in) {
  CloudView view;
  view.height = in.height();
  view.width = in.width();
  view.point_step = in.point_step();
  view.row_step = in.row_step();
  view.is_bigendian = in.is_bigendian();
  for (const auto& f : in.fields()) view.fields.push_back({f.name(), f.offset(), f.datatype(), f.count()});
  view.data = in.data().data();
  view.size = in.data().size();
  const CheckedCloud checked = CheckCloud(view);
  if (!checked.layout) {
    CountDrop();
    bad_input_.Warn(config_.cloud.topic, ": dropped a cloud: ", checked.problem);
    return;
  }
  grid::LaserScan scan = SliceCloud(view, *checked.layout, config_.CloudMount(), config_.cloud.slice);
  scan.stamp_s = msgs::ToSeconds(in.header().stamp());
  Forward(scan, config_.frame_id.empty() ? in.header().frame_id() : config_.frame_id, &in.header().stamp(), 0.0f);
}

void LidarIngestNode::Forward(const grid::LaserScan& scan, const std::string& frame,
                              const builtin_interfaces::msg::dds_::Time_* driver_stamp, float scan_time_s) {
  const grid::LaserScan filtered = FilterScan(scan, config_.filter);
  if (filtered.ranges_m.empty()) {
    CountDrop();
    bad_input_.Warn(config_.input_topic, ": the crop leaves no beam of a scan from ", scan.angle_min_rad, " to ",
                    scan.angle_max_rad(), " rad");
    return;
  }
  sensor_msgs::msg::dds_::LaserScan_ msg = msgs::ToLaserScanMsg(filtered, frame);
  // The driver's stamp bit for bit, unless the crop dropped leading beams of a timed sweep.
  if (driver_stamp != nullptr && filtered.stamp_s == scan.stamp_s) msg.header().stamp(*driver_stamp);
  msg.scan_time(scan_time_s);
  if (tf_static_ && !mount_published_) {  // the mount, in the laser's own frame name, stamped with the first scan
    tf_static_->Publish(
        msgs::ToTfMessage(msgs::ToTransform(msg.header().stamp(), config_.base_frame, frame, config_.mount)));
    mount_published_ = true;
  }
  if (out_->Publish(msg)) ++forwarded_;
}

void LidarIngestNode::CountDrop() {
  ++dropped_;
  status_->Publish(msgs::ToFrontEndStatus(kProcess.name, forwarded_, dropped_));
}

void LidarIngestNode::Finish() {
  if (serial_) {
    serial_->Write(protocol_->StopCommand());
    LogInfo(config_.serial_device, ": ", protocol_->Summary(), ", ", connects_, " connects, ", disconnects_,
            " disconnects");
  }
  // Lossless graphs: what has arrived is forwarded, and acknowledged, before leaving.
  out_->WaitForAcknowledgments(std::chrono::seconds(30));
  status_->Publish(msgs::ToFrontEndStatus(kProcess.name, forwarded_, dropped_));
  status_->WaitForAcknowledgments(std::chrono::seconds(5));
  LogInfo("forwarded ", forwarded_, " scans, dropped ", dropped_);
}

}  // namespace ddslam::lidar_ingest
