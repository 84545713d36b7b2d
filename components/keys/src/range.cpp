// Numeric ranges of configuration keys and their text.
#include "keys/range.hpp"

#include <charconv>
#include <cmath>

namespace ddslam::keys {
namespace {

template <typename Float>
std::string Shortest(Float value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (std::isnan(value)) return "nan";
  if (value == std::floor(value) && std::fabs(value) < 1e15) return std::to_string(static_cast<long long>(value));
  char text[64];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

}  // namespace

std::string FormatNumber(double value) { return Shortest(value); }
std::string FormatNumber(float value) { return Shortest(value); }

bool Range::Contains(double v) const {
  if (std::isnan(v)) return false;
  const bool above = min_open ? v > min : v >= min;
  const bool below = max_open ? v < max : v <= max;
  return above && below;
}

bool Range::bounded() const { return std::isfinite(min) || std::isfinite(max); }

std::string Range::Text() const {
  const bool low = std::isfinite(min), high = std::isfinite(max);
  if (low && high) {
    return std::string(min_open ? "(" : "[") + FormatNumber(min) + ", " + FormatNumber(max) + (max_open ? ")" : "]");
  }
  if (low) return std::string(min_open ? "> " : ">= ") + FormatNumber(min);
  if (high) return std::string(max_open ? "< " : "<= ") + FormatNumber(max);
  return "any";
}

}  // namespace ddslam::keys
