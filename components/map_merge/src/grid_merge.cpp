// Grid maps aligned by whole-map correlative matching and merged (see grid_merge.hpp).
#include "map_merge/grid_merge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "grid/occupancy_grid.hpp"
#include "tinyslam/correlative_matcher.hpp"
#include "tinyslam/localization.hpp"

namespace ddslam::map_merge {
namespace {

constexpr int8_t kOccupied = 65;  // map_saver's occupied_thresh, in cell values
constexpr int kPyramidDepth = 7;
constexpr double kMaxMergedCells = 4e7;  // 316 m x 316 m at 0.05 m: more is refused, not allocated

void CheckMap(const grid::OccupancyMap& map, const char* which) {
  if (map.width <= 0 || map.height <= 0 ||
      map.data.size() != static_cast<size_t>(map.width) * static_cast<size_t>(map.height)) {
    throw std::invalid_argument(std::string(which) + " map has " + std::to_string(map.data.size()) + " cells, not " +
                                std::to_string(map.width) + " x " + std::to_string(map.height));
  }
  if (std::abs(map.origin.yaw_rad) > 1e-9) {
    throw std::invalid_argument(std::string(which) + " map's origin is rotated; only an unrotated origin is supported");
  }
  if (!(map.resolution_m > 0)) throw std::invalid_argument(std::string(which) + " map's resolution is not positive");
}

int8_t CellValue(const grid::OccupancyMap& map, int x, int y) {
  if (x < 0 || y < 0 || x >= map.width || y >= map.height) return -1;
  return map.data[static_cast<size_t>(y) * static_cast<size_t>(map.width) + static_cast<size_t>(x)];
}

// The cell of `map` holding world point p (may lie outside).
void CellOf(const grid::OccupancyMap& map, const grid::Point2& p, int& x, int& y) {
  x = static_cast<int>(std::floor((p.x_m - map.origin.x_m) / map.resolution_m));
  y = static_cast<int>(std::floor((p.y_m - map.origin.y_m) / map.resolution_m));
}

// Occupied 100, free 0, unknown -1: the reference's likelihood field is exp(-d^2 / 2 sigma^2).
grid::OccupancyMap Binarised(const grid::OccupancyMap& map) {
  grid::OccupancyMap out = map;
  for (int8_t& v : out.data) v = v < 0 ? int8_t{-1} : (v >= kOccupied ? int8_t{100} : int8_t{0});
  return out;
}

// The reference as the matcher scores it (G1): s = the likelihood field L on unknown cells and
// L - free_penalty (1 - L) on known ones, so a wall laid over known free space costs what a wall on
// a wall earns; stored as (s + free_penalty) / (1 + free_penalty) in [0, 1], which keeps the argmax.
struct Reference {
  grid::OccupancyMap cells;   // reduced
  grid::OccupancyGrid field;  // L, unknown 0
  tinyslam::MaxPooledPyramid scores;
  Reference(const grid::OccupancyMap& reduced, double blur_sigma_m, double penalty, int depth)
      : cells(reduced),
        field(tinyslam::MatchGridFromMap(Binarised(reduced), 0.0f, blur_sigma_m)),
        scores(ScoresOf(reduced, field, penalty, depth)) {}
  float Field(int x, int y) const { return field.MatchValue({x, y}); }

 private:
  static tinyslam::MaxPooledPyramid ScoresOf(const grid::OccupancyMap& reduced, const grid::OccupancyGrid& field,
                                             double penalty, int depth) {
    std::vector<uint8_t> bytes(reduced.data.size());
    for (int y = 0; y < reduced.height; ++y) {
      for (int x = 0; x < reduced.width; ++x) {
        const size_t i = static_cast<size_t>(y) * static_cast<size_t>(reduced.width) + static_cast<size_t>(x);
        const double l = field.MatchValue({x, y});
        const double s = reduced.data[i] < 0 ? l : l - penalty * (1 - l);
        bytes[i] = static_cast<uint8_t>(std::lround(255 * (s + penalty) / (1 + penalty)));
      }
    }
    return tinyslam::MaxPooledPyramid(reduced.resolution_m, {reduced.origin.x_m, reduced.origin.y_m}, reduced.width,
                                      reduced.height, bytes, depth);
  }
};

// The robot's reduced map as the search and the check see it: its wall points, centred on their
// centroid (the search turns them about it), every known cell (walls and free, evenly taken) and
// its own likelihood field (a free cell beside its own wall is no conflict).
struct RobotCells {
  std::vector<grid::BeamEnd> walls;  // centred
  grid::Point2 centroid;
  std::vector<grid::Point2> known;  // centred
  std::vector<bool> known_is_wall;
  std::vector<float> own_field;  // L of the robot's map at each known cell
  double known_cell_m2 = 0;      // the area each known cell taken stands for
};

constexpr size_t kMaxKnownCells = 40000;

RobotCells RobotCellsOf(const grid::OccupancyMap& map, double blur_sigma_m, size_t max_points) {
  const grid::OccupancyGrid field = tinyslam::MatchGridFromMap(Binarised(map), 0.0f, blur_sigma_m);
  std::vector<grid::Point2> walls, known;
  std::vector<bool> is_wall;
  std::vector<float> own;
  size_t known_cells = 0;
  for (int8_t v : map.data) known_cells += v >= 0 ? 1 : 0;
  const size_t known_stride = std::max<size_t>(1, (known_cells + kMaxKnownCells - 1) / kMaxKnownCells);
  size_t k = 0;
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const int8_t v = CellValue(map, x, y);
      if (v < 0) continue;
      const grid::Point2 p{map.origin.x_m + (x + 0.5) * map.resolution_m,
                           map.origin.y_m + (y + 0.5) * map.resolution_m};
      if (v >= kOccupied) walls.push_back(p);
      if (k++ % known_stride != 0) continue;
      known.push_back(p);
      is_wall.push_back(v >= kOccupied);
      own.push_back(field.MatchValue({x, y}));
    }
  }
  RobotCells out;
  if (walls.empty()) return out;
  const size_t stride = std::max<size_t>(1, (walls.size() + max_points - 1) / std::max<size_t>(1, max_points));
  std::vector<grid::Point2> taken;
  for (size_t i = 0; i < walls.size(); i += stride) taken.push_back(walls[i]);
  for (const grid::Point2& p : taken) {
    out.centroid.x_m += p.x_m / static_cast<double>(taken.size());
    out.centroid.y_m += p.y_m / static_cast<double>(taken.size());
  }
  for (const grid::Point2& p : taken) {
    const grid::Point2 c{p.x_m - out.centroid.x_m, p.y_m - out.centroid.y_m};
    out.walls.push_back({c, std::hypot(c.x_m, c.y_m), std::atan2(c.y_m, c.x_m)});
  }
  for (const grid::Point2& p : known) out.known.push_back({p.x_m - out.centroid.x_m, p.y_m - out.centroid.y_m});
  out.known_is_wall = std::move(is_wall);
  out.known_cell_m2 = map.resolution_m * map.resolution_m * static_cast<double>(known_stride);
  out.own_field = std::move(own);
  return out;
}

// A pose applied to many points: grid::Transform with its cosine and sine taken once (the same
// arithmetic, so the same results).
struct PointMapping {
  explicit PointMapping(const grid::Pose2& pose)
      : pose_(pose), cos_(std::cos(pose.yaw_rad)), sin_(std::sin(pose.yaw_rad)) {}
  grid::Point2 operator()(const grid::Point2& p) const {
    return {pose_.x_m + cos_ * p.x_m - sin_ * p.y_m, pose_.y_m + sin_ * p.x_m + cos_ * p.y_m};
  }

 private:
  grid::Pose2 pose_;
  double cos_, sin_;
};

// T' (of the centred points) <-> T (of the robot's map frame): T(p) = R (p - c) + t'.
grid::Pose2 FrameFromCentred(const grid::Pose2& centred, const grid::Point2& c) {
  const grid::Point2 rc = grid::Transform({0, 0, centred.yaw_rad}, c);
  return {centred.x_m - rc.x_m, centred.y_m - rc.y_m, centred.yaw_rad};
}
grid::Pose2 CentredFromFrame(const grid::Pose2& frame, const grid::Point2& c) {
  const grid::Point2 rc = grid::Transform({0, 0, frame.yaw_rad}, c);
  return {frame.x_m + rc.x_m, frame.y_m + rc.y_m, frame.yaw_rad};
}

std::string Metres2(double area_m2) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", area_m2);
  return text;
}

// G2's counts for the robot's known cells placed at `centred`, and its consistency score.
struct Check {
  grid::Pose2 centred;
  int overlap = 0, agree = 0, conflict = 0, wall_agree = 0;
  // G2's support, in cells: the walls that agree, a tenth of the free cells that do, less twice
  // what conflicts (free space agrees almost everywhere; walls tell places apart).
  double Support() const { return wall_agree + kFreeWeight * (agree - wall_agree) - kConflictWeight * conflict; }
  // Of the walls placed and the conflicts, the walls agreeing.
  double WallAgreement() const { return wall_agree / std::max(1.0, static_cast<double>(wall_agree + conflict)); }
  static constexpr double kFreeWeight = 0.1;
  static constexpr double kConflictWeight = 2.0;
};

Check CheckAt(const Reference& ref, const RobotCells& robot, const grid::Pose2& centred) {
  Check c{centred};
  const PointMapping place(centred);
  for (size_t i = 0; i < robot.known.size(); ++i) {
    int x = 0, y = 0;
    CellOf(ref.cells, place(robot.known[i]), x, y);
    const int8_t v = CellValue(ref.cells, x, y);
    if (v < 0) continue;
    ++c.overlap;
    const bool agrees = robot.known_is_wall[i] ? ref.Field(x, y) >= 0.5f : v < kOccupied || robot.own_field[i] >= 0.5f;
    ++(agrees ? c.agree : c.conflict);
    if (agrees && robot.known_is_wall[i]) ++c.wall_agree;
  }
  return c;
}

// G1's peaks are at least this far apart, in position or in yaw.
const tinyslam::CorrelativeWindow kPeakSeparation{1.0, 0.35};

// Two placements farther apart than kPeakSeparation: different places, not one found twice.
bool ApartFrom(const grid::Pose2& a, const grid::Pose2& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) > kPeakSeparation.linear_m ||
         std::abs(grid::WrapAngle(a.yaw_rad - b.yaw_rad)) > kPeakSeparation.angular_rad;
}

// G1 (peaks over the whole reference, or one in G4's window around `prior`, centred), each peak
// refined and checked (G2's counts); the best support first.
std::vector<Check> Search(const Reference& ref, const RobotCells& robot, const GridAlignmentOptions& o,
                          const std::optional<grid::Pose2>& prior) {
  const grid::Pose2 mount;
  grid::Pose2 centre;
  tinyslam::CorrelativeWindow window{o.refine_window_m, o.refine_window_rad};
  size_t count = 1;
  if (prior) {
    centre = *prior;
  } else {
    const double w = ref.cells.width * ref.cells.resolution_m, h = ref.cells.height * ref.cells.resolution_m;
    centre = {ref.cells.origin.x_m + w / 2, ref.cells.origin.y_m + h / 2, 0.0};
    window = {std::max(w, h) / 2 + ref.cells.resolution_m, M_PI};
    count = static_cast<size_t>(o.peaks);
  }
  const double step_rad = tinyslam::AngularStep(ref.scores, robot.walls, mount);
  std::vector<Check> checks;
  for (const tinyslam::CorrelativeMatch& peak :
       tinyslam::BestMatchesInWindow(ref.scores, robot.walls, mount, centre, window, 1e-6, count, kPeakSeparation)) {
    const auto refined = tinyslam::RefineMatch(ref.scores, robot.walls, mount, peak.pose, step_rad);
    checks.push_back(CheckAt(ref, robot, refined.pose));
  }
  std::sort(checks.begin(), checks.end(), [](const Check& a, const Check& b) { return a.Support() > b.Support(); });
  return checks;
}

// G2 on the best check; fills `a` from it.
bool Accept(const RobotCells& robot, const GridAlignmentOptions& o, const Check& best, GridAlignment& a) {
  a.overlap = best.overlap;
  a.agree = best.agree;
  a.conflict = best.conflict;
  a.support_m2 = best.Support() * robot.known_cell_m2;
  a.robot_in_merged = FrameFromCentred(best.centred, robot.centroid);
  const double overlap_m2 = best.overlap * robot.known_cell_m2;
  if (overlap_m2 < o.min_overlap_m2) {
    a.why_apart = "the maps overlap too little: " + Metres2(overlap_m2) + " m^2 of known cells (" +
                  Metres2(o.min_overlap_m2) + " needed)";
    return false;
  }
  if (best.WallAgreement() < o.min_agreement) {
    a.why_apart = "the best match disagrees: " + std::to_string(best.conflict) + " overlapping cells conflict, " +
                  std::to_string(best.wall_agree) + " walls agree";
    return false;
  }
  return true;
}

}  // namespace

grid::OccupancyMap ReduceMap(const grid::OccupancyMap& map, int factor) {
  if (factor <= 1) return map;
  grid::OccupancyMap out;
  out.resolution_m = map.resolution_m * factor;
  out.origin = map.origin;
  out.width = (map.width + factor - 1) / factor;
  out.height = (map.height + factor - 1) / factor;
  out.data.assign(static_cast<size_t>(out.width) * static_cast<size_t>(out.height), -1);
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      const int8_t v = CellValue(map, x, y);
      int8_t& coarse =
          out.data[static_cast<size_t>(y / factor) * static_cast<size_t>(out.width) + static_cast<size_t>(x / factor)];
      coarse = std::max(coarse, v);
    }
  }
  return out;
}

GridAlignment AlignGridMap(const grid::OccupancyMap& reference, const grid::OccupancyMap& robot,
                           const GridAlignmentOptions& o, const std::optional<grid::Pose2>& last) {
  CheckMap(reference, "the merged");
  CheckMap(robot, "the robot's");
  GridAlignment a;
  const int factor = std::max(1, static_cast<int>(std::lround(o.match_resolution_m / reference.resolution_m)));
  const Reference ref(ReduceMap(reference, factor), o.blur_sigma_m, o.free_penalty, kPyramidDepth);
  const int robot_factor = std::max(1, static_cast<int>(std::lround(o.match_resolution_m / robot.resolution_m)));
  const RobotCells cells = RobotCellsOf(ReduceMap(robot, robot_factor), o.blur_sigma_m, o.max_points);
  a.points = static_cast<int>(cells.walls.size());
  if (a.points < o.min_wall_points) {
    a.why_apart = "the robot's map has only " + std::to_string(a.points) + " wall cells at " +
                  std::to_string(o.match_resolution_m) + " m (" + std::to_string(o.min_wall_points) + " needed)";
    return a;
  }
  if (last) {
    // G4: near the last alignment; G1-G3 again when the match there no longer holds.
    const std::vector<Check> near = Search(ref, cells, o, CentredFromFrame(*last, cells.centroid));
    if (!near.empty() && Accept(cells, o, near.front(), a)) {
      a.aligned = true;
      return a;
    }
  }
  a.whole_map = true;
  const std::vector<Check> peaks = Search(ref, cells, o, std::nullopt);
  if (peaks.empty()) {
    a.why_apart = "no wall of the robot's map lands on a wall of the merged map";
    return a;
  }
  // G3's runner-up: the best peak that refined to another place (two peaks of the search may
  // refine to one).
  for (size_t k = 1; k < peaks.size(); ++k) {
    if (!ApartFrom(peaks[k].centred, peaks.front().centred)) continue;
    a.second_support_m2 = peaks[k].Support() * cells.known_cell_m2;
    break;
  }
  if (!Accept(cells, o, peaks.front(), a)) return a;
  if (a.second_support_m2 >= o.ambiguity_ratio * a.support_m2) {
    a.why_apart = "ambiguous: another place fits almost as well (support " + Metres2(a.second_support_m2) +
                  " m^2 against " + Metres2(a.support_m2) + " m^2)";
    return a;
  }
  a.aligned = true;
  a.why_apart.clear();
  return a;
}

grid::OccupancyMap MergeGrids(const std::vector<PlacedGrid>& grids, double resolution_m) {
  grid::OccupancyMap out;
  out.resolution_m = resolution_m;
  if (grids.empty()) return out;
  double min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
  for (const PlacedGrid& g : grids) {
    CheckMap(*g.map, "a robot's");
    const double w = g.map->width * g.map->resolution_m, h = g.map->height * g.map->resolution_m;
    for (const grid::Point2& corner :
         {grid::Point2{0, 0}, grid::Point2{w, 0}, grid::Point2{0, h}, grid::Point2{w, h}}) {
      const grid::Point2 p =
          grid::Transform(g.in_merged, {g.map->origin.x_m + corner.x_m, g.map->origin.y_m + corner.y_m});
      min_x = std::min(min_x, p.x_m), min_y = std::min(min_y, p.y_m);
      max_x = std::max(max_x, p.x_m), max_y = std::max(max_y, p.y_m);
    }
  }
  const double width = std::ceil((max_x - min_x) / resolution_m), height = std::ceil((max_y - min_y) / resolution_m);
  if (!(width * height <= kMaxMergedCells)) {
    throw std::invalid_argument("the merged grid would be " + std::to_string(width) + " x " + std::to_string(height) +
                                " cells of " + std::to_string(resolution_m) + " m, more than " +
                                std::to_string(static_cast<int64_t>(kMaxMergedCells)));
  }
  out.origin = {min_x, min_y, 0.0};
  out.width = std::max(1, static_cast<int>(width));
  out.height = std::max(1, static_cast<int>(height));
  out.data.assign(static_cast<size_t>(out.width) * static_cast<size_t>(out.height), -1);
  for (const PlacedGrid& g : grids) {
    const PointMapping into_map(grid::Between(g.in_merged, grid::Pose2{}));
    for (int y = 0; y < out.height; ++y) {
      for (int x = 0; x < out.width; ++x) {
        const grid::Point2 q{min_x + (x + 0.5) * resolution_m, min_y + (y + 0.5) * resolution_m};
        int mx = 0, my = 0;
        CellOf(*g.map, into_map(q), mx, my);
        const int8_t v = CellValue(*g.map, mx, my);
        int8_t& cell = out.data[static_cast<size_t>(y) * static_cast<size_t>(out.width) + static_cast<size_t>(x)];
        cell = std::max(cell, v);
      }
    }
  }
  return out;
}

}  // namespace ddslam::map_merge
