// The log sink: formats a whole line first and writes it with one call, so lines of concurrent
// threads never interleave.
#include "common/log.hpp"

#include <unistd.h>

#include <atomic>
#include <ctime>

namespace ddslam {
namespace {

std::mutex g_mutex;
std::string g_component = "ddslam";
std::atomic<LogLevel> g_level{LogLevel::kInfo};

}  // namespace

void SetLogComponent(std::string name) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_component = std::move(name);
}

void SetLogLevel(LogLevel level) { g_level.store(level); }

LogLevel CurrentLogLevel() { return g_level.load(); }

std::optional<LogLevel> ParseLogLevel(std::string_view text) {
  if (text == "debug") return LogLevel::kDebug;
  if (text == "info") return LogLevel::kInfo;
  if (text == "warn") return LogLevel::kWarn;
  if (text == "error") return LogLevel::kError;
  return std::nullopt;
}

std::string_view ToString(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "debug";
    case LogLevel::kInfo: return "info";
    case LogLevel::kWarn: return "warn";
    case LogLevel::kError: return "error";
  }
  return "?";
}

void LogLine(LogLevel level, std::string_view text) {
  if (level < g_level.load()) return;
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%H:%M:%S", &utc);
  std::string line;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    line.reserve(text.size() + g_component.size() + 32);
    line += '[';
    line += stamp;
    line += '.';
    line += std::to_string(1000 + millis).substr(1);
    line += "] [";
    line += g_component;
    line += "] [";
    line += ToString(level);
    line += "] ";
    line += text;
    line += '\n';
    // write(2) of one buffer: atomic with respect to other lines for the sizes logged here.
    const ssize_t written = ::write(STDERR_FILENO, line.data(), line.size());
    (void)written;
  }
}

}  // namespace ddslam
