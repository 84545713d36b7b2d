#pragma once
// Process-wide logging: one line per message on stderr, "[time] [component] [level] text".
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace ddslam {

enum class LogLevel { kDebug, kInfo, kWarn, kError };

void SetLogComponent(std::string name);
void SetLogLevel(LogLevel level);
LogLevel CurrentLogLevel();
std::optional<LogLevel> ParseLogLevel(std::string_view text);
std::string_view ToString(LogLevel level);

void LogLine(LogLevel level, std::string_view text);

template <typename... Args>
void Log(LogLevel level, const Args&... args) {
  if (level < CurrentLogLevel()) return;
  std::ostringstream text;
  (text << ... << args);
  LogLine(level, text.str());
}

template <typename... Args>
void LogDebug(const Args&... args) {
  Log(LogLevel::kDebug, args...);
}
template <typename... Args>
void LogInfo(const Args&... args) {
  Log(LogLevel::kInfo, args...);
}
template <typename... Args>
void LogWarn(const Args&... args) {
  Log(LogLevel::kWarn, args...);
}
template <typename... Args>
void LogError(const Args&... args) {
  Log(LogLevel::kError, args...);
}

// Lets one message through per period and counts the ones it held back, for warnings about
// repeated bad input (a 40 Hz stream of broken scans must not flood the log).
class RateLimitedLog {
 public:
  explicit RateLimitedLog(std::chrono::steady_clock::duration period = std::chrono::seconds(5)) : period_(period) {}

  template <typename... Args>
  void Warn(const Args&... args) {
    Emit(LogLevel::kWarn, args...);
  }
  template <typename... Args>
  void Info(const Args&... args) {
    Emit(LogLevel::kInfo, args...);
  }

 private:
  template <typename... Args>
  void Emit(LogLevel level, const Args&... args) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (emitted_ && now - last_ < period_) {
      ++suppressed_;
      return;
    }
    if (suppressed_ > 0) {
      Log(level, args..., " (", suppressed_, " similar messages suppressed)");
    } else {
      Log(level, args...);
    }
    suppressed_ = 0;
    last_ = now;
    emitted_ = true;
  }

  std::mutex mutex_;
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point last_{};
  bool emitted_ = false;
  uint64_t suppressed_ = 0;
};

}  // namespace ddslam
