#pragma once
// Pairs each scan with the odometry pose at its own stamp (tinySLAM improved takes odometry from
// topics, not from a robot model; scans are not interpolated). Scans wait until odometry covers
// their stamp: lossless (every scan, in order, waiting as long as it takes: nothing is ever
// dropped) or live (a scan waits at most odom_wait_s of wall-clock time, whatever the odometry
// rate; when scans queue up behind the matcher only the newest is processed, the older skipped).
// A scan with a time increment waits for odometry covering its whole sweep (deskew); live, one whose
// wait ends with only its stamp covered goes without deskew rather than not at all.
// Stamps are checked per stream the way tf2 treats time: a step back of more than jump_back_s is a
// restart (that stream's state is reset) once outliers_to_follow samples in a row go on from there,
// and until then an outlier (one peer's sample stamped in the past clears nothing); a sample far
// ahead of its stream and of the other stream is an outlier (dropped, it does not become the newest)
// unless the stream goes on from there.
#include <algorithm>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "tinyslam/odometry_buffer.hpp"
#include "tinyslam/scan.hpp"

namespace ddslam::tinyslam {

// The pairing policy's parameters (the process's process_every_scan, odom_wait_s, jump_*_s).
struct ScanPairingConfig {
  bool process_every_scan = false;
  double odom_wait_s = 0.5;         // live: wall-clock seconds a scan waits for odometry covering it
  size_t max_pending_live = 50;     // live: waiting scans beyond this drop the oldest
  size_t max_odometry_live = 2000;  // live: odometry poses kept (lossless keeps what scans still need)
  double jump_back_s = 1.0;         // a stream stepping back more than this (outliers_to_follow in a row) restarted
  // Live: ahead of its stream and the other by more than this, an outlier, unless outliers_to_follow
  // in a row go on from there. Lossless (a recorded log, in order): a gap in the log, followed at once
  // (which stream's sample comes first after a gap depends on the processes' timing).
  double jump_ahead_s = 30.0;
  int outliers_to_follow = 3;
  // An odometry pose farther from the previous one than this speed (plus 0.5 m) allows: the source
  // restarted its dead reckoning (a respawned odometry process starts again at zero); 0: off.
  double odom_max_speed_mps = 5.0;
  // Motion deskew (tinyslam/deskew.hpp) for scans with a time increment: such a scan waits for
  // odometry covering its whole sweep, and its pair carries the robot's motion over the sweep.
  bool deskew = true;
  // No odometry (tinyslam.motion.source scans): a scan is ready once taken, in stamp order, with the
  // same stamp checks; Pair::odom_pose is then the identity.
  bool scans_alone = false;
  // ... with a gyro (motion.source imu): lossless, a scan waits until the gyro has passed its stamp;
  // live, at most odom_wait_s, then it goes on what the gyro has.
  bool gyro_gated = false;
};

// What became of one incoming sample.
enum class Admission {
  kQueued,     // taken
  kDuplicate,  // not after the previous one of its stream (within jump_back_s): dropped
  kRestart,    // the stream went on from a step back or a jump: its state was reset, then it was taken
  kOutlier,    // far ahead of both streams, or behind its own, and not (yet) gone on from there: dropped
};

// Scans waiting for odometry, and the odometry they wait for.
class ScanPairing {
 public:
  // A scan and the odometry pose at its stamp, ready for the core.
  struct Pair {
    Scan scan;
    grid::Pose2 odom_pose;
    // With deskew: the robot's pose at the last beam relative to odom_pose (nullopt: no deskew).
    std::optional<grid::Pose2> sweep_motion;
  };
  // What one call to Take produced, oldest first.
  struct Taken {
    std::vector<Pair> ready;
    size_t skipped = 0;                // live: older ready scans passed over for the newest
    std::vector<std::string> dropped;  // scans given up, each with the reason
  };
  // An admission and, for anything but kQueued, what to tell the user.
  struct Verdict {
    Admission admission = Admission::kQueued;
    std::string message;
  };

  explicit ScanPairing(const ScanPairingConfig& config);

  // `now_s`: a monotonic wall clock (seconds), for the live wait.
  Verdict AddScan(Scan scan, double now_s);
  // gyro_gated: the gyro has samples up to `stamp_s`.
  void AddGyroStamp(double stamp_s) { gyro_until_s_ = std::max(gyro_until_s_.value_or(stamp_s), stamp_s); }
  // kRestart here means the odometry source restarted (its stamps stepped back, or its pose jumped
  // farther than odom_max_speed_mps allows): the caller re-anchors the core's odometry.
  Verdict AddOdometry(double stamp_s, const grid::Pose2& pose);
  // The scans whose odometry is known, and those given up (live: past their wall-clock wait).
  Taken Take(double now_s);
  // The end of the data: the scans still waiting for odometry over their sweep go without deskew
  // (their stamp is covered); those not covered at all are dropped with the reason.
  Taken Flush();

  std::optional<double> newest_scan_stamp_s() const { return newest_scan_s_; }
  size_t pending() const { return pending_.size(); }
  size_t odometry_held() const { return odometry_.size(); }

 private:
  // A run of samples far ahead of a stream: once it is long and consistent, the stream follows it.
  struct OutlierRun {
    double last_s = 0;
    int count = 0;
  };
  struct Waiting {
    Scan scan;
    double deadline_s;  // live: wall-clock time after which it is given up
  };
  // What a sample stamped `stamp_s` is to its stream (`went_back`: a restart by a step back).
  Verdict Judge(double stamp_s, const std::optional<double>& own_newest_s, const std::optional<double>& other_newest_s,
                OutlierRun& run, OutlierRun& behind, const std::string& stream, bool& went_back);
  // kOutlier, or kQueued when `stamp_s` is within reach of the newest of either stream (or the run
  // of outliers it continues is long enough to follow, or the pairing is lossless).
  Admission CheckAhead(double stamp_s, const std::optional<double>& own_newest_s,
                       const std::optional<double>& other_newest_s, OutlierRun& run) const;
  // Whether `stamp_s` makes `run` outliers_to_follow samples long, each after the one before and
  // within jump_ahead_s of it (the run restarts at `stamp_s` otherwise).
  bool ContinuesRun(double stamp_s, OutlierRun& run) const;

  ScanPairingConfig config_;
  OdometryBuffer odometry_;
  std::deque<Waiting> pending_;
  std::optional<double> newest_scan_s_, newest_odometry_s_;
  std::optional<double> gyro_until_s_;            // gyro_gated: the newest gyro sample's stamp
  OutlierRun scan_outliers_, odometry_outliers_;  // ahead of both streams
  OutlierRun scan_behind_, odometry_behind_;      // behind their own stream
};

}  // namespace ddslam::tinyslam
