#pragma once
// What a run hears of its graph on its own participant: the backend's poses, status counts and
// final trajectory, the front ends' drops, the odometry process's /odom, whether a map was
// published, the final landmark map.
#include "eval/trajectory.hpp"
#include "run/run_report.hpp"
#include "transport/node.hpp"

namespace ddslam::run {

// Subscriptions that fill a RunRecord while the node spins.
class RunCollector {
 public:
  // `fastslam_grid`: fastslam with its grid also accounts for scans.
  RunCollector(transport::Node& node, RunRecord& record, bool tinyslam, bool fastslam_grid);

  size_t events() const { return events_; }    // accounted for: processed + skipped + rejected
  size_t waiting() const { return waiting_; }  // received, not yet accounted for
  bool have_map() const { return have_map_; }
  // Inputs the front ends dropped (never reaching the backend): scans for tinyslam and fastslam's
  // grid; odometry messages, and camera frames aruco dropped (no /landmarks for them), for fastslam.
  size_t DroppedUpstream() const;
  // The backend's whole trajectory, which it publishes last (it also holds poses computed while
  // stopping and what loop closure corrected after the poses went out).
  const eval::Trajectory& final_path() const { return final_path_; }

 private:
  void SubscribeDrops(transport::Node& node);
  void SubscribeBackend(transport::Node& node);

  RunRecord& record_;
  const bool tinyslam_, fastslam_grid_;
  size_t events_ = 0, waiting_ = 0;
  size_t scans_dropped_ = 0, odometry_dropped_ = 0, frames_dropped_ = 0;
  bool have_map_ = false;
  eval::Trajectory final_path_;
};

}  // namespace ddslam::run
