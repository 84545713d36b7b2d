// Degenerate log stamps and the synthetic clock (see synthetic_clock.hpp).
#include "datasets/synthetic_clock.hpp"

#include <algorithm>
#include <cstdio>

namespace ddslam::datasets {
namespace {

void SetStamp(Record& record, double stamp_s) {
  std::visit([stamp_s](auto& r) { r.stamp_s = stamp_s; }, record);
}

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g s", s);
  return text;
}

}  // namespace

std::optional<std::string> DegenerateStamps(const std::vector<Record>& records) {
  std::vector<double> stamps;
  for (const Record& r : records) {
    if (std::holds_alternative<LaserRecord>(r)) stamps.push_back(StampOf(r));
  }
  if (stamps.size() < 2) return std::nullopt;
  if (std::all_of(stamps.begin(), stamps.end(), [&](double s) { return s == stamps.front(); })) {
    return "all " + std::to_string(stamps.size()) + " scans are stamped " + Seconds(stamps.front());
  }
  std::vector<double> steps;
  size_t not_forward = 0;
  for (size_t i = 1; i < stamps.size(); ++i) {
    const double step = stamps[i] - stamps[i - 1];
    if (step < -1.0) {
      return "scan " + std::to_string(i + 1) + " is stamped " + Seconds(-step) + " before the one before it";
    }
    not_forward += step <= 0 ? 1 : 0;
    steps.push_back(step);
  }
  if (not_forward >= 3 && static_cast<double>(not_forward) > 0.05 * static_cast<double>(steps.size())) {
    return std::to_string(not_forward) + " of " + std::to_string(steps.size()) + " scan stamps do not move forward";
  }
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  const double median = steps[steps.size() / 2];
  if (median < 1e-4) return "the median time between scans is " + Seconds(median) + " (not a stamp in seconds)";
  return std::nullopt;
}

void ApplySyntheticClock(std::vector<Record>& records, double period_s) {
  size_t segment_start = 0;  // the first record after the previous scan
  size_t scans = 0;          // scans so far
  const auto restamp_segment = [&](size_t end, bool closed_by_scan) {
    // Records [segment_start, end) come after scan `scans - 1` (at scans * period). The record right
    // before the closing scan, when it had the scan's own stamp, is that scan's odometry (a FLASER
    // line, a CoreSLAM line) and takes the scan's new stamp; the others spread evenly in between.
    const bool paired = closed_by_scan && end > segment_start && StampOf(records[end - 1]) == StampOf(records[end]);
    const size_t spread_end = paired ? end - 1 : end;
    const size_t between = spread_end - segment_start;
    const double from_s = static_cast<double>(scans) * period_s;
    for (size_t i = segment_start; i < spread_end; ++i) {
      SetStamp(records[i],
               from_s + period_s * static_cast<double>(i - segment_start + 1) / static_cast<double>(between + 1));
    }
    if (paired) SetStamp(records[end - 1], from_s + period_s);
  };
  for (size_t i = 0; i < records.size(); ++i) {
    if (!std::holds_alternative<LaserRecord>(records[i])) continue;
    restamp_segment(i, true);
    SetStamp(records[i], static_cast<double>(scans + 1) * period_s);
    ++scans;
    segment_start = i + 1;
  }
  restamp_segment(records.size(), false);
}

}  // namespace ddslam::datasets
