#pragma once
// The tinyslam process: /scan + /odom in; /pose, tf map->odom, /trajectory, /map and /slam/status out.
// Thin glue: checks every message, converts it, hands it to the pairing and the core, publishes.
// In localization mode (tinyslam.mode) the core is the Localizer on a fixed map (from a file, or
// /map in) with /initialpose in; /map goes out only when the map came from a file.
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "checkpoint.hpp"
#include "common/checkpoint_file.hpp"
#include "common/duration_summary.hpp"
#include "common/log.hpp"
#include "ddslam_msgs.h"
#include "nav_msgs.h"
#include "node_config.hpp"
#include "runtime/static_mounts.hpp"
#include "runtime/trajectory_record.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "tinyslam/localization.hpp"
#include "tinyslam/scan_pairing.hpp"
#include "tinyslam/tiny_slam.hpp"
#include "transport/node.hpp"

namespace ddslam::tinyslam {

// The running process: owns the core, the pairing of scans with odometry and the DDS endpoints.
class TinySlamNode {
 public:
  TinySlamNode(const NodeConfig& config, transport::Node& node);
  void Finish();

 private:
  using Time = builtin_interfaces::msg::dds_::Time_;
  void OnScan(const sensor_msgs::msg::dds_::LaserScan_& msg);
  // Holds the first scans until /tf_static gives their mount or mount_wait_s passes; true while
  // `msg` (and those before it) are held.
  bool HoldForMount(const sensor_msgs::msg::dds_::LaserScan_& msg);
  // The held scans, in order, once the mount is known or the wait is over.
  void ReleaseHeldScans(double now_s, bool end_of_data);
  void AddScan(const sensor_msgs::msg::dds_::LaserScan_& msg);
  void OnImu(const sensor_msgs::msg::dds_::Imu_& msg);
  void OnOdometry(const nav_msgs::msg::dds_::Odometry_& msg);
  void ProcessReadyScans();
  void Process(const ScanPairing::Pair& pair);
  void PublishCountersIfChanged();
  // Scans received and held: waiting for odometry, the laser mount or (localization) the map.
  size_t WaitingScans() const;
  static double SecondsSince(std::chrono::steady_clock::time_point start);
  // Counts one core update: rejected (warning why) or processed (its time, the newest stamp); true
  // when processed.
  bool Count(bool accepted, const std::string& rejection, double took_s, double stamp_s);
  void PublishPose(const grid::Pose2& pose, const Eigen::Matrix3d& covariance, const Time& stamp);
  // Localization mode (tinyslam_node_localization.cpp): the map's source, a map in, an initial pose
  // in, one scan tracked.
  void SetUpLocalization(transport::Node& node);
  void OnMap(const nav_msgs::msg::dds_::OccupancyGrid_& msg);
  void RefuseMap(const nav_msgs::msg::dds_::OccupancyGrid_& msg, const std::string& problem);
  void StartLocalization(const grid::OccupancyMap& map, const std::string& source);
  void OnInitialPose(const geometry_msgs::msg::dds_::PoseWithCovarianceStamped_& msg);
  void ProcessLocalized(const ScanPairing::Pair& pair);
  // Scans that are not processed at the end: what Finish says about them.
  void RejectScansWaitingForMap();
  void PublishStatus(const Time& stamp, double took_s, double match_score);
  void PublishMap();
  // /trajectory: thinned to trajectory_publish_max_poses while running, every pose when `whole`.
  void PublishTrajectory(bool whole);
  // Takes loop closure's corrected poses into the trajectory.
  void CorrectTrajectory();
  void ResumeFrom(const CheckpointConfig& checkpoint);
  // Hands the current state to the checkpoint writer (if checkpoints are on and anything changed);
  // `after_write` runs once it is on disk.
  void SubmitCheckpoint(std::function<void()> after_write = {});

  NodeConfig config_;
  TinySlam slam_;
  ScanPairing pairing_;
  std::unique_ptr<transport::Publisher<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>> pose_pub_;
  std::unique_ptr<transport::Publisher<tf2_msgs::msg::dds_::TFMessage_>> tf_pub_;
  std::unique_ptr<transport::Publisher<nav_msgs::msg::dds_::Path_>> path_pub_;
  std::unique_ptr<transport::Publisher<nav_msgs::msg::dds_::OccupancyGrid_>> map_pub_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::SlamStatus_>> status_pub_;
  TrajectoryRecord trajectory_;             // every processed scan's pose
  double last_stamp_s_ = 0;                 // the newest processed scan's stamp
  std::optional<double> last_map_stamp_s_;  // when /map was last sent (data time)
  size_t processed_ = 0, skipped_ = 0, rejected_ = 0;
  size_t published_events_ = 0;   // processed + skipped + rejected in the last status
  size_t published_waiting_ = 0;  // WaitingScans() in the last status
  StaticMounts mounts_;
  DurationSummary update_times_;
  RateLimitedLog bad_input_;
  double session_start_s_;  // names this mapping session (kept by a resume)
  std::unique_ptr<CheckpointWriter> checkpoint_;
  std::optional<size_t> checkpointed_scans_;              // processed_ at the last checkpoint
  std::vector<sensor_msgs::msg::dds_::LaserScan_> held_;  // the first scans, waiting for their mount
  std::optional<double> first_scan_wall_s_;               // when the first scan arrived (monotonic)
  bool mount_wait_over_ = false;
  // Localization mode: the tracker (null until the map is known), the map it was built from, and the
  // scans that came before the map (at most 1000, the oldest dropped as skipped).
  std::unique_ptr<Localizer> localizer_;
  std::optional<grid::OccupancyMap> localization_map_;
  std::deque<ScanPairing::Pair> waiting_for_map_;
  std::string last_refused_map_;   // stamp, size and frame of the last map refused
  std::string state_ = "mapping";  // SlamStatus.state
  size_t last_hypotheses_ = 0;     // localization: the places the last scan left open
  RateLimitedLog hypotheses_log_;
};

}  // namespace ddslam::tinyslam
