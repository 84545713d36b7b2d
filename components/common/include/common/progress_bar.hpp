#pragma once
// The one progress line of the CLI verbs: "[#########---------]  45%  <text>" on stderr, rewritten in
// place at most 10 times a second, only when stderr is a terminal.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace ddslam {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO) != 0) {}
  ~ProgressBar() { Finish(); }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // `fraction` of the work done (clamped to 0..1), and what to say after the bar.
  void Update(double fraction, const std::string& text) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    drawn_ = true;
    constexpr int kWidth = 30;
    const double f = std::clamp(fraction, 0.0, 1.0);
    std::string bar(static_cast<size_t>(f * kWidth), '#');
    bar.resize(kWidth, '-');
    std::fprintf(stderr, "\r[%s] %3.0f%%  %s ", bar.c_str(), 100 * f, text.c_str());
    std::fflush(stderr);
  }
  // Ends the line (once) so that what follows starts on a line of its own.
  void Finish() {
    if (enabled_ && drawn_) std::fprintf(stderr, "\n");
    drawn_ = false;
  }
  // Seconds since the bar was made.
  double elapsed_s() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace ddslam
