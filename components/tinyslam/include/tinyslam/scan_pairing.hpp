#pragma once
// Pairs each scan with the odometry pose at its own stamp (tinySLAM improved takes odometry from
// topics, not from a robot model; scans are not interpolated). Scans wait until odometry covers
// their stamp. Lossless (every scan, in order) or live (when scans queue up behind the matcher, only
// the newest is processed; the older are skipped).
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "tinyslam/odometry_buffer.hpp"
#include "tinyslam/scan.hpp"

namespace ddslam::tinyslam {

// The pairing policy's parameters (the process's process_every_scan and odom_wait_s).
struct ScanPairingConfig {
  bool process_every_scan = false;
  // Live: when odometry lags the newest scan by more than this (data time), waiting scans are dropped.
  double odom_wait_s = 0.5;
  size_t max_pending_lossless = 1000;  // memory bound on waiting scans, lossless
  size_t max_pending_live = 50;        // and live
};

// Scans waiting for odometry, and the odometry they wait for.
class ScanPairing {
 public:
  // A scan and the odometry pose at its stamp, ready for the core.
  struct Pair {
    Scan scan;
    grid::Pose2 odom_pose;
  };
  // What one call to Take produced, oldest first.
  struct Taken {
    std::vector<Pair> ready;
    size_t skipped = 0;                // live: older ready scans passed over for the newest
    std::vector<std::string> dropped;  // scans given up, each with the reason
  };

  explicit ScanPairing(const ScanPairingConfig& config) : config_(config) {}

  // Queues a scan; returns why it was refused (empty: queued). A stamp at or before the newest scan
  // seen is a duplicate (e.g. a transient-local writer re-sending history) or out of order.
  std::string AddScan(Scan scan);
  // Adds odometry; false (ignored) if its stamp is not after the newest odometry.
  bool AddOdometry(double stamp_s, const grid::Pose2& pose);
  // The scans whose odometry is known, and those given up.
  Taken Take();

  std::optional<double> newest_scan_stamp_s() const { return newest_scan_stamp_s_; }
  size_t pending() const { return pending_.size(); }

 private:
  ScanPairingConfig config_;
  OdometryBuffer odometry_;
  std::deque<Scan> pending_;
  std::optional<double> newest_scan_stamp_s_;
};

}  // namespace ddslam::tinyslam
