// The fastslam process (see fastslam_node.hpp).
#include "fastslam_node.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>

#include "checkpoint.hpp"
#include "common/log.hpp"
#include "common/monotonic_clock.hpp"
#include "common/topics.hpp"
#include "ddslam_msgs.h"
#include "eval/landmarks.hpp"
#include "fastslam/ellipse.hpp"
#include "fastslam/event_merger.hpp"
#include "fastslam/fast_slam.hpp"
#include "nav_msgs.h"
#include "node_config.hpp"
#include "runtime/component.hpp"
#include "runtime/msg_conversions.hpp"
#include "runtime/node_runner.hpp"
#include "runtime/static_mounts.hpp"
#include "runtime/trajectory_record.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "transport/node.hpp"
#include "visualization_msgs.h"

namespace ddslam::fastslam {
namespace {

using transport::QosProfile;
namespace gm = geometry_msgs::msg::dds_;
using ObservationArray = ddslam_msgs::msg::dds_::LandmarkObservationArray_;

// Empty if every observation is usable (finite, range > 0, id >= 0); otherwise the reason.
std::string CheckObservations(const ObservationArray& m) {
  for (const auto& o : m.observations()) {
    if (o.marker_id() < 0) return "a negative marker id";
    if (!std::isfinite(o.range_m()) || !(o.range_m() > 0)) return "a range that is not finite and > 0";
    if (!std::isfinite(o.bearing_rad())) return "a bearing that is not finite";
  }
  return "";
}

// True when `period_s` of data time has passed since `last_s` (always the first time).
bool Due(const std::optional<double>& last_s, double now_s, double period_s) {
  return !last_s || now_s - *last_s >= period_s;
}

}  // namespace

// The running process: the filter, the merge of its inputs, and the publications.
class FastSlamNode::Impl {
 public:
  Impl(const NodeConfig& config, transport::Node& node)
      : config_(config),
        slam_(config.core),
        merger_(config.process_every_message ? -1.0 : config.merge_wait_s, config.core.grid.enabled,
                config.jump_back_s),
        pose_pub_(node.CreatePublisher<gm::PoseWithCovarianceStamped_>(topics::kPose, QosProfile::kState)),
        tf_pub_(node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(topics::kTf, QosProfile::kState)),
        map_pub_(
            node.CreatePublisher<ddslam_msgs::msg::dds_::LandmarkMap_>(topics::kLandmarkMap, QosProfile::kLatched)),
        markers_pub_(node.CreatePublisher<visualization_msgs::msg::dds_::MarkerArray_>(topics::kLandmarkMarkers,
                                                                                       QosProfile::kLatched)),
        particles_pub_(node.CreatePublisher<gm::PoseArray_>(topics::kParticles, QosProfile::kState)),
        path_pub_(node.CreatePublisher<nav_msgs::msg::dds_::Path_>(topics::kTrajectory, QosProfile::kState)),
        status_pub_(node.CreatePublisher<ddslam_msgs::msg::dds_::SlamStatus_>(topics::kSlamStatus, QosProfile::kState)),
        mounts_(config.base_frame, config.laser_mount, "fastslam.laser_mount", config.use_tf_static_mount) {
    node.Subscribe<nav_msgs::msg::dds_::Odometry_>(
        config.odom_topic, QosProfile::kSensor,
        [this](const nav_msgs::msg::dds_::Odometry_& m, const transport::MessageInfo&) { OnOdometry(m); });
    node.Subscribe<ObservationArray>(
        config.landmarks_topic, QosProfile::kSensor,
        [this](const ObservationArray& m, const transport::MessageInfo&) { OnLandmarks(m); });
    if (!config.process_every_message) {
      // Live: an event that waited merge_wait_s (wall clock) goes out even when nothing else arrives.
      const double period_s = std::max(0.01, config.merge_wait_s / 4);
      node.AddTimer(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(period_s)),
                    [this] { ReleaseReady(); });
    }
    if (config.localization) StartLocalization(node);
    if (!config.checkpoint.resume_from.empty()) ResumeFrom(config.checkpoint);
    if (!config.checkpoint.dir.empty()) {
      checkpoint_ =
          std::make_unique<CheckpointWriter>(config.checkpoint.CheckpointPath(kCheckpointKind), kCheckpointKind);
      node.AddTimer(std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::duration<double>(config.checkpoint.period_s)),
                    [this] { SubmitCheckpoint(); });
      LogInfo("checkpoints to ", checkpoint_->path(), " every ", config.checkpoint.period_s, " s");
    }
    if (!config.core.grid.enabled) return;
    grid_pub_ = node.CreatePublisher<nav_msgs::msg::dds_::OccupancyGrid_>(topics::kMap, QosProfile::kLatched);
    node.Subscribe<sensor_msgs::msg::dds_::LaserScan_>(
        config.scan_topic, QosProfile::kSensor,
        [this](const sensor_msgs::msg::dds_::LaserScan_& m, const transport::MessageInfo&) { OnScan(m); });
    mounts_.Subscribe(node, bad_input_);
  }

  // End of the data: what the merge still holds is processed, the final map goes out.
  void Finish() {
    // The held tail goes into the trajectory; the pose, status, maps and the whole /trajectory once after.
    for (auto& e : merger_.Flush()) Process(e, false);
    if (checkpoint_) {
      SubmitCheckpoint();
      checkpoint_->Flush();
      LogInfo("wrote ", checkpoint_->written(), " checkpoints, the last to ", checkpoint_->path());
    }
    // Small and final first (pose, status, landmarks), the whole trajectory last.
    PublishPose();
    PublishStatus(0.0);
    PublishLandmarks();
    PublishParticles();
    PublishGrid();
    status_pub_->WaitForAcknowledgments(std::chrono::seconds(10));
    pose_pub_->WaitForAcknowledgments(std::chrono::seconds(10));
    map_pub_->WaitForAcknowledgments(std::chrono::seconds(10));
    if (grid_pub_) grid_pub_->WaitForAcknowledgments(std::chrono::seconds(10));
    PublishTrajectory(true);
    path_pub_->WaitForAcknowledgments(std::chrono::seconds(30));
    LogInfo("processed ", odometry_steps_, " odometry steps, ", observation_steps_, " observation sets and ",
            scan_steps_, " scans, rejected ", rejected_, "; ", slam_.best().landmarks.size(), " landmarks, ",
            slam_.resample_count(), " resamplings");
    if (const AssociationStats& a = slam_.association_stats();
        config_.core.association == Association::kMaximumLikelihood && !config_.localization) {
      LogInfo("association ml (over every particle): ", a.associated, " sightings of mapped landmarks, ",
              a.label_mismatches, " of them to a landmark labelled with another id, ", a.new_landmarks,
              " new landmarks, ", a.removed_landmarks, " removed by their existence counters",
              a.full_cells ? ", " + std::to_string(a.full_cells) + " dropped (their key cell was full)" : "");
    }
    if (config_.localization) {
      LogInfo("localization: ", slam_.unknown_sightings(), " sightings of landmarks the map does not hold (ignored), ",
              reseeds_, " initial poses from ", config_.localize.initial_pose_topic, ", ", slam_.relocalisations(),
              " relocalisations; ", state_, " at the end");
    }
  }

 private:
  // mode: localization: the particles on the saved landmark map, around the initial pose or over
  // the whole map; /initialpose re-seeds them.
  void StartLocalization(transport::Node& node) {
    const std::string& path = config_.localize.landmark_map;
    eval::LandmarkPositions positions;
    try {
      positions = eval::ReadLandmarks(path);
    } catch (const std::exception& e) {
      throw InputError(std::string("fastslam.localization.landmark_map: ") + e.what());
    }
    for (const auto& [id, p] : positions) {
      if (id < 0)
        throw InputError("fastslam.localization.landmark_map: " + path + ": landmark id " + std::to_string(id) +
                         " is negative");
      LandmarkEstimate e;
      e.mean = {p.x_m, p.y_m};
      e.covariance =
          Eigen::Matrix2d::Identity() * config_.localize.landmark_sigma_m * config_.localize.landmark_sigma_m;
      map_.Set(static_cast<uint32_t>(id), e);
    }
    if (map_.size() == 0) throw InputError("fastslam.localization.landmark_map: " + path + " holds no landmark");
    slam_.StartLocalization(map_, config_.localize.initial_pose, config_.localize.initial_sigma_xy_m,
                            config_.localize.initial_sigma_yaw_rad, config_.localize.global_margin_m);
    slam_.set_relocalisation(config_.localize.relocalise_mahalanobis2, config_.localize.relocalise_after_sets);
    UpdateLocalizationState(false);
    node.Subscribe<gm::PoseWithCovarianceStamped_>(
        config_.localize.initial_pose_topic, QosProfile::kState,
        [this](const gm::PoseWithCovarianceStamped_& m, const transport::MessageInfo&) { OnInitialPose(m); });
    LogInfo("localization mode: ", map_.size(), " landmarks of ", path, " (never changed), ",
            config_.localize.initial_pose ? "particles around the configured initial pose"
            : config_.localize.restarted  ? "a restart: particles over the whole map (global localization)"
                                          : "particles over the whole map (global localization)",
            "; no grid, checkpoints or resume in this mode");
    PublishLandmarks();
  }

  void OnInitialPose(const gm::PoseWithCovarianceStamped_& m) {
    if (const std::string problem = msgs::CheckInitialPose(m, config_.map_frame, "fastslam.map_frame");
        !problem.empty()) {
      bad_input_.Warn(config_.localize.initial_pose_topic, ": dropped an initial pose: ", problem);
      return;
    }
    const grid::Pose2 pose = msgs::ToPose2(m.pose().pose());
    const std::array<double, 9> c = msgs::PlanarCovariance(m);
    // The particles spread by the pose's own sigmas (rviz2 sends 0.5 m and 0.26 rad), at least the configured ones.
    const double sigma_xy_m = std::max(config_.localize.initial_sigma_xy_m, std::sqrt(std::max({c[0], c[4], 0.0})));
    const double sigma_yaw_rad = std::max(config_.localize.initial_sigma_yaw_rad, std::sqrt(std::max(c[8], 0.0)));
    slam_.StartLocalization(map_, pose, sigma_xy_m, sigma_yaw_rad, config_.localize.global_margin_m);
    ++reseeds_;
    UpdateLocalizationState();
    LogInfo(config_.localize.initial_pose_topic, ": initial pose (", pose.x_m, ", ", pose.y_m, ", ", pose.yaw_rad,
            "): particles re-seeded around it (sigmas ", sigma_xy_m, " m, ", sigma_yaw_rad, " rad)");
    PublishPose();
    PublishStatus(0.0);
  }

  // Localization, after the particles changed: tracking once they agree on where the robot is,
  // else lost (what /slam/status says; mapping says mapping). A change is logged, except the first
  // state a start sets (`log_change` false).
  void UpdateLocalizationState(bool log_change = true) {
    if (!config_.localization) return;
    Eigen::Matrix3d covariance;
    slam_.MeanPose(&covariance);
    // The larger eigenvalue of the symmetric 2x2 position block.
    const double a = covariance(0, 0), b = covariance(0, 1), d = covariance(1, 1);
    const double largest = (a + d) / 2 + std::sqrt((a - d) * (a - d) / 4 + b * b);
    const std::string state =
        std::sqrt(std::max(0.0, largest)) < config_.localize.converged_sigma_m ? "tracking" : "lost";
    if (log_change && state != state_) {
      char stamp[32];
      std::snprintf(stamp, sizeof stamp, "%.3f", stamp_s_);
      LogInfo("localization: ", state_, " -> ", state, " at ", stamp, " s");
    }
    state_ = state;
  }

  void ResumeFrom(const CheckpointConfig& checkpoint) {
    const std::string path = checkpoint.ResumePath(kCheckpointKind);
    const bool respawn = checkpoint.resume_mode == CheckpointConfig::ResumeMode::kRespawn;
    std::optional<FastSlamCheckpoint> resumed;
    try {
      resumed =
          ReadResumeCheckpoint<FastSlamCheckpoint>(checkpoint, kCheckpointKind, config_.map_frame, DecodeCheckpoint);
    } catch (const CheckpointError& e) {
      throw InputError(e.what());
    }
    if (!resumed) return;
    FastSlamCheckpoint& state = *resumed;
    try {
      RestoreFilter(state, config_.core, respawn, slam_);
    } catch (const std::invalid_argument& e) {
      throw InputError(path + ": " + e.what());
    }
    session_start_s_ = state.session_start_s;
    stamp_s_ = state.stamp_s;
    last_odom_ = state.last_odom;
    odometry_steps_ = state.odometry_steps;
    observation_steps_ = state.observation_steps;
    scan_steps_ = state.scan_steps;
    rejected_ = state.rejected;
    trajectory_.Assign(state.trajectory);
    checkpointed_steps_ = Steps();
    LogInfo("resumed the session of ", path, ": ", slam_.best().landmarks.size(), " landmarks, ", Steps(), " events, ",
            respawn ? "odometry continues" : "odometry anchored anew");
    PublishLandmarks();
    PublishGrid();
  }

  size_t Steps() const { return odometry_steps_ + observation_steps_ + scan_steps_; }

  // Hands the current state to the checkpoint writer (if checkpoints are on and anything changed).
  // `after_write` runs once it is on disk (at once when there is nothing new to write).
  void SubmitCheckpoint(std::function<void()> after_write = {}) {
    if (!checkpoint_ || (checkpointed_steps_ && *checkpointed_steps_ == Steps())) {
      if (after_write) after_write();
      return;
    }
    checkpointed_steps_ = Steps();
    FastSlamCheckpoint state;
    state.session_start_s = session_start_s_;
    state.map_frame = config_.map_frame;
    state.stamp_s = stamp_s_;
    state.last_odom = last_odom_;
    state.odometry_steps = odometry_steps_;
    state.observation_steps = observation_steps_;
    state.scan_steps = scan_steps_;
    state.rejected = rejected_;
    state.trajectory = trajectory_.Points();
    CaptureFilter(slam_, state);
    checkpoint_->Submit(EncodeCheckpoint(state, checkpoint_->TakeSpare()), std::move(after_write));
  }

  void OnOdometry(const nav_msgs::msg::dds_::Odometry_& m) {
    const std::string problem = msgs::CheckOdometry(m);
    EventMerger::Event e;
    e.stamp_s = msgs::ToSeconds(m.header().stamp());
    e.kind = EventMerger::Kind::kOdometry;
    e.odometry = msgs::ToPose2(m.pose().pose());
    Admit(std::move(e), problem, config_.odom_topic);
  }

  void OnLandmarks(const ObservationArray& m) {
    const std::string problem = CheckObservations(m);
    EventMerger::Event e;
    e.stamp_s = msgs::ToSeconds(m.header().stamp());
    e.kind = EventMerger::Kind::kObservations;
    for (const auto& o : m.observations()) {
      e.observations.push_back({static_cast<uint32_t>(o.marker_id()), o.range_m(), o.bearing_rad(), o.covariance()});
    }
    Admit(std::move(e), problem, config_.landmarks_topic);
  }

  void OnScan(const sensor_msgs::msg::dds_::LaserScan_& m) {
    const std::string problem = msgs::CheckLaserScan(m);
    EventMerger::Event e;
    e.stamp_s = msgs::ToSeconds(m.header().stamp());
    e.kind = EventMerger::Kind::kScan;
    if (problem.empty()) e.rays = RaysOf(msgs::ToLaserScan(m, mounts_.MountFor(m.header().frame_id())));
    Admit(std::move(e), problem, config_.scan_topic);
  }

  void Admit(EventMerger::Event e, const std::string& problem, const std::string& topic) {
    const bool odometry = e.kind == EventMerger::Kind::kOdometry;
    const double stamp_s = e.stamp_s;
    bool restarted = false;
    if (!problem.empty() || !merger_.Push(std::move(e), MonotonicSeconds(), &restarted)) {
      ++rejected_;
      bad_input_.Warn(topic, ": dropped a message: ", problem.empty() ? "stamp before the previous one" : problem);
      PublishStatus(0.0);
      return;
    }
    if (restarted) {
      LogWarn(topic, ": the stamps stepped back more than ", config_.jump_back_s, " s (to ", stamp_s,
              " s): the stream restarted; its waiting messages were dropped");
      if (odometry) odometry_restarted_ = true;
    }
    ReleaseReady();
    // Held by the merge, nothing processed: the status still says it arrived (a lossless driver
    // counts what the backend has received).
    if (merger_.queued() != published_waiting_) PublishStatus(0.0);
  }

  // Everything the merge lets go now, in stamp order.
  void ReleaseReady() {
    while (const auto ready = merger_.Pop(MonotonicSeconds())) Process(*ready, true);
  }

  // Whether the odometry source started over before `e`: its stamps stepped back (the merge said
  // so) or its pose jumped farther than any robot drives (a respawned dead reckoning at zero).
  bool OdometryRestarted(const EventMerger::Event& e) {
    const bool stepped_back = odometry_restarted_;
    odometry_restarted_ = false;
    if (stepped_back) return true;
    if (!last_odom_stamp_s_ || config_.odom_max_speed_mps <= 0) return false;
    const double dt_s = std::max(0.0, e.stamp_s - *last_odom_stamp_s_);
    const double jump_m = std::hypot(e.odometry.x_m - last_odom_.x_m, e.odometry.y_m - last_odom_.y_m);
    if (jump_m <= config_.odom_max_speed_mps * dt_s + 0.5) return false;
    LogWarn(config_.odom_topic, ": odometry jumped ", jump_m, " m in ", dt_s,
            " s (faster than odom_max_speed_mps): its source restarted; motion is taken from the new poses");
    return true;
  }

  // `live`: also the status and the periodic publications (off while flushing at the end).
  void Process(const EventMerger::Event& e, bool live) {
    const auto start = std::chrono::steady_clock::now();
    switch (e.kind) {
      case EventMerger::Kind::kOdometry:
        if (OdometryRestarted(e)) slam_.ResetOdometry();
        last_odom_stamp_s_ = e.stamp_s;
        slam_.Predict(e.odometry);
        last_odom_ = e.odometry;
        ++odometry_steps_;
        break;
      case EventMerger::Kind::kObservations:
        slam_.Update(e.observations);
        ++observation_steps_;
        break;
      case EventMerger::Kind::kScan:
        slam_.AddScan(e.rays, e.stamp_s);
        ++scan_steps_;
        break;
    }
    stamp_s_ = e.stamp_s;
    if (e.kind != EventMerger::Kind::kScan) UpdateLocalizationState();  // the particles moved or were weighed
    const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (e.kind == EventMerger::Kind::kOdometry) AppendToTrajectory();
    if (!live) return;
    PublishPose();
    PublishStatus(took_s);
    if (Due(last_path_s_, stamp_s_, config_.trajectory_period_s)) PublishTrajectory(false);
    if (Due(last_particles_s_, stamp_s_, config_.particles_period_s)) PublishParticles();
    const bool landmarks_due = Due(last_map_s_, stamp_s_, config_.landmark_map_period_s);
    const bool grid_due =
        grid_pub_ && e.kind == EventMerger::Kind::kScan && Due(last_grid_s_, stamp_s_, config_.map_period_s);
    if (!landmarks_due && !grid_due) return;
    // The maps go out once the checkpoint holding them is on disk: no subscriber ever holds a map
    // newer than the checkpoint a restart resumes from.
    auto maps = std::make_shared<MapMessages>();
    if (landmarks_due) maps->landmarks = LandmarkMessages();
    if (grid_due) maps->grid = GridMessage();
    if (checkpoint_) {
      SubmitCheckpoint([this, maps] { PublishMaps(*maps); });
    } else {
      PublishMaps(*maps);
    }
  }

  // The latched maps of one moment, built on the filter's thread, published maybe on the writer's.
  struct MapMessages {
    std::optional<std::pair<ddslam_msgs::msg::dds_::LandmarkMap_, visualization_msgs::msg::dds_::MarkerArray_>>
        landmarks;
    std::optional<nav_msgs::msg::dds_::OccupancyGrid_> grid;
  };
  void PublishMaps(const MapMessages& maps) {
    if (maps.landmarks) {
      map_pub_->Publish(maps.landmarks->first);
      markers_pub_->Publish(maps.landmarks->second);
    }
    if (maps.grid) grid_pub_->Publish(*maps.grid);
  }

  // The best particle's occupancy grid (nav_msgs/OccupancyGrid, latched).
  void PublishGrid() {
    if (grid_pub_) grid_pub_->Publish(GridMessage());
  }
  nav_msgs::msg::dds_::OccupancyGrid_ GridMessage() {
    last_grid_s_ = stamp_s_;
    const ParticleGrid& g = slam_.best().grid;
    grid::OccupancyMap map;
    map.resolution_m = g.resolution_m();
    map.width = map.height = g.width_cells();
    map.origin = {g.origin_m().x_m, g.origin_m().y_m, 0.0};
    map.data = g.ToOccupancy(slam_.GridTime(stamp_s_));
    return msgs::ToOccupancyGridMsg(map, config_.map_frame, stamp_s_, session_start_s_);
  }

  // Localization publishes no pose while the particles do not agree on one (lost), as tinyslam's.
  bool PoseKnown() const { return state_ != "lost"; }

  void AppendToTrajectory() {
    if (PoseKnown()) trajectory_.Append(stamp_s_, slam_.MeanPose());
  }

  // The weighted mean pose after every odometry step so far (nav_msgs/Path).
  // `whole`: every pose (at shutdown); otherwise thinned to trajectory_publish_max_poses.
  void PublishTrajectory(bool whole) {
    last_path_s_ = stamp_s_;
    path_pub_->Publish(
        trajectory_.ToPath(config_.map_frame, stamp_s_, whole ? 0 : config_.trajectory_publish_max_poses));
  }

  void PublishPose() {
    if (!PoseKnown()) return;
    Eigen::Matrix3d cov;
    const grid::Pose2 mean = slam_.MeanPose(&cov);
    gm::PoseWithCovarianceStamped_ p;
    p.header().stamp(msgs::ToTime(stamp_s_));
    p.header().frame_id(config_.map_frame);
    p.pose().pose(msgs::ToPose(mean));
    const int index[3] = {0, 1, 5};  // x, y, yaw in the 6x6 (x y z roll pitch yaw) covariance
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) p.pose().covariance()[static_cast<size_t>(index[r] * 6 + index[c])] = cov(r, c);
    }
    for (int i : {2, 3, 4}) p.pose().covariance()[static_cast<size_t>(i * 7)] = 1e6;  // not estimated
    pose_pub_->Publish(p);
    // map -> odom = pose * odom^-1, so that map -> odom -> base_link is the estimate.
    tf_pub_->Publish(msgs::ToTfMessage(msgs::ToTransform(msgs::ToTime(stamp_s_), config_.map_frame, config_.odom_frame,
                                                         grid::MapToOdom(mean, last_odom_))));
  }

  void PublishStatus(double took_s) {
    ddslam_msgs::msg::dds_::SlamStatus_ s;
    s.header().stamp(msgs::ToTime(stamp_s_));
    s.header().frame_id(config_.map_frame);
    s.backend("fastslam");
    s.update_time_s(took_s);
    s.effective_sample_size(slam_.effective_sample_size());
    s.processed_count(static_cast<uint32_t>(odometry_steps_ + observation_steps_ + scan_steps_));
    s.rejected_count(static_cast<uint32_t>(rejected_));
    s.landmark_count(static_cast<uint32_t>(slam_.best().landmarks.size()));
    s.particle_count(static_cast<uint32_t>(slam_.particles().size()));
    s.resample_count(static_cast<uint32_t>(slam_.resample_count()));
    s.state(state_);
    s.waiting_count(static_cast<uint32_t>(merger_.queued()));
    status_pub_->Publish(s);
    published_waiting_ = merger_.queued();
  }

  // The best particle's landmarks, and rviz2 markers: a sphere per landmark and its covariance
  // ellipse as a flat cylinder.
  void PublishLandmarks() {
    const auto [map, markers] = LandmarkMessages();
    map_pub_->Publish(map);
    markers_pub_->Publish(markers);
  }
  std::pair<ddslam_msgs::msg::dds_::LandmarkMap_, visualization_msgs::msg::dds_::MarkerArray_> LandmarkMessages() {
    last_map_s_ = stamp_s_;
    ddslam_msgs::msg::dds_::LandmarkMap_ map;
    map.header().stamp(msgs::ToTime(stamp_s_));
    map.header().frame_id(config_.map_frame);
    visualization_msgs::msg::dds_::MarkerArray_ markers;
    slam_.best().landmarks.ForEach([&](uint32_t id, const LandmarkEstimate& e) {
      ddslam_msgs::msg::dds_::Landmark_ l;
      l.id(static_cast<int32_t>(id));
      l.x_m(e.mean.x());
      l.y_m(e.mean.y());
      l.covariance({e.covariance(0, 0), e.covariance(0, 1), e.covariance(1, 0), e.covariance(1, 1)});
      l.observation_count(e.observations);
      map.landmarks().push_back(l);
      const Ellipse ellipse = CovarianceEllipse(e.covariance, config_.ellipse_sigmas);
      for (const bool is_ellipse : {false, true}) {
        visualization_msgs::msg::dds_::Marker_ m;
        m.header() = map.header();
        m.ns(is_ellipse ? "landmark_covariance" : "landmarks");
        m.id(static_cast<int32_t>(id));
        m.type(is_ellipse ? 3 : 2);  // CYLINDER, SPHERE
        m.action(0);                 // ADD
        m.pose(msgs::ToPose({e.mean.x(), e.mean.y(), is_ellipse ? ellipse.angle_rad : 0.0}));
        m.scale().x(is_ellipse ? std::max(2 * ellipse.semi_major_m, 0.01) : 0.15);
        m.scale().y(is_ellipse ? std::max(2 * ellipse.semi_minor_m, 0.01) : 0.15);
        m.scale().z(is_ellipse ? 0.01 : 0.15);
        m.color().r(is_ellipse ? 0.2f : 0.1f);
        m.color().g(is_ellipse ? 0.4f : 0.3f);
        m.color().b(1.0f);
        m.color().a(is_ellipse ? 0.4f : 1.0f);
        markers.markers().push_back(m);
      }
    });
    return {std::move(map), std::move(markers)};
  }

  void PublishParticles() {
    last_particles_s_ = stamp_s_;
    gm::PoseArray_ poses;
    poses.header().stamp(msgs::ToTime(stamp_s_));
    poses.header().frame_id(config_.map_frame);
    for (const auto& p : slam_.particles()) poses.poses().push_back(msgs::ToPose(p.pose));
    particles_pub_->Publish(poses);
  }

  const NodeConfig& config_;
  FastSlam slam_;
  LandmarkMap map_;                // localization: the loaded map every particle holds
  size_t reseeds_ = 0;             // localization: initial poses taken from the topic
  std::string state_ = "mapping";  // mapping, or localization's tracking / lost (UpdateLocalizationState)
  EventMerger merger_;
  size_t published_waiting_ = 0;  // merger_.queued() in the last status
  std::unique_ptr<transport::Publisher<gm::PoseWithCovarianceStamped_>> pose_pub_;
  std::unique_ptr<transport::Publisher<tf2_msgs::msg::dds_::TFMessage_>> tf_pub_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::LandmarkMap_>> map_pub_;
  std::unique_ptr<transport::Publisher<visualization_msgs::msg::dds_::MarkerArray_>> markers_pub_;
  std::unique_ptr<transport::Publisher<gm::PoseArray_>> particles_pub_;
  std::unique_ptr<transport::Publisher<nav_msgs::msg::dds_::Path_>> path_pub_;
  TrajectoryRecord trajectory_;  // the mean pose after every odometry step
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::SlamStatus_>> status_pub_;
  std::unique_ptr<transport::Publisher<nav_msgs::msg::dds_::OccupancyGrid_>> grid_pub_;  // grid enabled only
  StaticMounts mounts_;
  grid::Pose2 last_odom_;
  std::optional<double> last_odom_stamp_s_;  // the newest processed odometry
  bool odometry_restarted_ = false;          // the merge saw the odometry stamps step back
  double stamp_s_ = 0;
  double session_start_s_ = WallSeconds();  // names this mapping session (map_load_time of /map)
  // When each periodic publication last went out (data time); nullopt: not yet.
  std::optional<double> last_map_s_, last_particles_s_, last_path_s_, last_grid_s_;
  size_t odometry_steps_ = 0, observation_steps_ = 0, scan_steps_ = 0, rejected_ = 0;
  RateLimitedLog bad_input_;
  std::unique_ptr<CheckpointWriter> checkpoint_;
  std::optional<size_t> checkpointed_steps_;  // Steps() at the last checkpoint
};

FastSlamNode::FastSlamNode(const NodeConfig& config, transport::Node& node)
    : impl_(std::make_unique<Impl>(config, node)) {
  LogInfo(config.core.particles, " particles", config.core.grid.enabled ? ", with the occupancy grid" : "");
}
FastSlamNode::~FastSlamNode() = default;
void FastSlamNode::Finish() { impl_->Finish(); }

}  // namespace ddslam::fastslam
