// Pairing of scans with odometry (see scan_pairing.hpp).
#include "tinyslam/scan_pairing.hpp"

namespace ddslam::tinyslam {

std::string ScanPairing::AddScan(Scan scan) {
  if (newest_scan_stamp_s_ && scan.stamp_s <= *newest_scan_stamp_s_) {
    return "stamped " + std::to_string(scan.stamp_s) + " s, not after the previous one (" +
           std::to_string(*newest_scan_stamp_s_) + " s)";
  }
  newest_scan_stamp_s_ = scan.stamp_s;
  pending_.push_back(std::move(scan));
  return "";
}

bool ScanPairing::AddOdometry(double stamp_s, const grid::Pose2& pose) { return odometry_.Add(stamp_s, pose); }

ScanPairing::Taken ScanPairing::Take() {
  Taken out;
  if (odometry_.empty()) return out;
  size_t ready = 0;
  while (ready < pending_.size() && pending_[ready].stamp_s <= odometry_.newest_stamp()) ++ready;
  if (!config_.process_every_scan && ready > 1) {
    out.skipped = ready - 1;
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(ready - 1));
    ready = 1;
  }
  for (size_t i = 0; i < ready; ++i) {
    Scan scan = std::move(pending_.front());
    pending_.pop_front();
    const auto odom = odometry_.At(scan.stamp_s);
    if (!odom) {
      out.dropped.push_back("scan at " + std::to_string(scan.stamp_s) + " s: no odometry that early");
      continue;
    }
    out.ready.push_back({std::move(scan), *odom});
  }
  // Lossless, nothing is dropped short of the memory bound; live, odometry lagging more than
  // odom_wait_s behind the newest scan drops the oldest waiting scans.
  const size_t max_pending = config_.process_every_scan ? config_.max_pending_lossless : config_.max_pending_live;
  while (!pending_.empty() &&
         (pending_.size() > max_pending ||
          (!config_.process_every_scan && pending_.back().stamp_s - odometry_.newest_stamp() > config_.odom_wait_s))) {
    out.dropped.push_back("scan at " + std::to_string(pending_.front().stamp_s) + " s: no odometry for it");
    pending_.pop_front();
  }
  return out;
}

}  // namespace ddslam::tinyslam
