// A dataset's scans placed by a trajectory (see scan_placement.hpp).
#include "run/scan_placement.hpp"

#include <optional>
#include <variant>

namespace ddslam::run {

std::vector<ScanReturns> ReturnsOfScans(const datasets::Dataset& dataset) {
  std::vector<ScanReturns> scans;
  for (const datasets::Record& record : dataset.records) {
    const auto* scan = std::get_if<datasets::LaserRecord>(&record);
    if (scan == nullptr) continue;
    ScanReturns returns{scan->stamp_s, {}};
    for (const grid::BeamEnd& end : grid::UsableReturns(*scan))
      returns.returns_m.push_back(grid::Transform(scan->mount, end.point));
    scans.push_back(std::move(returns));
  }
  return scans;
}

Placement PlaceScans(const std::vector<ScanReturns>& scans, const eval::Trajectory& trajectory) {
  Placement placement;
  for (const ScanReturns& scan : scans) {
    const std::optional<grid::Pose2> pose = eval::PoseAt(trajectory, scan.stamp_s);
    if (!pose) {
      ++placement.outside;
      continue;
    }
    placement.scans.push_back({*pose, scan.returns_m});
  }
  return placement;
}

}  // namespace ddslam::run
