// The tinySLAM core's check of an incoming scan.
#include "tinyslam/scan.hpp"

namespace ddslam::tinyslam {

std::string CheckScan(const Scan& scan) {
  const std::string problem = grid::CheckScanGeometry(scan);
  if (!problem.empty()) return problem;
  if (UsableReturns(scan).empty()) return "no beam of the scan has a usable range";
  return "";
}

}  // namespace ddslam::tinyslam
