#pragma once
// Several robots' occupancy grids into one (no DDS): a robot's map frame is found in the merged
// frame by matching its map's walls against the merged map, over the whole map (every position and
// every heading), with the branch-and-bound correlative search that localization uses
// (tinyslam/correlative_matcher.hpp); the match is verified before it is believed and refined as
// the maps grow. Never uses ground truth or the robots' true start poses.
//
// Both maps are first reduced to match_resolution_m (a coarse cell is occupied when any of its fine
// cells is: walls survive). The robot's wall points p_i are the centres of its occupied cells
// (value >= 65), at most max_points of them, evenly taken. The reference is a likelihood field: each
// occupied cell spreads L = exp(-d^2 / (2 blur_sigma_m^2)), unknown cells 0; a point scores
// s = L on an unknown cell and L - free_penalty (1 - L) on a known one (a wall over free space costs).
//   (G1) search: the peaks of S(T) = (1/N) sum_i s(T p_i), T = (R(theta), t) over the whole
//        reference (t anywhere in it, theta in [-pi, pi)): the best `peaks`, at least 1 m or
//        0.35 rad apart, each refined below the cell and the angular step;
//   (G2) check: every known cell of the robot's map (walls and free, at most 40000 evenly taken)
//        placed by T on a known reference cell overlaps; a robot wall agrees when L >= 0.5 there
//        (within about one blur of a reference wall), a robot free cell when the reference cell is
//        not occupied or the robot's own map has a wall within a blur; the rest conflict.
//        The support A = (walls agreeing + 0.1 free cells agreeing - 2 conflicts) x the area of a
//        cell (free space agrees almost everywhere; walls tell places apart); the peak of the
//        largest A is taken, and
//        accepted when the overlap covers at least min_overlap_m2 and, of the robot's walls that
//        agree and all conflicts, the walls are at least min_agreement
//        (two maps that only touch along a wall overlap by a line, not an area);
//   (G3) uniqueness: the support A of the best peak that refined to another place (at least 1 m
//        or 0.35 rad from the best) below ambiguity_ratio * the best's (a symmetric room
//        or a corridor fits in several places: such a robot stays apart until its map tells the
//        places apart);
//   (G4) refinement: once aligned, each new map is matched within +-refine_window of the last
//        alignment (G1 there, one peak, then G2); when it fails G2, the whole map again.
// Merging (G5): every cell of the merged grid takes, from each aligned robot's map at that place
// (nearest cell), the largest known value: occupied wins over free, as m-explore's map_merge does,
// and a cell no robot knows stays -1.
#include <optional>
#include <string>
#include <vector>

#include "grid/geometry.hpp"
#include "grid/map_io.hpp"

namespace ddslam::map_merge {

struct GridAlignmentOptions {
  double match_resolution_m = 0.1;  // both maps reduced to this for the search
  double blur_sigma_m = 0.1;        // the reference's likelihood field
  double free_penalty = 1.0;        // G1: what a wall point on known free space costs
  size_t max_points = 1500;         // of the robot's wall cells, evenly taken
  int min_wall_points = 50;         // a robot map with fewer wall cells (reduced) is not matched yet
  int peaks = 32;                   // G1: the peaks checked by G2
  double min_overlap_m2 = 4.0;      // G2: the known area both maps share
  double min_agreement = 0.7;       // G2: walls agreeing / (walls agreeing + conflicts)
  double ambiguity_ratio = 0.8;     // G3: the runner-up's support below this * the best's
  double refine_window_m = 0.5;     // G4: +- in x and y around the last alignment
  double refine_window_rad = 0.2;   // G4: +- in yaw
};

// A robot map's place in the merged frame from its grid (G1-G4), or why it has none yet.
struct GridAlignment {
  bool aligned = false;
  grid::Pose2 robot_in_merged;               // merged frame -> the robot's map frame
  double support_m2 = 0;                     // G2's support A of the peak taken
  double second_support_m2 = 0;              // G3: the runner-up place's A (0: none)
  int points = 0;                            // the robot's wall points matched
  int overlap = 0, agree = 0, conflict = 0;  // G2's counts (known cells taken)
  bool whole_map = false;                    // G1 over the whole map (else G4's window)
  std::string why_apart;                     // when not aligned
};

// Aligns `robot` (its map frame's grid) onto `reference` (the merged frame's grid): G1-G3, or G4
// from `last` (the previous alignment) when given, falling back to G1-G3. Throws
// std::invalid_argument for a map that is not width x height or has a rotated origin.
GridAlignment AlignGridMap(const grid::OccupancyMap& reference, const grid::OccupancyMap& robot,
                           const GridAlignmentOptions& options, const std::optional<grid::Pose2>& last = std::nullopt);

// One robot's grid placed in the merged frame.
struct PlacedGrid {
  const grid::OccupancyMap* map = nullptr;
  grid::Pose2 in_merged;  // merged frame -> the map's frame
};

// The merged grid (G5) at `resolution_m`, covering every placed grid, its origin unrotated; an
// empty map (0 x 0) when `grids` is empty. Throws std::invalid_argument for a bad grid and for a
// merged grid of more than 4e7 cells (grids placed far apart, or of very different resolutions).
grid::OccupancyMap MergeGrids(const std::vector<PlacedGrid>& grids, double resolution_m);

// `map` reduced by an integer `factor` (G1's first step): a coarse cell takes the largest known
// value of its fine cells, -1 when none is known.
grid::OccupancyMap ReduceMap(const grid::OccupancyMap& map, int factor);

}  // namespace ddslam::map_merge
