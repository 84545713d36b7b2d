#pragma once
// The landmarks of one particle: a persistent binary trie keyed by landmark id (the balanced tree of
// Montemerlo's FastSLAM). Nodes are immutable and shared: copying a map is O(1) (one pointer), and
// Set copies only the path to the changed leaf, O(log N) nodes for ids below N. After resampling,
// particles that descend from one parent share every landmark neither has changed since.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>

namespace ddslam::fastslam {

// One landmark's EKF: 2D mean (world frame, m) and its covariance.
struct LandmarkEstimate {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  uint32_t observations = 0;
};

class LandmarkMap {
 public:
  // The landmark with `id`, or nullptr.
  const LandmarkEstimate* Find(uint32_t id) const;
  // Inserts or replaces; other maps sharing nodes with this one are unaffected.
  void Set(uint32_t id, const LandmarkEstimate& estimate);
  size_t size() const { return size_; }
  // Visits every landmark in increasing id order.
  void ForEach(const std::function<void(uint32_t, const LandmarkEstimate&)>& visit) const;
  // Trie levels (ceil(log2(largest id + 1))); for tests and the benchmark.
  int depth() const { return depth_; }
  // Nodes reachable from this map's root that are also reachable from `other`'s (sharing, for tests).
  size_t SharedNodesWith(const LandmarkMap& other) const;
  size_t NodeCount() const;

 private:
  struct Node;
  using NodePtr = std::shared_ptr<const Node>;
  struct Node {
    NodePtr child[2];
    std::shared_ptr<const LandmarkEstimate> leaf;  // set at depth 0 only
  };
  static NodePtr SetIn(const NodePtr& node, int level, uint32_t id, const LandmarkEstimate& estimate, bool& added);

  NodePtr root_;
  int depth_ = 0;  // ids < 2^depth_ fit
  size_t size_ = 0;
};

}  // namespace ddslam::fastslam
