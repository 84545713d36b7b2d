#pragma once
// The values a numeric configuration key may take, and the one way numbers are printed in its text.
#include <limits>
#include <string>

namespace ddslam::keys {

// An interval whose ends are closed, open or unbounded (infinite).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range Open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }
  static Range ClosedOpen(double lo, double hi) { return {lo, hi, false, true}; }
  static Range AtLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
  static Range Above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
  static Range AtMost(double hi) { return {-std::numeric_limits<double>::infinity(), hi, false, false}; }
  static Range Below(double hi) { return {-std::numeric_limits<double>::infinity(), hi, false, true}; }
  static Range Any() { return {}; }

  bool Contains(double v) const;
  bool bounded() const;
  // "[0.01, 1]", "(0, 1)", ">= 1", "> 0", "any" (also for NaN-free finite values only: "any").
  std::string Text() const;
};

// The shortest text that reads back as the same value: 0.1, 1e-06, 5000, 0.95 (for a float).
std::string FormatNumber(double value);
std::string FormatNumber(float value);

}  // namespace ddslam::keys
