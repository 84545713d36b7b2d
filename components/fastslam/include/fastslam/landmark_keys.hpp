#pragma once
// The keys of landmarks the filter names itself (association: ml): the cell of the world the
// landmark was first seen in, in Morton (Z) order, then a slot in that cell. A cell's landmarks are
// one subtree of the LandmarkMap trie and nearby cells share their upper levels, so the map's trie
// is also a quadtree: the landmarks near a pose are a few range queries, O(log N) each.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "fastslam/landmark_map.hpp"

namespace ddslam::fastslam {

// One cell of the key grid (column, row), each in [0, 2^kAxisBits).
struct KeyCell {
  uint32_t column = 0, row = 0;
};

// Cells of `cell_m` a side, 2^11 of them along each axis centred on the map origin (cells beyond
// are clamped to the border: their landmarks are still found, among more candidates), 2^8 slots a
// cell. Keys stay below 2^30, so that they fit the int32 id of ddslam_msgs/Landmark.
class LandmarkKeys {
 public:
  static constexpr int kAxisBits = 11;
  static constexpr int kSlotBits = 8;

  explicit LandmarkKeys(double cell_m) : cell_m_(cell_m) {}

  KeyCell CellOf(const Eigen::Vector2d& point_m) const;
  // The keys of `cell`: First(cell) ... First(cell) + 2^kSlotBits - 1.
  static uint32_t First(const KeyCell& cell);
  // The cells a disc of `radius_m` around `centre_m` touches.
  std::vector<KeyCell> CellsNear(const Eigen::Vector2d& centre_m, double radius_m) const;
  // A free key in the cell of `point_m` in `map` (the lowest unused slot), or none when the cell is full.
  std::optional<uint32_t> FreeKey(const LandmarkMap& map, const Eigen::Vector2d& point_m) const;
  // Visits the landmarks of `map` whose key cell a disc of `radius_m` around `centre_m` touches.
  template <typename Visit>
  void ForEachNear(const LandmarkMap& map, const Eigen::Vector2d& centre_m, double radius_m, Visit&& visit) const {
    for (const KeyCell& cell : CellsNear(centre_m, radius_m)) map.ForEachInBlock(First(cell), kSlotBits / 2, visit);
  }
  double cell_m() const { return cell_m_; }

 private:
  double cell_m_;
};

}  // namespace ddslam::fastslam
