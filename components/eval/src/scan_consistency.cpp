// Map consistency without a reference (see scan_consistency.hpp).
#include "eval/scan_consistency.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace ddslam::eval {
namespace {

// A return placed in the map frame, and the scan it belongs to.
struct PlacedReturn {
  grid::Point2 point;
  uint32_t scan;
};

// The map frame cut into square cells of cap_m: a return's nearest neighbour within cap_m lies in its
// cell or one of the eight around it.
class ReturnHash {
 public:
  explicit ReturnHash(double cell_m) : cell_m_(cell_m) {}

  void Add(const PlacedReturn& r) { cells_[Key(CellOf(r.point.x_m), CellOf(r.point.y_m))].push_back(r); }

  // The distance from `p` to the nearest return of a scan `compared` accepts, or `cap_m` if none is nearer.
  template <typename Compared>
  double Nearest(const grid::Point2& p, double cap_m, const Compared& compared) const {
    double best2 = cap_m * cap_m;
    const int64_t cx = CellOf(p.x_m), cy = CellOf(p.y_m);
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(Key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const PlacedReturn& q : it->second) {
          const double ex = q.point.x_m - p.x_m, ey = q.point.y_m - p.y_m, d2 = ex * ex + ey * ey;
          if (d2 < best2 && compared(q.scan)) best2 = d2;
        }
      }
    }
    return std::sqrt(best2);
  }

 private:
  int64_t CellOf(double v) const { return static_cast<int64_t>(std::floor(v / cell_m_)); }
  static uint64_t Key(int64_t x, int64_t y) {
    return (static_cast<uint64_t>(x) << 32) ^ (static_cast<uint64_t>(y) & 0xffffffffu);
  }

  double cell_m_;
  std::unordered_map<uint64_t, std::vector<PlacedReturn>> cells_;
};

}  // namespace

ConsistencyResult EvaluateScanConsistency(const std::vector<PlacedScan>& scans, const ConsistencyOptions& options) {
  if (!(std::isfinite(options.near_m) && options.near_m > 0))
    throw std::invalid_argument("near_m must be finite and > 0");
  if (!(std::isfinite(options.cap_m) && options.cap_m > 0)) throw std::invalid_argument("cap_m must be finite and > 0");
  ReturnHash hash(options.cap_m);
  std::vector<std::vector<grid::Point2>> placed(scans.size());
  for (size_t k = 0; k < scans.size(); ++k) {
    placed[k].reserve(scans[k].returns_m.size());
    for (const grid::Point2& r : scans[k].returns_m) {
      const grid::Point2 p = grid::Transform(scans[k].pose, r);
      if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) continue;
      placed[k].push_back(p);
      hash.Add({p, static_cast<uint32_t>(k)});
    }
  }
  ConsistencyResult result;
  result.per_scan_m.assign(scans.size(), 0.0);
  double sum_m = 0;
  std::vector<char> near(scans.size(), 0);
  for (size_t k = 0; k < scans.size(); ++k) {
    if (placed[k].empty()) continue;
    bool any = false;
    for (size_t j = 0; j < scans.size(); ++j) {
      const double d = std::hypot(scans[j].pose.x_m - scans[k].pose.x_m, scans[j].pose.y_m - scans[k].pose.y_m);
      near[j] = j != k && d <= options.near_m;
      any = any || near[j];
    }
    if (!any) continue;
    double scan_sum_m = 0;
    for (const grid::Point2& p : placed[k])
      scan_sum_m += hash.Nearest(p, options.cap_m, [&](uint32_t scan) { return near[scan] != 0; });
    result.per_scan_m[k] = scan_sum_m / static_cast<double>(placed[k].size());
    sum_m += scan_sum_m;
    result.returns += placed[k].size();
    ++result.scans;
  }
  result.mean_m = result.returns > 0 ? sum_m / static_cast<double>(result.returns) : 0.0;
  return result;
}

}  // namespace ddslam::eval
