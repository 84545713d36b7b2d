#pragma once
// tinySLAM/CoreSLAM `.dat` logs (plain or gzip), one line a scan, in two layouts told apart by the
// field count: the CoreSLAM test log exp2.dat (`timestamp_us unused left_ticks right_ticks`, 21
// more robot fields, then the ranges: 707 fields) and the original tinySLAM distribution's
// (`timestamp_us -left_ticks -right_ticks`, three floats, seven zeros, then the ranges: 695 fields).
// Ranges in mm (0: no return). Readings of the wheel encoder counters and the laser are simultaneous.
#include <string>
#include <vector>

#include "datasets/records.hpp"

namespace ddslam::datasets {

// How to read a CoreSLAM log; the defaults are the exp2.dat robot's Hokuyo URG-04LX.
struct CoreslamOptions {
  int beams = 682;                        // ranges at the end of each line
  double fov_rad = 240.0 * M_PI / 180.0;  // first beam to last beam
  bool beams_clockwise = false;           // true: the first range is at +fov/2 (published reversed)
  double range_min_m = 0.02;              // the URG reports codes < 20 mm for errors: NaN
  double range_max_m = 5.6;
  grid::Pose2 laser_mount{0.145, 0.0, 0.0};  // the exp2.dat robot's laser, 0.145 m ahead of the wheel axle
  bool skip_bad_lines = false;
};

// What a read produced, in file order: per line a WheelTicksRecord then a LaserRecord, same stamp.
struct CoreslamLog {
  std::vector<Record> records;
  size_t skipped_lines = 0;
  std::vector<std::string> skipped_reasons;
};

// Throws DatasetError("FILE:LINE: ...") on the first malformed line (wrong field count, a field
// that is not a finite number, negative ranges, a truncated last line) unless skip_bad_lines.
CoreslamLog ReadCoreslam(const std::string& path, const CoreslamOptions& options = {});

// True if the first non-empty line of `path` looks like a CoreSLAM line (an integer stamp, then
// numbers, at least 13 fields); CARMEN lines start with a keyword.
bool IsCoreslamLog(const std::string& path);

}  // namespace ddslam::datasets
