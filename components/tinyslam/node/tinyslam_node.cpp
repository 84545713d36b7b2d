// The tinyslam process (see tinyslam_node.hpp).
#include "tinyslam_node.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/monotonic_clock.hpp"
#include "common/topics.hpp"
#include "runtime/msg_conversions.hpp"
#include "runtime/node_runner.hpp"

namespace ddslam::tinyslam {

using transport::QosProfile;
namespace gm = geometry_msgs::msg::dds_;

namespace {
// Lossless: scans waiting for odometry beyond which no more are taken (see the scan subscription).
constexpr size_t kMaxScansAheadLossless = 16;

// The mapping core's parameters: in localization mode it maps nothing, so loop closure (and its
// background thread) stays off.
TinySlamConfig MappingCore(const NodeConfig& config) {
  TinySlamConfig core = config.core;
  if (config.mode == NodeConfig::Mode::kLocalization) core.loop_closure.enabled = false;
  return core;
}
}  // namespace

TinySlamNode::TinySlamNode(const NodeConfig& config, transport::Node& node)
    : config_(config),
      slam_(MappingCore(config)),
      pairing_(config.pairing),
      pose_pub_(node.CreatePublisher<gm::PoseWithCovarianceStamped_>(topics::kPose, QosProfile::kState)),
      tf_pub_(node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(topics::kTf, QosProfile::kState)),
      path_pub_(node.CreatePublisher<nav_msgs::msg::dds_::Path_>(topics::kTrajectory, QosProfile::kState)),
      status_pub_(node.CreatePublisher<ddslam_msgs::msg::dds_::SlamStatus_>(topics::kSlamStatus, QosProfile::kState)),
      mounts_(config.base_frame, config.laser_mount, "tinyslam.laser_mount", config.use_tf_static_mount),
      session_start_s_(WallSeconds()) {
  const bool localization = config.mode == NodeConfig::Mode::kLocalization;
  // In localization mode the map is someone else's, unless it came from a file.
  if (!localization || !config.localization_map_yaml.empty())
    map_pub_ = node.CreatePublisher<nav_msgs::msg::dds_::OccupancyGrid_>(topics::kMap, QosProfile::kLatched);
  if (localization) {
    SetUpLocalization(node);
  } else if (!config.checkpoint.resume_from.empty()) {
    ResumeFrom(config.checkpoint);
  }
  if (!config.checkpoint.dir.empty() && !localization) {
    checkpoint_ =
        std::make_unique<CheckpointWriter>(config.checkpoint.CheckpointPath(kCheckpointKind), kCheckpointKind);
    node.AddTimer(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(config.checkpoint.period_s)),
        [this] { SubmitCheckpoint(); });
    LogInfo("checkpoints to ", checkpoint_->path(), " every ", config.checkpoint.period_s, " s and with every /map");
  }
  // Lossless: scans are not taken while many already wait for odometry. The executor takes both
  // topics in turn, and scans (5 to 40 Hz) would otherwise run far ahead of the odometry (20 to
  // 100 Hz) that covers them, piling up here instead of in the reader.
  node.Subscribe<sensor_msgs::msg::dds_::LaserScan_>(
      config.scan_topic, QosProfile::kSensor,
      [this](const sensor_msgs::msg::dds_::LaserScan_& m, const transport::MessageInfo&) {
        OnScan(m);
        PublishCountersIfChanged();
      },
      [this] { return config_.pairing.process_every_scan && pairing_.pending() >= kMaxScansAheadLossless; });
  if (config.pairing.gyro_gated) {
    LogInfo("no odometry (motion.source imu): each scan predicted by the constant velocity of the last poses, ",
            "turned by the gyro on ", config.imu_topic, "; ", config.odom_topic, " is not read; map -> ",
            config.base_frame, " on /tf");
    node.Subscribe<sensor_msgs::msg::dds_::Imu_>(config.imu_topic, QosProfile::kSensor,
                                                 [this](const sensor_msgs::msg::dds_::Imu_& m, const auto&) {
                                                   OnImu(m);
                                                   PublishCountersIfChanged();
                                                 });
  } else if (config.pairing.scans_alone) {
    LogInfo("no odometry (motion.source scans): each scan predicted by the constant velocity of the last poses; ",
            config.odom_topic, " is not read; map -> ", config.base_frame, " on /tf");
  } else {
    node.Subscribe<nav_msgs::msg::dds_::Odometry_>(
        config.odom_topic, QosProfile::kSensor,
        [this](const nav_msgs::msg::dds_::Odometry_& m, const transport::MessageInfo&) {
          OnOdometry(m);
          PublishCountersIfChanged();
        });
  }
  mounts_.Subscribe(node, bad_input_);
  if (config.use_tf_static_mount && config.mount_wait_s > 0) {
    // The first scans wait for their mount even when nothing else arrives.
    node.AddTimer(std::chrono::milliseconds(50), [this] {
      ReleaseHeldScans(MonotonicSeconds(), false);
      PublishCountersIfChanged();
    });
  }
  if (!config.pairing.process_every_scan) {
    // Live: a waiting scan is given up when its wall-clock wait ends, even if nothing else arrives.
    const double period_s = std::max(0.01, config.pairing.odom_wait_s / 4);
    node.AddTimer(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(period_s)),
                  [this] {
                    ProcessReadyScans();
                    PublishCountersIfChanged();
                  });
  }
}

void TinySlamNode::ResumeFrom(const CheckpointConfig& checkpoint) {
  const std::string path = checkpoint.ResumePath(kCheckpointKind);
  const bool respawn = checkpoint.resume_mode == CheckpointConfig::ResumeMode::kRespawn;
  std::optional<TinySlamCheckpoint> resumed;
  try {
    resumed =
        ReadResumeCheckpoint<TinySlamCheckpoint>(checkpoint, kCheckpointKind, config_.map_frame, DecodeCheckpoint);
  } catch (const CheckpointError& e) {
    throw InputError(e.what());
  }
  if (!resumed) return;
  TinySlamCheckpoint& state = *resumed;
  if (state.map && std::abs(state.map->resolution_m() - config_.core.map.resolution_m) > 1e-9) {
    throw InputError(path + ": the session's map has " + std::to_string(state.map->resolution_m()) +
                     " m cells, tinyslam.map.resolution_m is " + std::to_string(config_.core.map.resolution_m));
  }
  session_start_s_ = state.session_start_s;
  last_stamp_s_ = state.last_stamp_s;
  processed_ = state.processed;
  skipped_ = state.skipped;
  rejected_ = state.rejected;
  checkpointed_scans_ = processed_;
  trajectory_.Assign(state.trajectory);
  if (state.map) {
    // A respawn goes on in the odometry frame it had; a new session anchors odometry at its first scan.
    slam_.Restore(state.pose, respawn ? state.last_odom : std::nullopt, state.scans_inserted, std::move(*state.map),
                  state.odometry_noise_scale);
    PublishMap();
    PublishTrajectory(false);
  }
  LogInfo("resumed the session of ", path, ": ", state.scans_inserted, " scans, pose (", state.pose.x_m, ", ",
          state.pose.y_m, ", ", state.pose.yaw_rad, "), ", respawn ? "odometry continues" : "odometry anchored anew");
}

void TinySlamNode::SubmitCheckpoint(std::function<void()> after_write) {
  if (!checkpoint_ || (checkpointed_scans_ && *checkpointed_scans_ == processed_)) {
    if (after_write) after_write();
    return;
  }
  checkpointed_scans_ = processed_;
  TinySlamCheckpoint state;
  state.session_start_s = session_start_s_;
  state.map_frame = config_.map_frame;
  state.last_stamp_s = last_stamp_s_;
  state.pose = slam_.pose();
  state.last_odom = slam_.last_odometry();
  state.scans_inserted = slam_.scans_inserted();
  state.processed = processed_;
  state.skipped = skipped_;
  state.rejected = rejected_;
  state.trajectory = trajectory_.Points();
  state.odometry_noise_scale = slam_.odometry_noise_scale();
  checkpoint_->Submit(EncodeCheckpoint(state, slam_.map(), checkpoint_->TakeSpare()), std::move(after_write));
}

void TinySlamNode::Finish() {
  ReleaseHeldScans(MonotonicSeconds(), true);
  // The end of the data: scans whose sweep the odometry never covered go without deskew.
  ScanPairing::Taken rest = pairing_.Flush();
  rejected_ += rest.dropped.size();
  for (const std::string& why : rest.dropped) bad_input_.Warn(config_.scan_topic, ": dropped a ", why);
  for (const ScanPairing::Pair& pair : rest.ready) Process(pair);
  RejectScansWaitingForMap();
  // The counts of what the end of the data dropped reach a lossless driver too.
  PublishCountersIfChanged();
  if (slam_.Finish()) {
    CorrectTrajectory();
    checkpointed_scans_.reset();  // the corrected map and trajectory go into the last checkpoint
  }
  if (const auto loop = slam_.loop_closure_stats()) {
    LogInfo("loop closure: ", loop->nodes, " nodes, ", loop->submaps, " submaps, ", loop->closures, " closures of ",
            loop->candidates, " candidates (", loop->degenerate_candidates, " unconstrained, ",
            loop->implausible_candidates, " outside the drift gate) in ", loop->searches, " searches, ",
            loop->optimisations, " optimisations (", loop->total_optimisation_s, " s in all, the slowest ",
            loop->max_optimisation_s * 1e3, " ms, the slowest solve ", loop->max_solve_s * 1e3, " ms, at most ",
            loop->max_solver_iterations, " iterations; map rebuilds ", loop->total_rebuild_s, " s in all, the slowest ",
            loop->max_rebuild_s * 1e3, " ms), ", loop->corrections, " corrections applied, ", loop->skipped_searches,
            " nodes not searched; ", loop->memory_bytes / 1024, " KiB");
  }
  if (checkpoint_) {
    SubmitCheckpoint();
    checkpoint_->Flush();
    LogInfo("wrote ", checkpoint_->written(), " checkpoints, the last to ", checkpoint_->path());
  }
  if (localizer_) {
    LogInfo("localization: ", localizer_->relocalisations(), " relocalisations, ", localizer_->losses(),
            " times lost, ", localizer_->failed_searches(), " searches found nothing, ",
            localizer_->recovered_matches(), " poor matches replaced by the search around the prediction; ", state_,
            " at the end");
  } else {
    PublishMap();
  }
  PublishTrajectory(true);
  // The final map must reach the map server (and anyone saving it) before the process leaves.
  if (map_pub_) map_pub_->WaitForAcknowledgments(std::chrono::seconds(10));
  path_pub_->WaitForAcknowledgments(std::chrono::seconds(10));
  pose_pub_->WaitForAcknowledgments(std::chrono::seconds(10));
  status_pub_->WaitForAcknowledgments(std::chrono::seconds(10));
  LogInfo("processed ", processed_, " scans, skipped ", skipped_, ", rejected ", rejected_, "; update time median ",
          update_times_.Quantile(0.5) * 1e3, " ms, p95 ", update_times_.Quantile(0.95) * 1e3, " ms, max ",
          update_times_.max_s() * 1e3, " ms");
  if (config_.core.odometry_fusion.enabled) {
    LogInfo("odometry noise learned: ", slam_.odometry_noise_scale(), " x the configured variances");
  }
  if (const odometry::GyroIntegrator* gyro = slam_.gyro()) {
    LogInfo("gyro bias ", gyro->bias_radps(), " rad/s",
            gyro->bias_known() ? " (learned where the scans stood still)" : " (not learned: never still long enough)");
  }
}

void TinySlamNode::OnScan(const sensor_msgs::msg::dds_::LaserScan_& msg) {
  const std::string problem = msgs::CheckLaserScan(msg);
  if (!problem.empty()) {
    ++rejected_;
    bad_input_.Warn(config_.scan_topic, ": dropped a scan: ", problem);
    return;
  }
  if (HoldForMount(msg)) return;
  AddScan(msg);
}

bool TinySlamNode::HoldForMount(const sensor_msgs::msg::dds_::LaserScan_& msg) {
  if (mount_wait_over_) return false;
  const double now_s = MonotonicSeconds();
  if (!first_scan_wall_s_) first_scan_wall_s_ = now_s;
  held_.push_back(msg);
  ReleaseHeldScans(now_s, false);
  return true;
}

void TinySlamNode::ReleaseHeldScans(double now_s, bool end_of_data) {
  if (mount_wait_over_ || held_.empty()) return;
  const std::string& frame = held_.front().header().frame_id();
  const bool known = !config_.use_tf_static_mount || config_.mount_wait_s <= 0 || mounts_.Knows(frame);
  const bool waited = now_s - *first_scan_wall_s_ >= config_.mount_wait_s || held_.size() > 1000;
  if (!known && !waited && !end_of_data) return;
  if (!known) {
    LogWarn("no ", config_.base_frame, " -> ", frame, " on /tf_static within ", config_.mount_wait_s,
            " s of the first scan: using tinyslam.laser_mount");
  }
  mount_wait_over_ = true;
  std::vector<sensor_msgs::msg::dds_::LaserScan_> held = std::move(held_);
  held_.clear();
  for (const auto& m : held) AddScan(m);
}

void TinySlamNode::AddScan(const sensor_msgs::msg::dds_::LaserScan_& msg) {
  const ScanPairing::Verdict verdict =
      pairing_.AddScan(msgs::ToLaserScan(msg, mounts_.MountFor(msg.header().frame_id())), MonotonicSeconds());
  switch (verdict.admission) {
    case Admission::kQueued: break;
    case Admission::kRestart: LogWarn(config_.scan_topic, ": ", verdict.message); break;
    case Admission::kDuplicate:
    case Admission::kOutlier:
      ++rejected_;
      bad_input_.Warn(config_.scan_topic, ": dropped a scan ", verdict.message);
      return;
  }
  ProcessReadyScans();
}

void TinySlamNode::OnOdometry(const nav_msgs::msg::dds_::Odometry_& msg) {
  const std::string problem = msgs::CheckOdometry(msg);
  if (!problem.empty()) {
    ++rejected_;
    bad_input_.Warn(config_.odom_topic, ": dropped an odometry message: ", problem);
    return;
  }
  const ScanPairing::Verdict verdict =
      pairing_.AddOdometry(msgs::ToSeconds(msg.header().stamp()), msgs::ToPose2(msg.pose().pose()));
  switch (verdict.admission) {
    case Admission::kQueued: break;
    case Admission::kRestart:
      LogWarn(config_.odom_topic, ": ", verdict.message);
      slam_.ResetOdometry();
      break;
    case Admission::kDuplicate:
    case Admission::kOutlier:
      bad_input_.Warn(config_.odom_topic, ": dropped an odometry message ", verdict.message);
      return;
  }
  ProcessReadyScans();
}

void TinySlamNode::OnImu(const sensor_msgs::msg::dds_::Imu_& msg) {
  const double stamp_s = msgs::ToSeconds(msg.header().stamp());
  std::string problem = msgs::CheckImu(msg, false);
  if (problem.empty()) problem = slam_.AddGyroRate(stamp_s, msg.angular_velocity().z());
  if (!problem.empty()) {
    bad_input_.Warn(config_.imu_topic, ": dropped an IMU sample: ", problem);
    return;
  }
  pairing_.AddGyroStamp(stamp_s);
  ProcessReadyScans();
}

// A status after every scan event, so a lossless driver (ddslam run) can tell when every scan it
// sent has been processed, skipped or rejected: scans that were not processed get a counters-only
// status (update_time_s 0).
void TinySlamNode::PublishCountersIfChanged() {
  if (processed_ + skipped_ + rejected_ == published_events_ && WaitingScans() == published_waiting_) return;
  PublishStatus(msgs::ToTime(pairing_.newest_scan_stamp_s().value_or(0.0)), 0.0, 0.0);
}

void TinySlamNode::ProcessReadyScans() {
  ScanPairing::Taken taken = pairing_.Take(MonotonicSeconds());
  skipped_ += taken.skipped;
  for (const std::string& why : taken.dropped) {
    ++rejected_;
    bad_input_.Warn(config_.scan_topic, ": dropped a ", why);
  }
  for (const ScanPairing::Pair& pair : taken.ready) Process(pair);
}

void TinySlamNode::Process(const ScanPairing::Pair& pair) {
  if (config_.mode == NodeConfig::Mode::kLocalization) {
    ProcessLocalized(pair);
    return;
  }
  const Scan& scan = pair.scan;
  const grid::Pose2& odom_pose = pair.odom_pose;
  const auto start = std::chrono::steady_clock::now();
  const TinySlam::Update update = config_.pairing.scans_alone ? slam_.AddScanAlone(scan, config_.pairing.deskew)
                                                              : slam_.AddScan(scan, odom_pose, pair.sweep_motion);
  const double took_s = SecondsSince(start);
  if (!Count(update.accepted, update.rejection, took_s, scan.stamp_s)) return;
  const auto stamp = msgs::ToTime(scan.stamp_s);
  PublishPose(update.pose, update.covariance, stamp);
  // Scans alone there is no odometry frame: the pose is map -> base.
  tf_pub_->Publish(msgs::ToTfMessage(
      config_.pairing.scans_alone
          ? msgs::ToTransform(stamp, config_.map_frame, config_.base_frame, update.pose)
          : msgs::ToTransform(stamp, config_.map_frame, config_.odom_frame, grid::MapToOdom(update.pose, odom_pose))));
  PublishStatus(stamp, took_s, update.match_score);
  trajectory_.Append(scan.stamp_s, update.pose);
  if (update.trajectory_corrected) CorrectTrajectory();
  // A loop closure rebuilt the map: it goes out now.
  if (update.trajectory_corrected || !last_map_stamp_s_ ||
      scan.stamp_s - *last_map_stamp_s_ >= config_.map_publish_period_s) {
    last_map_stamp_s_ = scan.stamp_s;
    PublishTrajectory(false);
    if (checkpoint_ && slam_.map() != nullptr) {
      // The map goes out once the checkpoint holding it is on disk: the map server never holds a
      // map newer than the checkpoint a restart resumes from.
      auto map = std::make_shared<nav_msgs::msg::dds_::OccupancyGrid_>(
          msgs::ToOccupancyGridMsg(*slam_.map(), config_.map_frame, last_stamp_s_, session_start_s_));
      SubmitCheckpoint([this, map] { map_pub_->Publish(*map); });
    } else {
      PublishMap();
    }
  }
}

double TinySlamNode::SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool TinySlamNode::Count(bool accepted, const std::string& rejection, double took_s, double stamp_s) {
  if (!accepted) {
    ++rejected_;
    bad_input_.Warn(config_.scan_topic, ": scan not used: ", rejection);
    return false;
  }
  ++processed_;
  update_times_.Add(took_s);
  last_stamp_s_ = stamp_s;
  return true;
}

void TinySlamNode::CorrectTrajectory() {
  const std::vector<grid::Pose2> corrected = slam_.ScanPoses();
  // The poses before a resume are the checkpoint's; the core's cover the scans since.
  if (corrected.size() > trajectory_.size()) return;
  std::vector<TrajectoryPoint> points = trajectory_.Points();
  const size_t first = points.size() - corrected.size();
  for (size_t i = 0; i < corrected.size(); ++i) points[first + i].pose = corrected[i];
  trajectory_.Assign(points);
}

void TinySlamNode::PublishPose(const grid::Pose2& pose, const Eigen::Matrix3d& covariance, const Time& stamp) {
  gm::PoseWithCovarianceStamped_ msg;
  msg.header().stamp(stamp);
  msg.header().frame_id(config_.map_frame);
  msg.pose().pose(msgs::ToPose(pose));
  // The pose's covariance against the map (x, y, yaw of the row-major 6 x 6, the others 0 as in 2D
  // SLAM): the match weighed against the odometry step (tinyslam/odometry_fusion.hpp).
  static constexpr int kRow[3] = {0, 1, 5};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) msg.pose().covariance()[static_cast<size_t>(kRow[i] * 6 + kRow[j])] = covariance(i, j);
  }
  pose_pub_->Publish(msg);
}

size_t TinySlamNode::WaitingScans() const { return pairing_.pending() + held_.size() + waiting_for_map_.size(); }

// The status after a scan event; `took_s` 0 when no scan was processed.
void TinySlamNode::PublishStatus(const Time& stamp, double took_s, double match_score) {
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
  s.state(state_);
  s.waiting_count(static_cast<uint32_t>(WaitingScans()));
  status_pub_->Publish(s);
  published_events_ = processed_ + skipped_ + rejected_;
  published_waiting_ = WaitingScans();
}

void TinySlamNode::PublishMap() {
  if (!map_pub_) return;
  if (localization_map_) {
    // The fixed map, as loaded (not as blurred for matching).
    map_pub_->Publish(msgs::ToOccupancyGridMsg(*localization_map_, config_.map_frame, last_stamp_s_, session_start_s_));
    return;
  }
  const grid::OccupancyGrid* grid = slam_.map();
  if (grid == nullptr) return;
  map_pub_->Publish(msgs::ToOccupancyGridMsg(*grid, config_.map_frame, last_stamp_s_, session_start_s_));
}

void TinySlamNode::PublishTrajectory(bool whole) {
  path_pub_->Publish(
      trajectory_.ToPath(config_.map_frame, last_stamp_s_, whole ? 0 : config_.trajectory_publish_max_poses));
}

}  // namespace ddslam::tinyslam
