// Persistent landmark trie (see landmark_map.hpp). Level k of the trie branches on bit k - 1 of the
// id, from the most significant used bit down to bit 0; leaves sit at level 0.
#include "fastslam/landmark_map.hpp"

#include <unordered_set>
#include <vector>

namespace ddslam::fastslam {

const LandmarkEstimate* LandmarkMap::Find(uint32_t id) const {
  if (depth_ < 32 && (id >> depth_) != 0) return nullptr;
  const Node* node = root_.get();
  for (int level = depth_; node != nullptr && level > 0; --level) node = node->child[(id >> (level - 1)) & 1u].get();
  return node != nullptr ? node->leaf.get() : nullptr;
}

LandmarkMap::NodePtr LandmarkMap::SetIn(const NodePtr& node, int level, uint32_t id, const LandmarkEstimate& estimate,
                                        bool& added) {
  auto copy = node ? std::make_shared<Node>(*node) : std::make_shared<Node>();
  if (level == 0) {
    added = !copy->leaf;
    copy->leaf = std::make_shared<const LandmarkEstimate>(estimate);
    return copy;
  }
  const unsigned bit = (id >> (level - 1)) & 1u;
  copy->child[bit] = SetIn(copy->child[bit], level - 1, id, estimate, added);
  return copy;
}

void LandmarkMap::Set(uint32_t id, const LandmarkEstimate& estimate) {
  // Grow by new root levels until the id fits; the old root becomes the left (0-bit) child.
  while (depth_ < 32 && (id >> depth_) != 0) {
    if (root_) {
      auto grown = std::make_shared<Node>();
      grown->child[0] = root_;
      root_ = grown;
    }
    ++depth_;
  }
  bool added = false;
  root_ = SetIn(root_, depth_, id, estimate, added);
  if (added) ++size_;
}

void LandmarkMap::ForEach(const std::function<void(uint32_t, const LandmarkEstimate&)>& visit) const {
  const std::function<void(const Node*, int, uint32_t)> walk = [&](const Node* node, int level, uint32_t prefix) {
    if (node == nullptr) return;
    if (level == 0) {
      if (node->leaf) visit(prefix, *node->leaf);
      return;
    }
    walk(node->child[0].get(), level - 1, prefix << 1);
    walk(node->child[1].get(), level - 1, (prefix << 1) | 1u);
  };
  walk(root_.get(), depth_, 0);
}

namespace {

template <typename NodeT>
void Collect(const NodeT* node, std::unordered_set<const void*>& out) {
  if (node == nullptr || !out.insert(node).second) return;
  Collect(node->child[0].get(), out);
  Collect(node->child[1].get(), out);
}

}  // namespace

size_t LandmarkMap::NodeCount() const {
  std::unordered_set<const void*> nodes;
  Collect(root_.get(), nodes);
  return nodes.size();
}

size_t LandmarkMap::SharedNodesWith(const LandmarkMap& other) const {
  std::unordered_set<const void*> mine, theirs;
  Collect(root_.get(), mine);
  Collect(other.root_.get(), theirs);
  size_t shared = 0;
  for (const void* n : mine) shared += theirs.count(n);
  return shared;
}

}  // namespace ddslam::fastslam
