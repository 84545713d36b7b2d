#pragma once
// Logs whose stamps cannot be replayed (many Radish logs: every stamp equal, all zero, wrapped at a
// counter's width, or in the wrong unit) detected, and replaced by a synthetic clock: scan k at
// (k + 1) * period, the records between two scans spread evenly between them, and the record right
// before a scan that shared its stamp (a FLASER or CoreSLAM line's odometry) stamped with the scan.
#include <optional>
#include <string>
#include <vector>

#include "datasets/records.hpp"

namespace ddslam::datasets {

// Why the laser stamps of `records` cannot be replayed, or nullopt when they can: fewer than two
// scans never count; all equal; a step back of more than 1 s; more than 5 % of steps (and at least
// three) not forward;
// or a median step under 0.1 ms (no planar lidar turns at 10 kHz).
std::optional<std::string> DegenerateStamps(const std::vector<Record>& records);

// Restamps every record on the synthetic clock (see above); `period_s` > 0.
void ApplySyntheticClock(std::vector<Record>& records, double period_s);

}  // namespace ddslam::datasets
