// Scan checks and the extraction of usable returns.
#include "tinyslam/scan.hpp"

#include <cmath>

namespace ddslam::tinyslam {

std::string CheckScan(const Scan& scan) {
  if (scan.ranges_m.empty()) return "the scan has no ranges";
  if (!std::isfinite(scan.angle_min_rad) || !std::isfinite(scan.angle_increment_rad) ||
      scan.angle_increment_rad == 0.0) {
    return "the scan's angle_min/angle_increment are not finite and non-zero";
  }
  const double last_angle =
      scan.angle_min_rad + static_cast<double>(scan.ranges_m.size() - 1) * scan.angle_increment_rad;
  if (!std::isfinite(scan.angle_max_rad) ||
      std::abs(last_angle - scan.angle_max_rad) > 1.5 * std::abs(scan.angle_increment_rad)) {
    return "the scan has " + std::to_string(scan.ranges_m.size()) +
           " ranges, which does not match angle_min, angle_max and angle_increment";
  }
  if (!std::isfinite(scan.range_min_m) || !std::isfinite(scan.range_max_m) || scan.range_min_m < 0 ||
      scan.range_max_m <= scan.range_min_m) {
    return "the scan's range_min/range_max are inconsistent";
  }
  if (UsableReturns(scan).empty()) return "no beam of the scan has a usable range";
  return "";
}

std::vector<BeamEnd> UsableReturns(const Scan& scan) {
  std::vector<BeamEnd> ends;
  ends.reserve(scan.ranges_m.size());
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r < scan.range_min_m || r > scan.range_max_m) continue;
    const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    ends.push_back({{r * std::cos(a), r * std::sin(a)}, r, a});
  }
  return ends;
}

}  // namespace ddslam::tinyslam
