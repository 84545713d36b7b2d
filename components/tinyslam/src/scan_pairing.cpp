// Pairing of scans with odometry (see scan_pairing.hpp).
#include "tinyslam/scan_pairing.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "tinyslam/deskew.hpp"

namespace ddslam::tinyslam {
namespace {

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", s);
  return text;
}

std::string Metres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f m", m);
  return text;
}

}  // namespace

ScanPairing::ScanPairing(const ScanPairingConfig& config)
    : config_(config),
      odometry_(config.process_every_scan ? std::numeric_limits<size_t>::max() : config.max_odometry_live) {}

Admission ScanPairing::CheckAhead(double stamp_s, const std::optional<double>& own_newest_s,
                                  const std::optional<double>& other_newest_s, OutlierRun& run) const {
  const auto near = [&](const std::optional<double>& newest) {
    return newest && stamp_s <= *newest + config_.jump_ahead_s;
  };
  if (config_.process_every_scan || (!own_newest_s && !other_newest_s) || near(own_newest_s) || near(other_newest_s)) {
    run.count = 0;
    return Admission::kQueued;
  }
  return ContinuesRun(stamp_s, run) ? Admission::kRestart : Admission::kOutlier;  // gone on from there: follow it
}

bool ScanPairing::ContinuesRun(double stamp_s, OutlierRun& run) const {
  const bool continues = run.count > 0 && stamp_s > run.last_s && stamp_s <= run.last_s + config_.jump_ahead_s;
  run.count = continues ? run.count + 1 : 1;
  run.last_s = stamp_s;
  if (run.count < config_.outliers_to_follow) return false;
  run.count = 0;
  return true;
}

ScanPairing::Verdict ScanPairing::Judge(double stamp_s, const std::optional<double>& own_newest_s,
                                        const std::optional<double>& other_newest_s, OutlierRun& run,
                                        OutlierRun& behind, const std::string& stream, bool& went_back) {
  Verdict v;
  went_back = false;
  if (own_newest_s && stamp_s <= *own_newest_s) {
    if (stamp_s >= *own_newest_s - config_.jump_back_s) {
      v.admission = Admission::kDuplicate;
      v.message = "stamped " + Seconds(stamp_s) + ", not after the previous one (" + Seconds(*own_newest_s) + ")";
      return v;
    }
    if (!ContinuesRun(stamp_s, behind)) {
      v.admission = Admission::kOutlier;
      v.message = "stamped " + Seconds(stamp_s) + ", " + Seconds(*own_newest_s - stamp_s) +
                  " before the previous one: an outlier, dropped, unless the " + stream + " stamps go on from there";
      return v;
    }
    went_back = true;
    v.admission = Admission::kRestart;
    v.message = "the " + stream + " stamps went back " + Seconds(*own_newest_s - stamp_s) + " (to " + Seconds(stamp_s) +
                ") and went on from there: a restarted source or a log replayed from its start; followed from here";
    return v;
  }
  behind.count = 0;
  v.admission = CheckAhead(stamp_s, own_newest_s, other_newest_s, run);
  if (v.admission == Admission::kOutlier) {
    v.message = "stamped " + Seconds(stamp_s) + ", more than " + Seconds(config_.jump_ahead_s) +
                " ahead of the scans and the odometry: an outlier, dropped";
  } else if (v.admission == Admission::kRestart) {
    v.message =
        "the " + stream + " stamps jumped ahead to " + Seconds(stamp_s) + " and went on from there: following them";
  }
  return v;
}

ScanPairing::Verdict ScanPairing::AddScan(Scan scan, double now_s) {
  bool went_back = false;
  Verdict v = Judge(scan.stamp_s, newest_scan_s_, newest_odometry_s_, scan_outliers_, scan_behind_, "scan", went_back);
  if (v.admission == Admission::kDuplicate || v.admission == Admission::kOutlier) return v;
  if (went_back) {
    v.message += "; " + std::to_string(pending_.size()) + " waiting scans dropped";
    pending_.clear();
  }
  newest_scan_s_ = scan.stamp_s;
  pending_.push_back({std::move(scan), now_s + config_.odom_wait_s});
  return v;
}

ScanPairing::Verdict ScanPairing::AddOdometry(double stamp_s, const grid::Pose2& pose) {
  bool went_back = false;
  Verdict v =
      Judge(stamp_s, newest_odometry_s_, newest_scan_s_, odometry_outliers_, odometry_behind_, "odometry", went_back);
  if (v.admission == Admission::kDuplicate || v.admission == Admission::kOutlier) return v;
  if (v.admission == Admission::kQueued && config_.odom_max_speed_mps > 0 && !odometry_.empty()) {
    const double dt_s = stamp_s - odometry_.newest_stamp();
    const grid::Pose2& last = odometry_.newest_pose();
    const double jump_m = std::hypot(pose.x_m - last.x_m, pose.y_m - last.y_m);
    if (jump_m > config_.odom_max_speed_mps * dt_s + 0.5) {
      odometry_.clear();
      v = {Admission::kRestart, "odometry jumped " + Metres(jump_m) + " in " + Seconds(dt_s) +
                                    " (faster than odom_max_speed_mps): its source restarted; the next scan is " +
                                    "predicted at the current pose"};
    }
  }
  // After a restart, or live across a gap longer than jump_ahead_s (the stream rejoined the scans'
  // time), nothing interpolates between the old poses and the new. Lossless, the poses before a gap
  // in the log stay for the scans still on their way (the odometry stream can run far ahead of the
  // scans'); no scan falls inside the gap.
  if (v.admission == Admission::kRestart ||
      (!config_.process_every_scan && newest_odometry_s_ && stamp_s > *newest_odometry_s_ + config_.jump_ahead_s)) {
    odometry_.clear();
  }
  newest_odometry_s_ = stamp_s;
  odometry_.Add(stamp_s, pose);
  return v;
}

ScanPairing::Taken ScanPairing::Take(double now_s) {
  Taken out;
  size_t ready = 0;
  // The time a scan needs odometry up to: its last beam's with deskew, else its stamp.
  const auto needed_s = [this](const Scan& scan) { return scan.stamp_s + (config_.deskew ? SweepSeconds(scan) : 0.0); };
  if (config_.scans_alone && config_.gyro_gated) {
    while (ready < pending_.size() && gyro_until_s_ && pending_[ready].scan.stamp_s <= *gyro_until_s_) ++ready;
  } else if (config_.scans_alone) {
    ready = pending_.size();
  } else if (!odometry_.empty()) {
    while (ready < pending_.size() && needed_s(pending_[ready].scan) <= odometry_.newest_stamp()) ++ready;
  }
  if (!config_.process_every_scan && ready > 1) {
    out.skipped = ready - 1;
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(ready - 1));
    ready = 1;
  }
  for (size_t i = 0; i < ready; ++i) {
    Scan scan = std::move(pending_.front().scan);
    pending_.pop_front();
    if (config_.scans_alone) {
      out.ready.push_back({std::move(scan), grid::Pose2{}, std::nullopt});
      continue;
    }
    const auto odom = odometry_.At(scan.stamp_s);
    if (!odom) {
      out.dropped.push_back("scan at " + Seconds(scan.stamp_s) + ": no odometry that early");
      continue;
    }
    std::optional<grid::Pose2> sweep_motion;
    if (config_.deskew && SweepSeconds(scan) > 0) {
      if (const auto end = odometry_.At(needed_s(scan))) sweep_motion = grid::Between(*odom, *end);
    }
    out.ready.push_back({std::move(scan), *odom, sweep_motion});
  }
  if (!config_.process_every_scan) {
    // Live: a scan waits for odometry covering it at most odom_wait_s of wall-clock time; one whose
    // stamp is covered but not its whole sweep goes without deskew.
    while (!pending_.empty() && (pending_.front().deadline_s <= now_s || pending_.size() > config_.max_pending_live)) {
      Scan& scan = pending_.front().scan;
      if (config_.scans_alone) {
        out.ready.push_back({std::move(scan), grid::Pose2{}, std::nullopt});
      } else if (const auto odom = odometry_.At(scan.stamp_s)) {
        out.ready.push_back({std::move(scan), *odom, std::nullopt});
      } else {
        out.dropped.push_back("scan at " + Seconds(scan.stamp_s) + ": no odometry covering it within " +
                              Seconds(config_.odom_wait_s));
      }
      pending_.pop_front();
    }
  }
  // Odometry older than what the next scan can need goes (scans come in stamp order).
  if (const auto oldest = !pending_.empty() ? std::optional<double>(pending_.front().scan.stamp_s) : newest_scan_s_) {
    odometry_.DropBefore(*oldest);
  }
  return out;
}

ScanPairing::Taken ScanPairing::Flush() {
  Taken out = Take(-std::numeric_limits<double>::infinity());
  for (Waiting& waiting : pending_) {
    if (config_.scans_alone) {
      out.ready.push_back({std::move(waiting.scan), grid::Pose2{}, std::nullopt});
    } else if (const auto odom = odometry_.At(waiting.scan.stamp_s)) {
      out.ready.push_back({std::move(waiting.scan), *odom, std::nullopt});
    } else {
      out.dropped.push_back("scan at " + Seconds(waiting.scan.stamp_s) + ": no odometry covering it at the end");
    }
  }
  pending_.clear();
  return out;
}

}  // namespace ddslam::tinyslam
