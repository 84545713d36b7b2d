// Landmark map I/O and accuracy (see landmarks.hpp).
#include "eval/landmarks.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "eval/alignment.hpp"

namespace ddslam::eval {

LandmarkPositions ReadLandmarks(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the landmark file");
  LandmarkPositions out;
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    if (number == 1 && line.find_first_of("0123456789-") != first) continue;  // a CSV header
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double id = 0, x = 0, y = 0;
    if (!(fields >> id >> x >> y) || !std::isfinite(x) || !std::isfinite(y) || id != std::floor(id)) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected 'id x y ...' with an integer id");
    }
    if (std::abs(id) > std::numeric_limits<int>::max()) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": landmark id out of range (at most " +
                               std::to_string(std::numeric_limits<int>::max()) + " in magnitude)");
    }
    if (!out.emplace(static_cast<int>(id), grid::Point2{x, y}).second) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": landmark " +
                               std::to_string(static_cast<int>(id)) + " appears twice");
    }
  }
  return out;
}

void WriteLandmarksCsv(const std::string& path, const LandmarkPositions& landmarks) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the landmark file");
  out << "id,x_m,y_m\n" << std::setprecision(6) << std::fixed;
  for (const auto& [id, p] : landmarks) out << id << ',' << p.x_m << ',' << p.y_m << '\n';
}

LandmarkResult EvaluateLandmarks(const LandmarkPositions& estimate, const LandmarkPositions& reference) {
  LandmarkResult r;
  std::vector<grid::Point2> from, to;
  for (const auto& [id, p] : estimate) {
    const auto ref = reference.find(id);
    if (ref == reference.end()) {
      ++r.only_estimate;
      continue;
    }
    from.push_back(p);
    to.push_back(ref->second);
  }
  r.matched = from.size();
  r.only_reference = reference.size() - r.matched;
  if (r.matched < 2) throw std::invalid_argument("landmarks: fewer than two ids are in both maps");
  r.alignment = AlignPoints(from, to);
  for (size_t i = 0; i < from.size(); ++i) {
    const grid::Point2 moved = grid::Transform(r.alignment, from[i]);
    const double d2 =
        (moved.x_m - to[i].x_m) * (moved.x_m - to[i].x_m) + (moved.y_m - to[i].y_m) * (moved.y_m - to[i].y_m);
    r.sse_m2 += d2;
    r.max_m = std::max(r.max_m, std::sqrt(d2));
  }
  r.rmse_m = std::sqrt(r.sse_m2 / static_cast<double>(r.matched));
  return r;
}

}  // namespace ddslam::eval
