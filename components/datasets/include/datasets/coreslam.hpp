#pragma once
// tinySLAM/CoreSLAM `.dat` logs (the original CoreSLAM test log exp2.dat, plain or gzip): one line a
// scan, `timestamp_us unused left_ticks right_ticks`, 21 more robot fields, then the laser ranges
// in mm (0: no return). Readings of the wheel encoder counters and the laser are simultaneous.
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

// True if the first non-empty line of `path` looks like a CoreSLAM line (numbers only, at least
// 25 fields); CARMEN lines start with a keyword.
bool IsCoreslamLog(const std::string& path);

}  // namespace ddslam::datasets
