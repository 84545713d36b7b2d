// The tinyslam process: /scan + /odom in; /pose, tf map->odom, /trajectory, /map and /slam/status out.
// Thin glue: checks every message, converts it, hands it to the core, publishes the results.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>

#include "common/component.hpp"
#include "common/log.hpp"
#include "common/msg_conversions.hpp"
#include "common/static_mounts.hpp"
#include "ddslam_msgs.h"
#include "nav_msgs.h"
#include "node_config.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "tinyslam/odometry_buffer.hpp"
#include "tinyslam/tiny_slam.hpp"
#include "transport/node.hpp"

namespace ddslam::tinyslam {
namespace {

using transport::QosProfile;
namespace gm = geometry_msgs::msg::dds_;

// Converts a checked LaserScan to the core's scan.
Scan ToScan(const sensor_msgs::msg::dds_::LaserScan_& msg, const grid::Pose2& mount) {
  Scan s;
  s.stamp_s = msgs::ToSeconds(msg.header().stamp());
  s.angle_min_rad = msg.angle_min();
  s.angle_max_rad = msg.angle_max();
  s.angle_increment_rad = msg.angle_increment();
  s.range_min_m = msg.range_min();
  s.range_max_m = msg.range_max();
  s.ranges_m = msg.ranges();
  s.mount = mount;
  return s;
}

// The running process: owns the core, the DDS endpoints and the pairing of scans with odometry.
class TinySlamNode {
 public:
  TinySlamNode(const NodeConfig& config, transport::Node& node)
      : config_(config),
        node_(node),
        slam_(config.core),
        pose_pub_(node.CreatePublisher<gm::PoseWithCovarianceStamped_>(transport::topics::kPose, QosProfile::kState)),
        tf_pub_(node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(transport::topics::kTf, QosProfile::kState)),
        path_pub_(node.CreatePublisher<nav_msgs::msg::dds_::Path_>(transport::topics::kTrajectory, QosProfile::kState)),
        map_pub_(
            node.CreatePublisher<nav_msgs::msg::dds_::OccupancyGrid_>(transport::topics::kMap, QosProfile::kLatched)),
        status_pub_(node.CreatePublisher<ddslam_msgs::msg::dds_::SlamStatus_>(transport::topics::kSlamStatus,
                                                                              QosProfile::kState)),
        mounts_(config.base_frame, config.laser_mount, "tinyslam.laser_mount", config.use_tf_static_mount) {
    node.Subscribe<sensor_msgs::msg::dds_::LaserScan_>(
        config.scan_topic, QosProfile::kSensor,
        [this](const sensor_msgs::msg::dds_::LaserScan_& m, const transport::MessageInfo&) {
          OnScan(m);
          PublishCountersIfChanged();
        });
    node.Subscribe<nav_msgs::msg::dds_::Odometry_>(
        config.odom_topic, QosProfile::kSensor,
        [this](const nav_msgs::msg::dds_::Odometry_& m, const transport::MessageInfo&) {
          OnOdometry(m);
          PublishCountersIfChanged();
        });
    mounts_.Subscribe(node, bad_input_);
    path_.header().frame_id(config.map_frame);
  }

  void Finish() {
    PublishMap();
    PublishTrajectory();
    // The final map must reach the map server (and anyone saving it) before the process leaves.
    map_pub_->WaitForAcknowledgments(std::chrono::seconds(10));
    path_pub_->WaitForAcknowledgments(std::chrono::seconds(10));
    pose_pub_->WaitForAcknowledgments(std::chrono::seconds(10));
    status_pub_->WaitForAcknowledgments(std::chrono::seconds(10));
    std::vector<double> times = update_times_s_;
    std::sort(times.begin(), times.end());
    const auto pct = [&](double q) { return times.empty() ? 0.0 : times[static_cast<size_t>(q * (times.size() - 1))]; };
    LogInfo("processed ", processed_, " scans, skipped ", skipped_, ", rejected ", rejected_, "; update time median ",
            pct(0.5) * 1e3, " ms, p95 ", pct(0.95) * 1e3, " ms, max ", pct(1.0) * 1e3, " ms");
  }

 private:
  void OnScan(const sensor_msgs::msg::dds_::LaserScan_& msg) {
    const std::string problem = msgs::CheckLaserScan(msg);
    if (!problem.empty()) {
      ++rejected_;
      bad_input_.Warn(config_.scan_topic, ": dropped a scan: ", problem);
      return;
    }
    Scan scan = ToScan(msg, mounts_.MountFor(msg.header().frame_id()));
    // A stamp at or before the newest scan seen is a duplicate (e.g. a transient-local writer
    // re-sending history after a re-match) or out of order: processing it would corrupt the map.
    if (scan.stamp_s <= newest_scan_stamp_s_) {
      ++rejected_;
      bad_input_.Warn(config_.scan_topic, ": dropped a scan stamped ", scan.stamp_s, " s, not after the previous one (",
                      newest_scan_stamp_s_, " s)");
      return;
    }
    newest_scan_stamp_s_ = scan.stamp_s;
    pending_.push_back(std::move(scan));
    ProcessReadyScans();
  }

  // A status after every scan event, so a lossless driver (ddslam run) can tell when every scan it
  // sent has been processed, skipped or rejected: scans that were not processed get a counters-only
  // status (update_time_s 0).
  void PublishCountersIfChanged() {
    if (processed_ + skipped_ + rejected_ == published_events_) return;
    PublishStatus(msgs::ToTime(newest_scan_stamp_s_ > -1e299 ? newest_scan_stamp_s_ : 0.0), 0.0, 0.0);
  }

  void OnOdometry(const nav_msgs::msg::dds_::Odometry_& msg) {
    const std::string problem = msgs::CheckOdometry(msg);
    if (!problem.empty()) {
      ++rejected_;
      bad_input_.Warn(config_.odom_topic, ": dropped an odometry message: ", problem);
      return;
    }
    if (!odometry_.Add(msgs::ToSeconds(msg.header().stamp()), msgs::ToPose2(msg.pose().pose()))) {
      bad_input_.Warn(config_.odom_topic, ": dropped an odometry message whose stamp is not after the previous one");
      return;
    }
    ProcessReadyScans();
  }

  // Processes the scans whose odometry is known, oldest first (or only the newest when live).
  void ProcessReadyScans() {
    if (odometry_.empty()) return;
    size_t ready = 0;
    while (ready < pending_.size() && pending_[ready].stamp_s <= odometry_.newest_stamp()) ++ready;
    if (!config_.process_every_scan && ready > 1) {
      skipped_ += ready - 1;
      pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(ready - 1));
      ready = 1;
    }
    for (size_t i = 0; i < ready; ++i) {
      Scan scan = std::move(pending_.front());
      pending_.pop_front();
      const auto odom = odometry_.At(scan.stamp_s);
      if (!odom) {
        ++rejected_;
        bad_input_.Warn(config_.scan_topic, ": dropped a scan at ", scan.stamp_s, " s: no odometry that early");
        continue;
      }
      Process(scan, *odom);
    }
    // Scans wait for their odometry. Live, odometry lagging more than odom_wait_s behind the newest
    // scan drops the oldest waiting scans; in lossless replay nothing is dropped short of a memory bound.
    const size_t max_pending = config_.process_every_scan ? 1000 : 50;
    while (!pending_.empty() && (pending_.size() > max_pending ||
                                 (!config_.process_every_scan &&
                                  pending_.back().stamp_s - odometry_.newest_stamp() > config_.odom_wait_s))) {
      ++rejected_;
      bad_input_.Warn(config_.scan_topic, ": dropped a scan at ", pending_.front().stamp_s, " s: no odometry for it");
      pending_.pop_front();
    }
  }

  void Process(const Scan& scan, const grid::Pose2& odom_pose) {
    const auto start = std::chrono::steady_clock::now();
    const TinySlam::Update update = slam_.AddScan(scan, odom_pose);
    const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!update.accepted) {
      ++rejected_;
      bad_input_.Warn(config_.scan_topic, ": scan not used: ", update.rejection);
      return;
    }
    ++processed_;
    update_times_s_.push_back(took_s);
    const auto stamp = msgs::ToTime(scan.stamp_s);
    PublishPose(update, stamp);
    PublishTransform(update.pose, odom_pose, stamp);
    PublishStatus(stamp, took_s, update.match_score);
    gm::PoseStamped_ pose;
    pose.header().stamp(stamp);
    pose.header().frame_id(config_.map_frame);
    pose.pose(msgs::ToPose(update.pose));
    path_.poses().push_back(pose);
    if (scan.stamp_s - last_map_stamp_s_ >= config_.map_publish_period_s) {
      last_map_stamp_s_ = scan.stamp_s;
      last_stamp_ = stamp;
      PublishMap();
      PublishTrajectory();
    }
    last_stamp_ = stamp;
  }

  void PublishPose(const TinySlam::Update& update, const builtin_interfaces::msg::dds_::Time_& stamp) {
    gm::PoseWithCovarianceStamped_ msg;
    msg.header().stamp(stamp);
    msg.header().frame_id(config_.map_frame);
    msg.pose().pose(msgs::ToPose(update.pose));
    // Nominal uncertainty of a grid match: one cell in x and y, half a degree in yaw.
    const double r = config_.core.map.resolution_m;
    msg.pose().covariance()[0] = r * r;
    msg.pose().covariance()[7] = r * r;
    msg.pose().covariance()[35] = std::pow(0.5 * M_PI / 180.0, 2);
    pose_pub_->Publish(msg);
  }

  // tf map -> odom = slam pose ⊕ odom pose⁻¹ (REP 105).
  void PublishTransform(const grid::Pose2& slam_pose, const grid::Pose2& odom_pose,
                        const builtin_interfaces::msg::dds_::Time_& stamp) {
    const grid::Pose2 map_to_odom = grid::Compose(slam_pose, grid::Between(odom_pose, grid::Pose2{}));
    gm::TransformStamped_ t;
    t.header().stamp(stamp);
    t.header().frame_id(config_.map_frame);
    t.child_frame_id(config_.odom_frame);
    t.transform().translation().x(map_to_odom.x_m);
    t.transform().translation().y(map_to_odom.y_m);
    t.transform().rotation(msgs::QuaternionOfYaw(map_to_odom.yaw_rad));
    tf2_msgs::msg::dds_::TFMessage_ msg;
    msg.transforms().push_back(t);
    tf_pub_->Publish(msg);
  }

  // The status after a scan event; `took_s` 0 when no scan was processed.
  void PublishStatus(const builtin_interfaces::msg::dds_::Time_& stamp, double took_s, double match_score) {
    ddslam_msgs::msg::dds_::SlamStatus_ s;
    s.header().stamp(stamp);
    s.header().frame_id(config_.map_frame);
    s.backend("tinyslam");
    s.update_time_s(took_s);
    s.match_score(match_score);
    s.effective_sample_size(1.0);
    s.processed_count(static_cast<uint32_t>(processed_));
    s.skipped_count(static_cast<uint32_t>(skipped_));
    s.rejected_count(static_cast<uint32_t>(rejected_));
    s.particle_count(1);
    status_pub_->Publish(s);
    published_events_ = processed_ + skipped_ + rejected_;
  }

  void PublishMap() {
    const grid::OccupancyGrid* grid = slam_.map();
    if (grid == nullptr) return;
    nav_msgs::msg::dds_::OccupancyGrid_ msg;
    msg.header().stamp(last_stamp_);
    msg.header().frame_id(config_.map_frame);
    msg.info().map_load_time(last_stamp_);
    msg.info().resolution(static_cast<float>(grid->resolution_m()));
    msg.info().width(static_cast<uint32_t>(grid->width()));
    msg.info().height(static_cast<uint32_t>(grid->height()));
    msg.info().origin(msgs::ToPose({grid->origin().x_m, grid->origin().y_m, 0.0}));
    msg.data(grid->ToOccupancyData());
    map_pub_->Publish(msg);
  }

  void PublishTrajectory() {
    path_.header().stamp(last_stamp_);
    path_pub_->Publish(path_);
  }

  NodeConfig config_;
  transport::Node& node_;
  TinySlam slam_;
  OdometryBuffer odometry_;
  std::deque<Scan> pending_;
  std::unique_ptr<transport::Publisher<gm::PoseWithCovarianceStamped_>> pose_pub_;
  std::unique_ptr<transport::Publisher<tf2_msgs::msg::dds_::TFMessage_>> tf_pub_;
  std::unique_ptr<transport::Publisher<nav_msgs::msg::dds_::Path_>> path_pub_;
  std::unique_ptr<transport::Publisher<nav_msgs::msg::dds_::OccupancyGrid_>> map_pub_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::SlamStatus_>> status_pub_;
  nav_msgs::msg::dds_::Path_ path_;
  builtin_interfaces::msg::dds_::Time_ last_stamp_;
  double last_map_stamp_s_ = -1e300;
  double newest_scan_stamp_s_ = -1e300;
  size_t processed_ = 0, skipped_ = 0, rejected_ = 0;
  size_t published_events_ = 0;  // processed + skipped + rejected in the last status
  StaticMounts mounts_;
  std::vector<double> update_times_s_;
  RateLimitedLog bad_input_;
};

}  // namespace
}  // namespace ddslam::tinyslam

int main(int argc, char** argv) {
  using ddslam::tinyslam::NodeConfig;
  return ddslam::RunComponent<NodeConfig>(
      argc, argv,
      {"tinyslam", "tinySLAM: grid SLAM from /scan and /odom; publishes /pose, /tf, /map, /trajectory.", "",
       ddslam::tinyslam::LoadNodeConfig, [](NodeConfig& config, ddslam::ComponentContext& context) {
         ddslam::transport::Node node(context.transport());
         context.OnStop([&node] { node.Stop(); });
         ddslam::tinyslam::TinySlamNode slam(config, node);
         ddslam::LogInfo("running on domain ", context.transport().domain_id, " (",
                         ddslam::transport::ToString(context.transport().vendor), ")");
         node.Spin();
         while (node.SpinSome() > 0) {
         }  // what has already arrived is processed before the end
         slam.Finish();
         return ddslam::kExitOk;
       }});
}
