#pragma once
// tinySLAM (Huletski, Kartashov, Krinkin, "The tinySLAM improvements"): a single-hypothesis grid SLAM.
// Each scan: predict the pose from the odometry delta (no robot model), correct it with the
// Monte-Carlo matcher, weigh the match against the odometry by how well the scan constrains each
// direction (tinyslam/odometry_fusion.hpp, an addition to the paper), insert the scan at the corrected pose with the
// lower refined quality if the matcher moved it. Scans are not interpolated between poses (the paper); a scan with a
// time increment is deskewed with the odometry's motion over its sweep (an addition to the paper).
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "grid/occupancy_grid.hpp"
#include "tinyslam/config.hpp"
#include "tinyslam/local_submaps.hpp"
#include "tinyslam/loop_closure.hpp"
#include "tinyslam/motion_prediction.hpp"
#include "tinyslam/scan.hpp"
#include "tinyslam/scan_inserter.hpp"
#include "tinyslam/scan_matcher.hpp"

namespace ddslam::tinyslam {

class TinySlam {
 public:
  explicit TinySlam(const TinySlamConfig& config);

  // What one scan did.
  struct Update {
    bool accepted = false;
    std::string rejection;  // why the scan was not used (map and pose unchanged)
    grid::Pose2 pose;       // robot pose in the map frame after this scan
    double match_score = 0;
    int iterations = 0;
    bool corrected = false;
    // The pose's covariance (x, y, yaw) against the map: the fused match and odometry step
    // (odometry_fusion.hpp Eq. 3), or the odometry step alone when the fusion is off.
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    // Loop closure corrected the trajectory and rebuilt the map with this scan (ScanPoses changed).
    bool trajectory_corrected = false;
  };

  // `odom_pose` is the robot's odometry pose at the scan's stamp; `sweep_motion`, when given, the
  // robot's motion from the stamp to the last beam (the beams are deskewed, tinyslam/deskew.hpp).
  Update AddScan(const Scan& scan, const grid::Pose2& odom_pose,
                 const std::optional<grid::Pose2>& sweep_motion = std::nullopt);
  // A scan with no odometry (motion.source scans): predicted by the constant velocity of the last
  // poses (tinyslam/motion_prediction.hpp, Eq. 5); with `deskew`, its beams moved to the stamp by
  // that velocity over the sweep. The map frame starts at the first scan.
  Update AddScanAlone(const Scan& scan, bool deskew);
  // motion.source imu: one gyro sample (z rate, rad/s); "" or why it was refused. The scans' turn is
  // then the gyro's (Eq. 5g), its bias learned over the spans where the matched poses stood still.
  std::string AddGyroRate(double stamp_s, double rate_radps);
  const odometry::GyroIntegrator* gyro() const { return gyro_ ? &*gyro_ : nullptr; }
  // The odometry source restarted (its poses start over): the next scan is predicted at the current
  // pose (no odometry delta) and matched from there; later deltas are taken from the new poses.
  void ResetOdometry() { last_odom_.reset(); }

  // The end of the data: the loop closure's last optimisation, if any is due; true when it
  // corrected the trajectory and the map.
  bool Finish();

  // Continues from a checkpoint: the pose, the odometry pose of the last scan (nullopt: the next scan
  // is predicted at `pose`, as after ResetOdometry), the scan count, the map and the learned odometry
  // noise scale (clamped to the configured bounds).
  void Restore(const grid::Pose2& pose, const std::optional<grid::Pose2>& last_odom, size_t scans_inserted,
               grid::OccupancyGrid map, double odometry_noise_scale = 1.0);
  const std::optional<grid::Pose2>& last_odometry() const { return last_odom_; }

  const grid::Pose2& pose() const { return pose_; }
  // The map, once the first scan is in.
  const grid::OccupancyGrid* map() const { return grid_.get(); }
  size_t scans_inserted() const { return scans_inserted_; }
  // The learned scale of the odometry noise (odometry_fusion.hpp Eq. 4).
  double odometry_noise_scale() const { return odometry_noise_scale_; }
  // Every scan's pose since construction or Restore, as loop closure corrected it; empty when loop
  // closure is off (the poses are then the ones AddScan returned).
  std::vector<grid::Pose2> ScanPoses() const;
  // nullopt when loop closure is off.
  std::optional<LoopClosureStats> loop_closure_stats() const;

 private:
  TinySlamConfig config_;
  ScanInserter inserter_;
  ScanMatcher matcher_;
  std::unique_ptr<grid::OccupancyGrid> grid_;
  grid::Pose2 pose_;
  std::optional<grid::Pose2> last_odom_;
  size_t scans_inserted_ = 0;
  double odometry_noise_scale_;
  ConstantVelocity velocity_;                     // scans alone: the motion of the last poses
  std::optional<odometry::GyroIntegrator> gyro_;  // motion.source imu
  std::unique_ptr<LoopClosure> loop_closure_;     // null when off
  std::unique_ptr<LocalSubmaps> local_;           // the front end's local submaps; null unless local_front_end
  // One scan from the motion `prior` predicts since the last (`first_pose`: where the map frame
  // starts, at the first scan).
  Update AddPredicted(const Scan& scan, const grid::Pose2& first_pose, const MotionPrior& prior,
                      const std::optional<grid::Pose2>& sweep_motion);
  // Applies a loop closure's correction to the pose and swaps in the rebuilt map.
  void Apply(LoopClosure::Correction correction);
  // Hands the scan just inserted to the loop closure, with its odometry step's covariance.
  bool RecordForLoopClosure(const Scan& scan, const Eigen::Matrix3d& step_covariance, const std::vector<BeamEnd>& ends,
                            const std::vector<float>& no_return_angles_rad, float quality);
};

}  // namespace ddslam::tinyslam
