#pragma once
// The wall clock live deadlines run on: monotonic seconds (steady_clock), never a data stamp.
#include <chrono>

namespace ddslam {

inline double MonotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace ddslam
