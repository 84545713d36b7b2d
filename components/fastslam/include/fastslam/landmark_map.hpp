#pragma once
// The landmarks of one particle: a persistent 4-ary trie keyed by landmark id (the balanced tree of
// Montemerlo's FastSLAM, with two id bits a level). Nodes are shared between maps: copying a map
// is O(1) (one reference), and Set copies only the shared part of the path to the changed leaf,
// O(log4 N) nodes for ids below N; a path this map holds alone is changed in place, with no
// allocation. After resampling, particles that descend from one parent share every landmark
// neither has changed since.
// Reference counts are plain integers (one filter runs on one thread): maps that share nodes must
// stay on one thread.
#include <Eigen/Core>
#include <cstdint>
#include <functional>

namespace ddslam::fastslam {

// One landmark's EKF: 2D mean (world frame, m) and its covariance; with unknown association also
// the marker id its sightings carried most (a majority vote) and its existence counter.
struct LandmarkEstimate {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  uint32_t observations = 0;
  int32_t label = -1;        // association ml: the marker id of the vote (-1: none)
  uint32_t label_votes = 0;  // the Boyer-Moore majority vote's count for `label`
  float existence = 0;       // association ml: up when seen, down when expected and missed; below 0: removed
};

class LandmarkMap {
 public:
  static constexpr int kBitsPerLevel = 2;
  static constexpr int kFanout = 1 << kBitsPerLevel;

  LandmarkMap() = default;
  LandmarkMap(const LandmarkMap& other);
  LandmarkMap(LandmarkMap&& other) noexcept;
  LandmarkMap& operator=(const LandmarkMap& other);
  LandmarkMap& operator=(LandmarkMap&& other) noexcept;
  ~LandmarkMap();

  // The landmark with `id`, or nullptr (valid until this map changes).
  const LandmarkEstimate* Find(uint32_t id) const;
  // Inserts or replaces; other maps sharing nodes with this one are unaffected.
  void Set(uint32_t id, const LandmarkEstimate& estimate);
  // Removes `id` (false: it was not there); other maps sharing nodes with this one are unaffected.
  bool Erase(uint32_t id);
  // Visits the landmarks with first_id <= id <= last_id in increasing id order, O(depth + visited).
  template <typename Visit>
  void ForEachInRange(uint32_t first_id, uint32_t last_id, Visit&& visit) const {
    VisitRange(root_, depth_, 0, first_id, last_id, visit);
  }
  // Visits the ids first_id ... first_id + 4^levels - 1 (first_id a multiple of 4^levels: one
  // subtree), in order: a walk down to the subtree like Find, then the subtree; no sibling is looked at.
  template <typename Visit>
  void ForEachInBlock(uint32_t first_id, int levels, Visit&& visit) const {
    if (levels > depth_) {
      ForEachInRange(first_id, first_id + ((1u << (kBitsPerLevel * levels)) - 1), visit);
      return;
    }
    if (depth_ * kBitsPerLevel < 32 && (first_id >> (kBitsPerLevel * depth_)) != 0) return;  // beyond the trie
    const Node* node = root_;
    for (int level = depth_; node != nullptr && level > levels; --level)
      node = ChildOf(node, (first_id >> (kBitsPerLevel * (level - 1))) & (kFanout - 1));
    const uint64_t prefix = static_cast<uint64_t>(first_id) >> (kBitsPerLevel * levels);
    VisitRange(node, levels, prefix, 0, UINT32_MAX, visit);
  }
  size_t size() const { return size_; }
  // Visits every landmark in increasing id order.
  void ForEach(const std::function<void(uint32_t, const LandmarkEstimate&)>& visit) const;
  // Trie levels: ids below 4^depth fit; for tests and the benchmark.
  int depth() const { return depth_; }
  // Nodes reachable from this map's root that are also reachable from `other`'s (sharing, for tests).
  size_t SharedNodesWith(const LandmarkMap& other) const;
  size_t NodeCount() const;

 private:
  struct Node;
  struct Inner;
  struct Leaf;
  static void Retain(Node* node);
  static void Release(Node* node);
  // Points `slot` (which this map holds alone) at a version of its subtree with `estimate` at `id`.
  static void SetIn(Node*& slot, int level, uint32_t id, const LandmarkEstimate& estimate, bool& added);
  // Points `slot` (which this map holds alone) at its subtree without `id`; empty subtrees become null.
  static bool EraseIn(Node*& slot, int level, uint32_t id);
  // Makes `slot` this map's alone (copying a shared inner node, holding the same children).
  static Inner* Own(Node*& slot);
  static const LandmarkEstimate& EstimateOf(const Node* leaf);
  static const Node* ChildOf(const Node* inner, unsigned digit);
  template <typename Visit>
  static void VisitRange(const Node* node, int level, uint64_t prefix, uint32_t first_id, uint32_t last_id,
                         Visit& visit) {
    if (node == nullptr) return;
    // The ids this node covers: prefix * 4^level ... (prefix + 1) * 4^level - 1.
    const uint64_t low = prefix << (kBitsPerLevel * level), high = ((prefix + 1) << (kBitsPerLevel * level)) - 1;
    if (high < first_id || low > last_id) return;
    if (level == 0) {
      visit(static_cast<uint32_t>(prefix), EstimateOf(node));
      return;
    }
    for (unsigned d = 0; d < kFanout; ++d)
      VisitRange(ChildOf(node, d), level - 1, (prefix << kBitsPerLevel) | d, first_id, last_id, visit);
  }

  Node* root_ = nullptr;
  int depth_ = 0;
  size_t size_ = 0;
};

}  // namespace ddslam::fastslam
