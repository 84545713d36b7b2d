#pragma once
// A global-capable scan matcher for loop closure and relocalisation (Olson's multi-resolution
// correlative scan matching, as Cartographer's fast correlative matcher does it): every pose of a
// window in x, y and yaw is scored, exactly, by branch and bound over a precomputed pyramid of
// max-pooled maps instead of one by one.
//   level 0:  the map's match values, one per cell;
//   level d:  L_d(x, y) = max of L_0 over the 2^d x 2^d cells from (x, y) up,
// so a candidate offset (ox, oy) at depth d bounds from above the score of every offset in
// [ox, ox + 2^d) x [oy, oy + 2^d): the search scores the coarsest candidates, expands the best first
// and cuts every branch whose bound is below the best full-resolution score found so far. The
// angular step is the one that moves the farthest end point by one cell,
//   dyaw = acos(1 - r^2 / (2 d_max^2)).
// A score is the mean match value of the cells the end points fall in (no interpolation).
#include <cstdint>
#include <optional>
#include <vector>

#include "grid/occupancy_grid.hpp"
#include "tinyslam/scan.hpp"

namespace ddslam::tinyslam {

// The pyramid of max-pooled maps over one grid (copied: the grid may change afterwards). Memory:
// depth x cells x 4 bytes (a 20 m submap at 0.05 m and depth 7: 4.5 MB).
class MaxPooledPyramid {
 public:
  MaxPooledPyramid(const grid::OccupancyGrid& grid, int depth);
  // From match values stored as bytes (value = byte / 255), row-major from cell (0, 0) at `origin`.
  MaxPooledPyramid(double resolution_m, grid::Point2 origin, int width, int height,
                   const std::vector<uint8_t>& match_values, int depth);

  int depth() const { return static_cast<int>(levels_.size()); }
  double resolution_m() const { return resolution_m_; }
  // L_level at cell (x, y); 0 where the whole block lies outside the grid (a block starting left of
  // or below the grid still holds the cells it reaches: the levels are padded on that side).
  float Value(int level, int x, int y) const {
    if (x < -pad_ || y < -pad_ || x >= width_ || y >= height_) return 0.0f;
    return levels_[static_cast<size_t>(level)]
                  [static_cast<size_t>(y + pad_) * static_cast<size_t>(width_ + pad_) + static_cast<size_t>(x + pad_)];
  }
  // The cell containing world point (x, y) (may lie outside).
  void CellOf(double x_m, double y_m, int& x, int& y) const;
  // Level 0 interpolated bilinearly between cell centres at world point (x, y).
  double InterpolatedValue(double x_m, double y_m) const;

 private:
  MaxPooledPyramid(double resolution_m, grid::Point2 origin, int width, int height, int depth);
  // Levels 1.. from level 0.
  void Pool();

  double resolution_m_;
  grid::Point2 origin_;
  int width_, height_;
  int pad_;  // 2^(depth-1) - 1 cells before x = 0 and y = 0
  std::vector<std::vector<float>> levels_;
};

// The search window around the centre pose.
struct CorrelativeWindow {
  double linear_m = 1.0;     // +- in x and y
  double angular_rad = 0.5;  // +- in yaw
};

// The best pose in the window and its score, in [0, 1].
struct CorrelativeMatch {
  grid::Pose2 pose;
  double score = 0;
  size_t candidates_scored = 0;  // how much work the bound saved (the window has far more)
};

// The best robot pose for `ends` (laser frame, the laser at `mount` on the robot) within `window` of
// `centre`, or nullopt when no pose scores at least `min_score`.
std::optional<CorrelativeMatch> MatchInWindow(const MaxPooledPyramid& pyramid, const std::vector<BeamEnd>& ends,
                                              const grid::Pose2& mount, const grid::Pose2& centre,
                                              const CorrelativeWindow& window, double min_score);

// The best `count` poses within `window` of `centre` scoring at least `min_score`, best first, no two
// within `separation` of each other in both position (x and y) and yaw: the peaks of the score, for
// hypotheses to be told apart by the scans that follow (an ambiguous scan fits several places).
// The bound of the search is the count-th score held, so it prunes less than MatchInWindow.
std::vector<CorrelativeMatch> BestMatchesInWindow(const MaxPooledPyramid& pyramid, const std::vector<BeamEnd>& ends,
                                                  const grid::Pose2& mount, const grid::Pose2& centre,
                                                  const CorrelativeWindow& window, double min_score, size_t count,
                                                  const CorrelativeWindow& separation);

// Sub-cell refinement of a match (the branch-and-bound result lies on the cell and angle grid):
// hill climbing on the bilinearly interpolated level-0 score, from steps of half a cell and half
// the angular step, halved `halvings` times. Returns the refined pose and its interpolated score.
CorrelativeMatch RefineMatch(const MaxPooledPyramid& pyramid, const std::vector<BeamEnd>& ends,
                             const grid::Pose2& mount, const grid::Pose2& start, double angular_step_rad,
                             int halvings = 4);

// The mean interpolated level-0 value at the end points, the robot at `pose`.
double InterpolatedScore(const MaxPooledPyramid& pyramid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                         const grid::Pose2& pose);

// The angular step of the search for `ends`: the yaw that moves the farthest end point by one cell.
double AngularStep(const MaxPooledPyramid& pyramid, const std::vector<BeamEnd>& ends, const grid::Pose2& mount);

// The same search scoring every pose of the window one by one (the reference for tests).
std::optional<CorrelativeMatch> MatchInWindowExhaustively(const MaxPooledPyramid& pyramid,
                                                          const std::vector<BeamEnd>& ends, const grid::Pose2& mount,
                                                          const grid::Pose2& centre, const CorrelativeWindow& window,
                                                          double min_score);

}  // namespace ddslam::tinyslam
