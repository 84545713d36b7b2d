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

namespace {

double SquaredDistance(const grid::Point2& a, const grid::Point2& b) {
  return (a.x_m - b.x_m) * (a.x_m - b.x_m) + (a.y_m - b.y_m) * (a.y_m - b.y_m);
}

// The residuals of paired points after `r.alignment`: SSE, RMSE and the largest.
void Score(const std::vector<grid::Point2>& from, const std::vector<grid::Point2>& to, LandmarkResult& r) {
  r.sse_m2 = r.max_m = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    const double d2 = SquaredDistance(grid::Transform(r.alignment, from[i]), to[i]);
    r.sse_m2 += d2;
    r.max_m = std::max(r.max_m, std::sqrt(d2));
  }
  r.rmse_m = std::sqrt(r.sse_m2 / static_cast<double>(from.size()));
}

// Index of the point of `points` nearest to `p`.
size_t Nearest(const std::vector<grid::Point2>& points, const grid::Point2& p) {
  size_t best = 0;
  for (size_t i = 1; i < points.size(); ++i) {
    if (SquaredDistance(points[i], p) < SquaredDistance(points[best], p)) best = i;
  }
  return best;
}

}  // namespace

LandmarkResult EvaluateLandmarksByPosition(const LandmarkPositions& estimate, const LandmarkPositions& reference,
                                           const grid::Pose2& initial, double max_distance_m) {
  std::vector<grid::Point2> mine, theirs;
  for (const auto& [id, p] : estimate) mine.push_back(p);
  for (const auto& [id, p] : reference) theirs.push_back(p);
  if (mine.size() < 2 || theirs.size() < 2) throw std::invalid_argument("landmarks: fewer than two in a map");
  LandmarkResult r;
  r.by_position = true;
  r.alignment = initial;
  std::vector<std::pair<size_t, size_t>> pairs, previous;
  std::vector<grid::Point2> from, to;
  for (int round = 0; round < 20; ++round) {
    std::vector<grid::Point2> moved;
    for (const auto& p : mine) moved.push_back(grid::Transform(r.alignment, p));
    pairs.clear();
    for (size_t i = 0; i < moved.size(); ++i) {
      const size_t j = Nearest(theirs, moved[i]);
      if (Nearest(moved, theirs[j]) == i && SquaredDistance(moved[i], theirs[j]) <= max_distance_m * max_distance_m)
        pairs.emplace_back(i, j);
    }
    if (pairs.size() < 2) throw std::invalid_argument("landmarks: fewer than two pair by position");
    const bool settled = pairs == previous;
    previous = pairs;
    from.clear();
    to.clear();
    for (const auto& [i, j] : pairs) {
      from.push_back(mine[i]);
      to.push_back(theirs[j]);
    }
    r.alignment = AlignPoints(from, to);
    if (settled) break;
  }
  r.matched = pairs.size();
  r.only_estimate = mine.size() - r.matched;
  r.only_reference = theirs.size() - r.matched;
  Score(from, to, r);
  return r;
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
  Score(from, to, r);
  return r;
}

}  // namespace ddslam::eval
