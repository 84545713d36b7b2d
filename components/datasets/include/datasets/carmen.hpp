#pragma once
// CARMEN logs (FLASER, ROBOTLASER1, ODOM lines; plain or gzip): the Intel Research Lab and the
// Freiburg/Radish corrected logs.
#include <string>
#include <vector>

#include "datasets/records.hpp"

namespace ddslam::datasets {

// How to read a CARMEN log.
struct CarmenOptions {
  // FLASER lines carry no angles: the front laser of these logs spans 180 degrees from -90 (an odd
  // count of readings inclusively, an even count fov / n apart).
  double flaser_fov_rad = 3.14159265358979323846;
  // SICK LMS returns at or beyond this are "no return" (+Inf).
  double max_range_m = 50.0;
  double min_range_m = 0.0;
  // Count and skip malformed lines instead of stopping at the first.
  bool skip_bad_lines = false;
};

// What a read produced, in file order.
struct CarmenLog {
  std::vector<Record> records;
  size_t skipped_lines = 0;
  std::vector<std::string> skipped_reasons;  // the first few, as FILE:LINE: reason
  size_t unstamped_odometry = 0;             // ODOM lines with zero stamps, ignored
};

// Reads the whole log; throws DatasetError("FILE:LINE: ...") on the first malformed line unless
// skip_bad_lines. FLASER/ROBOTLASER1 give a LaserRecord and the odometry pose of that scan
// (an OdometryRecord with the same stamp); ODOM lines give OdometryRecords, except those with zero
// stamps (counted in unstamped_odometry). Other lines are ignored.
CarmenLog ReadCarmen(const std::string& path, const CarmenOptions& options = {});

// Opens plain or gzip text line by line (gzip is detected by content).
class LineReader {
 public:
  explicit LineReader(const std::string& path);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;
  bool Next(std::string& line);
  size_t line_number() const { return line_number_; }
  // True if the last line read did not end in a newline (a truncated file).
  bool last_line_unterminated() const { return unterminated_; }

 private:
  void* file_ = nullptr;
  size_t line_number_ = 0;
  bool unterminated_ = false;
};

}  // namespace ddslam::datasets
