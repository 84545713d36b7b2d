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

namespace {

// A 3D mount as a message pose (the slice's ZYX Euler angles as a quaternion).
geometry_msgs::msg::dds_::Pose_ MountPose(const Mount3& mount) {
  const Eigen::Quaterniond q(ToIsometry(mount).linear());
  geometry_msgs::msg::dds_::Pose_ pose;
  pose.position().x(mount.x_m);
  pose.position().y(mount.y_m);
  pose.position().z(mount.z_m);
  pose.orientation().x(q.x());
  pose.orientation().y(q.y());
  pose.orientation().z(q.z());
  pose.orientation().w(q.w());
  return pose;
}

}  // namespace

LidarIngestNode::LidarIngestNode(const NodeConfig& config, transport::Node& node)
    : config_(config),
      out_(node.CreatePublisher<sensor_msgs::msg::dds_::LaserScan_>(config.output_topic, QosProfile::kSensor)),
      status_(node.CreatePublisher<ddslam_msgs::msg::dds_::FrontEndStatus_>(topics::kLidarIngestStatus,
                                                                            QosProfile::kState)),
      serial_frame_(config.frame_id.empty() ? node.Frame("laser") : config.frame_id) {
  if (config.publish_mount) {
    tf_static_ = node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(topics::kTfStatic, QosProfile::kLatched);
  }
  if (config.source == NodeConfig::Source::kCloud) {
    node.Subscribe<sensor_msgs::msg::dds_::PointCloud2_>(
        config.cloud.topic, QosProfile::kSensor,
        [this](const sensor_msgs::msg::dds_::PointCloud2_& in, const transport::MessageInfo&) { OnCloud(in); });
    if (config.cloud.use_tf_static_mount) {
      node.Subscribe<tf2_msgs::msg::dds_::TFMessage_>(
          topics::kTfStatic, QosProfile::kLatched, [this](const tf2_msgs::msg::dds_::TFMessage_& m, const auto&) {
            for (const auto& t : m.transforms()) {
              const auto& v = t.transform().translation();
              const auto& q = t.transform().rotation();
              const std::string problem = tf_static_mounts_.Add(t.header().frame_id(), t.child_frame_id(),
                                                                {v.x(), v.y(), v.z()}, {q.w(), q.x(), q.y(), q.z()});
              if (!problem.empty()) bad_input_.Warn("/tf_static: ignored ", t.child_frame_id(), ": ", problem);
            }
            ReleaseHeldClouds();
          });
      node.AddTimer(std::chrono::milliseconds(50), [this] { ReleaseHeldClouds(); });
    }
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
      Forward(scan, serial_frame_, nullptr, turn_s);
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
  if (held_clouds_.empty()) {  // else behind the held ones, in order
    if (const std::optional<Mount3> mount = CloudMountFor(in.header().frame_id())) return SliceAndForward(in, *mount);
  }
  if (!first_cloud_wall_s_) first_cloud_wall_s_ = MonotonicSeconds();
  held_clouds_.push_back(in);
  ReleaseHeldClouds();
}

std::optional<Mount3> LidarIngestNode::CloudMountFor(const std::string& frame) {
  if (!mount_decided_) {  // once: /tf_static's chain when it is there, else (after the wait) the configuration
    const std::optional<Mount3> chain =
        config_.cloud.use_tf_static_mount ? tf_static_mounts_.MountOf(config_.base_frame, frame) : std::nullopt;
    if (!chain && config_.cloud.use_tf_static_mount && !cloud_wait_over_) return std::nullopt;  // still waiting
    mount_decided_ = true;
    mount_from_tf_ = chain.has_value();
    const Mount3 m = chain.value_or(config_.CloudMount());
    LogInfo("cloud mount ", config_.base_frame, " -> ", frame,
            mount_from_tf_ ? " from /tf_static: "
                           : " configured (lidar_ingest.mount, cloud.height_m, roll_rad, pitch_rad): ",
            "x ", m.x_m, " y ", m.y_m, " z ", m.z_m, " m, roll ", m.roll_rad, " pitch ", m.pitch_rad, " yaw ",
            m.yaw_rad, " rad");
  }
  // The configured mount, once chosen, is never read back from /tf_static (where this process publishes it).
  if (mount_from_tf_) {
    if (const std::optional<Mount3> chain = tf_static_mounts_.MountOf(config_.base_frame, frame)) return chain;
  }
  return config_.CloudMount();
}

void LidarIngestNode::ReleaseHeldClouds() {
  if (held_clouds_.empty()) return;
  const std::string frame = held_clouds_.front().header().frame_id();
  const bool known = tf_static_mounts_.MountOf(config_.base_frame, frame).has_value();
  const bool waited =
      MonotonicSeconds() - *first_cloud_wall_s_ >= config_.cloud.mount_wait_s || held_clouds_.size() > 100;
  if (!known && !waited) return;
  if (!known) {
    LogWarn("no ", config_.base_frame, " -> ", frame, " on /tf_static within ", config_.cloud.mount_wait_s,
            " s of the first cloud: the configured mount");
  }
  cloud_wait_over_ = true;
  std::deque<sensor_msgs::msg::dds_::PointCloud2_> held = std::move(held_clouds_);
  held_clouds_.clear();
  for (const auto& cloud : held) SliceAndForward(cloud, *CloudMountFor(cloud.header().frame_id()));
}

void LidarIngestNode::SliceAndForward(const sensor_msgs::msg::dds_::PointCloud2_& in, const Mount3& mount) {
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
  grid::LaserScan scan = SliceCloud(view, *checked.layout, mount, config_.cloud.slice);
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
  if (tf_static_ && !mount_published_ && !mount_from_tf_) {  // the mount, in the laser's frame, with the first scan
    tf_static_->Publish(msgs::ToTfMessage(
        config_.source == NodeConfig::Source::kCloud
            ? msgs::ToTransform(msg.header().stamp(), config_.base_frame, frame, MountPose(config_.CloudMount()))
            : msgs::ToTransform(msg.header().stamp(), config_.base_frame, frame, config_.mount)));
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
