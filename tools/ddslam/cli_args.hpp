#pragma once
// A verb's command line: its own flags are taken out by name; what remains is positional
// arguments and, for verbs that talk DDS, the usual --config/--set layers for RunComponent.
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "grid/geometry.hpp"

namespace ddslam::cli {

class CliArgs {
 public:
  // argv[0] is the verb's name (kept in Rest()).
  CliArgs(int argc, char** argv) : args_(argv, argv + argc), used_(args_.size(), false) {}

  // Consumes `--name`; true if it was there.
  bool Flag(const std::string& name) {
    for (size_t i = 1; i < args_.size(); ++i) {
      if (!used_[i] && args_[i] == name) return used_[i] = true;
    }
    return false;
  }
  // Consumes `--name VALUE`; throws std::invalid_argument if the value is missing.
  std::optional<std::string> Value(const std::string& name) {
    for (size_t i = 1; i < args_.size(); ++i) {
      if (used_[i] || args_[i] != name) continue;
      if (i + 1 >= args_.size()) throw std::invalid_argument(name + " needs a value");
      used_[i] = used_[i + 1] = true;
      return std::string(args_[i + 1]);
    }
    return std::nullopt;
  }
  // `--name X` as a finite number.
  double Number(const std::string& name, double fallback) {
    const auto v = Value(name);
    return v ? ParseNumber(name, *v) : fallback;
  }
  // `text` as a finite number; throws std::invalid_argument naming `name` otherwise.
  static double ParseNumber(const std::string& name, const std::string& text) {
    size_t end = 0;
    double x = 0;
    try {
      x = std::stod(text, &end);
    } catch (const std::exception&) {
      end = 0;
    }
    if (end != text.size() || text.empty() || !std::isfinite(x)) {
      throw std::invalid_argument(name + ": '" + text + "' is not a finite number");
    }
    return x;
  }
  // `--name X,Y,YAW` (metres, metres, radians) as a planar pose; nullopt when absent or equal to
  // `unset` (the launch graph's spelling of "not given").
  std::optional<grid::Pose2> Pose(const std::string& name, const std::string& unset = "") {
    const auto v = Value(name);
    if (!v || (!unset.empty() && *v == unset)) return std::nullopt;
    std::vector<double> xs;
    size_t start = 0;
    while (true) {
      const size_t comma = v->find(',', start);
      xs.push_back(ParseNumber(name, v->substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (xs.size() != 3) throw std::invalid_argument(name + ": '" + *v + "' is not X,Y,YAW (metres, metres, radians)");
    return grid::Pose2{xs[0], xs[1], xs[2]};
  }
  // `--name N` as a whole number in [min, max].
  int64_t Integer(const std::string& name, int64_t fallback, int64_t min, int64_t max) {
    const auto v = Value(name);
    if (!v) return fallback;
    size_t end = 0;
    long long x = 0;
    try {
      x = std::stoll(*v, &end);
    } catch (const std::exception&) {
      end = 0;
    }
    if (end != v->size() || v->empty()) throw std::invalid_argument(name + ": '" + *v + "' is not a whole number");
    if (x < min || x > max) {
      throw std::invalid_argument(name + ": " + *v + " is outside " + std::to_string(min) + ".." + std::to_string(max));
    }
    return x;
  }
  // What is left: positional arguments; throws on a leftover --flag when `strict`.
  std::vector<std::string> Positional(bool strict = true) const {
    std::vector<std::string> out;
    for (size_t i = 1; i < args_.size(); ++i) {
      if (used_[i]) continue;
      if (strict && std::string(args_[i]).rfind("--", 0) == 0) {
        throw std::invalid_argument("unknown option " + std::string(args_[i]));
      }
      out.push_back(args_[i]);
    }
    return out;
  }
  // argv[0] and everything not consumed, for RunComponent.
  std::vector<char*> Rest() const {
    std::vector<char*> out;
    for (size_t i = 0; i < args_.size(); ++i) {
      if (!used_[i]) out.push_back(args_[i]);
    }
    return out;
  }

 private:
  std::vector<char*> args_;
  std::vector<bool> used_;
};

}  // namespace ddslam::cli
