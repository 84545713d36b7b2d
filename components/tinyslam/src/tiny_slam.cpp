// The tinySLAM loop (see tiny_slam.hpp).
#include "tinyslam/tiny_slam.hpp"

#include <algorithm>

#include "tinyslam/deskew.hpp"
#include "tinyslam/odometry_fusion.hpp"
#include "tinyslam/scan_tracking.hpp"

namespace ddslam::tinyslam {

TinySlam::TinySlam(const TinySlamConfig& config)
    : config_(config),
      inserter_(config.map),
      matcher_(config.matcher),
      odometry_noise_scale_(config.odometry_fusion.noise_scale_initial),
      velocity_(config.motion) {
  if (config.motion.source == MotionSource::kImu) gyro_.emplace(config.motion.gyro);
  config_.Validate();
  if (config_.loop_closure.enabled) loop_closure_ = std::make_unique<LoopClosure>(config_.loop_closure, config_.map);
  if (config_.loop_closure.enabled && config_.loop_closure.local_front_end) {
    local_ = std::make_unique<LocalSubmaps>(config_.map, config_.loop_closure.local_submap_scans,
                                            config_.loop_closure.local_submap_travel_m);
  }
}

TinySlam::Update TinySlam::AddScan(const Scan& scan, const grid::Pose2& odom_pose,
                                   const std::optional<grid::Pose2>& sweep_motion) {
  // Odometry delta in the robot frame, applied to the SLAM pose (none right after an odometry restart).
  const MotionPrior prior =
      last_odom_ ? OdometryPrior(config_.odometry_fusion, grid::Between(*last_odom_, odom_pose), odometry_noise_scale_)
                 : MotionPrior::Unknown(MotionSource::kOdometry);
  const Update update = AddPredicted(scan, odom_pose, prior, sweep_motion);
  if (update.accepted) last_odom_ = odom_pose;
  return update;
}

TinySlam::Update TinySlam::AddScanAlone(const Scan& scan, bool deskew) {
  const double sweep_s = SweepSeconds(scan);
  const std::optional<grid::Pose2> sweep_motion =
      deskew && sweep_s > 0 ? velocity_.MotionOver(sweep_s) : std::optional<grid::Pose2>();
  // The map frame starts at the first scan's pose.
  MotionPrior prior = velocity_.Predict(scan.stamp_s);
  const std::optional<double> last_s = velocity_.newest_stamp_s();
  if (gyro_ && last_s) prior = WithGyroTurn(prior, *gyro_, *last_s, scan.stamp_s, config_.motion);
  const Update update = AddPredicted(scan, grid::Pose2{}, prior, sweep_motion);
  if (update.accepted) {
    velocity_.Add(scan.stamp_s, update.pose);
    // Two scans matched at one pose: the robot stood still, and what the gyro turned is its bias.
    if (gyro_ && last_s && velocity_.StoodStill()) gyro_->Still(*last_s, scan.stamp_s);
    if (gyro_) gyro_->DropBefore(scan.stamp_s);  // the next prediction starts here
  }
  return update;
}

std::string TinySlam::AddGyroRate(double stamp_s, double rate_radps) {
  if (!gyro_) return "motion.source is not imu";
  return gyro_->AddRate(stamp_s, rate_radps);
}

TinySlam::Update TinySlam::AddPredicted(const Scan& scan, const grid::Pose2& first_pose, const MotionPrior& prior,
                                        const std::optional<grid::Pose2>& sweep_motion) {
  Update update;
  update.pose = pose_;
  update.rejection = CheckScan(scan);
  if (!update.rejection.empty()) return update;
  std::vector<BeamEnd> ends = UsableReturns(scan);
  if (sweep_motion) DeskewReturns(ends, scan, *sweep_motion);
  // Taken once: the insertion and loop closure's kept scan both use them.
  const std::vector<float> no_return_angles = inserter_.NoReturnAngles(scan);

  if (!grid_) {
    // The map frame starts where odometry is at the first scan.
    pose_ = first_pose;
    const double size = config_.map.initial_size_m;
    const int cells = static_cast<int>(std::ceil(size / config_.map.resolution_m));
    grid_ = std::make_unique<grid::OccupancyGrid>(config_.map.resolution_m, cells, cells,
                                                  grid::Point2{pose_.x_m - size / 2, pose_.y_m - size / 2},
                                                  config_.map.growable, config_.map.unknown_match_value);
    inserter_.Insert(*grid_, grid::Compose(pose_, scan.mount), ends, no_return_angles, config_.map.insert_quality);
    if (local_) local_->Insert(inserter_, pose_, scan.mount, ends, no_return_angles, config_.map.insert_quality);
    update.trajectory_corrected =
        RecordForLoopClosure(scan, Eigen::Matrix3d::Zero(), ends, no_return_angles, config_.map.insert_quality);
    update.covariance = OdometryStepCovariance(config_.odometry_fusion, grid::Pose2{});
  } else {
    // Matched against the local submap (in its frame) when there is one, else the global grid.
    const grid::OccupancyGrid* local_grid =
        local_ ? local_->MatchGrid(config_.loop_closure.local_submap_min_scans) : nullptr;
    const grid::Pose2 frame = local_grid != nullptr ? local_->MatchFrame() : grid::Pose2{};
    const TrackedPose tracked = TrackScan(local_grid != nullptr ? *local_grid : *grid_, matcher_, config_, ends,
                                          scan.mount, grid::Between(frame, pose_), prior, odometry_noise_scale_);
    const ScanMatcher::Result& match = tracked.match;
    pose_ = grid::Compose(frame, tracked.pose);
    // The covariance from the submap's frame to the map's.
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    rotation.topLeftCorner<2, 2>() << std::cos(frame.yaw_rad), -std::sin(frame.yaw_rad), std::sin(frame.yaw_rad),
        std::cos(frame.yaw_rad);
    const Eigen::Matrix3d rotated = rotation * tracked.covariance * rotation.transpose();
    update.covariance = 0.5 * (rotated + rotated.transpose());  // exactly symmetric
    update.match_score = match.score;
    update.iterations = match.iterations;
    update.corrected = match.improved;
    const float quality = match.improved ? config_.map.refined_insert_quality : config_.map.insert_quality;
    inserter_.Insert(*grid_, grid::Compose(pose_, scan.mount), ends, no_return_angles, quality);
    if (local_) local_->Insert(inserter_, pose_, scan.mount, ends, no_return_angles, quality);
    update.trajectory_corrected =
        RecordForLoopClosure(scan, tracked.odometry_covariance, ends, no_return_angles, quality);
  }
  ++scans_inserted_;
  update.accepted = true;
  update.pose = pose_;
  return update;
}

bool TinySlam::RecordForLoopClosure(const Scan& scan, const Eigen::Matrix3d& step_covariance,
                                    const std::vector<BeamEnd>& ends, const std::vector<float>& no_return_angles_rad,
                                    float quality) {
  if (!loop_closure_) return false;
  std::optional<LoopClosure::Correction> correction =
      loop_closure_->AddScan(pose_, step_covariance, scan, ends, quality, no_return_angles_rad);
  if (!correction) return false;
  Apply(std::move(*correction));
  return true;
}

void TinySlam::Apply(LoopClosure::Correction correction) {
  pose_ = grid::Compose(correction.transform, pose_);
  velocity_.Transform(correction.transform);
  if (local_) local_->ApplyCorrection(correction.transform);
  grid_ = std::move(correction.map);
}

bool TinySlam::Finish() {
  if (!loop_closure_) return false;
  std::optional<LoopClosure::Correction> correction = loop_closure_->Finish();
  if (!correction) return false;
  Apply(std::move(*correction));
  return true;
}

std::vector<grid::Pose2> TinySlam::ScanPoses() const {
  return loop_closure_ ? loop_closure_->ScanPoses() : std::vector<grid::Pose2>{};
}

std::optional<LoopClosureStats> TinySlam::loop_closure_stats() const {
  if (!loop_closure_) return std::nullopt;
  return loop_closure_->stats();
}

void TinySlam::Restore(const grid::Pose2& pose, const std::optional<grid::Pose2>& last_odom, size_t scans_inserted,
                       grid::OccupancyGrid map, double odometry_noise_scale) {
  odometry_noise_scale_ = std::clamp(odometry_noise_scale, config_.odometry_fusion.noise_scale_min,
                                     config_.odometry_fusion.noise_scale_max);
  pose_ = pose;
  last_odom_ = last_odom;
  velocity_.Clear();
  scans_inserted_ = scans_inserted;
  grid_ = std::make_unique<grid::OccupancyGrid>(std::move(map));
  // The graph starts anew at the restored pose (it is not checkpointed); maps it rebuilds start from
  // the restored one, which holds the scans before the restore.
  if (loop_closure_) {
    loop_closure_ = std::make_unique<LoopClosure>(config_.loop_closure, config_.map,
                                                  std::make_shared<const grid::OccupancyGrid>(*grid_));
  }
  // A resumed session's front end matches the restored map: the graph that would close loops onto
  // it is not checkpointed, so local submaps would let the new scans drift away from it.
  local_.reset();
}

}  // namespace ddslam::tinyslam
