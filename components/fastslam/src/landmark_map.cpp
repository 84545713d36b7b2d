// Persistent landmark trie (see landmark_map.hpp). Level k of the trie branches on id bits
// 2(k - 1) and 2(k - 1) + 1, from the most significant used pair down; leaves sit at level 0.
#include "fastslam/landmark_map.hpp"

#include <unordered_set>
#include <utility>

namespace ddslam::fastslam {

// What inner nodes and leaves share: how many parents (or maps) hold the node.
struct LandmarkMap::Node {
  uint32_t refs = 1;
  bool is_leaf = false;
};

struct LandmarkMap::Inner : Node {
  Node* child[kFanout] = {};
};

struct LandmarkMap::Leaf : Node {
  explicit Leaf(const LandmarkEstimate& e) : estimate(e) { is_leaf = true; }
  LandmarkEstimate estimate;
};

namespace {

unsigned Digit(uint32_t id, int level) {
  return (id >> (LandmarkMap::kBitsPerLevel * (level - 1))) & (LandmarkMap::kFanout - 1);
}

bool Fits(uint32_t id, int depth) {
  return depth * LandmarkMap::kBitsPerLevel >= 32 || (id >> (LandmarkMap::kBitsPerLevel * depth)) == 0;
}

}  // namespace

void LandmarkMap::Retain(Node* node) {
  if (node != nullptr) ++node->refs;
}

void LandmarkMap::Release(Node* node) {
  if (node == nullptr || --node->refs > 0) return;
  if (node->is_leaf) {
    delete static_cast<Leaf*>(node);
    return;
  }
  auto* inner = static_cast<Inner*>(node);
  for (Node* c : inner->child) Release(c);
  delete inner;
}

LandmarkMap::LandmarkMap(const LandmarkMap& other) : root_(other.root_), depth_(other.depth_), size_(other.size_) {
  Retain(root_);
}

LandmarkMap::LandmarkMap(LandmarkMap&& other) noexcept
    : root_(std::exchange(other.root_, nullptr)),
      depth_(std::exchange(other.depth_, 0)),
      size_(std::exchange(other.size_, 0)) {}

LandmarkMap& LandmarkMap::operator=(const LandmarkMap& other) {
  if (this != &other) {
    Retain(other.root_);
    Release(root_);
    root_ = other.root_;
    depth_ = other.depth_;
    size_ = other.size_;
  }
  return *this;
}

LandmarkMap& LandmarkMap::operator=(LandmarkMap&& other) noexcept {
  if (this != &other) {
    Release(root_);
    root_ = std::exchange(other.root_, nullptr);
    depth_ = std::exchange(other.depth_, 0);
    size_ = std::exchange(other.size_, 0);
  }
  return *this;
}

LandmarkMap::~LandmarkMap() { Release(root_); }

const LandmarkEstimate* LandmarkMap::Find(uint32_t id) const {
  if (!Fits(id, depth_)) return nullptr;
  const Node* node = root_;
  for (int level = depth_; node != nullptr && level > 0; --level) {
    node = static_cast<const Inner*>(node)->child[Digit(id, level)];
  }
  return node != nullptr ? &static_cast<const Leaf*>(node)->estimate : nullptr;
}

void LandmarkMap::SetIn(Node*& slot, int level, uint32_t id, const LandmarkEstimate& estimate, bool& added) {
  if (level == 0) {
    if (slot != nullptr && slot->refs == 1) {
      static_cast<Leaf*>(slot)->estimate = estimate;  // this map's alone: in place
      return;
    }
    added = slot == nullptr;
    Release(slot);
    slot = new Leaf(estimate);
    return;
  }
  Inner* inner = slot == nullptr ? new Inner() : Own(slot);
  slot = inner;
  SetIn(inner->child[Digit(id, level)], level - 1, id, estimate, added);
}

LandmarkMap::Inner* LandmarkMap::Own(Node*& slot) {
  if (slot->refs == 1) return static_cast<Inner*>(slot);  // every node above is this map's alone too
  auto* inner = new Inner(*static_cast<Inner*>(slot));    // shared: copy, holding the same children
  inner->refs = 1;
  for (Node* c : inner->child) Retain(c);
  Release(slot);
  slot = inner;
  return inner;
}

bool LandmarkMap::EraseIn(Node*& slot, int level, uint32_t id) {
  if (slot == nullptr) return false;
  if (level == 0) {
    Release(slot);
    slot = nullptr;
    return true;
  }
  // Look before copying: a miss changes nothing.
  const Node* child = static_cast<const Inner*>(slot)->child[Digit(id, level)];
  if (child == nullptr) return false;
  Inner* inner = Own(slot);
  const bool erased = EraseIn(inner->child[Digit(id, level)], level - 1, id);
  bool empty = true;
  for (const Node* c : inner->child) empty = empty && c == nullptr;
  if (empty) {
    Release(slot);
    slot = nullptr;
  }
  return erased;
}

bool LandmarkMap::Erase(uint32_t id) {
  if (!Fits(id, depth_) || Find(id) == nullptr) return false;
  EraseIn(root_, depth_, id);
  --size_;
  return true;
}

const LandmarkEstimate& LandmarkMap::EstimateOf(const Node* leaf) { return static_cast<const Leaf*>(leaf)->estimate; }

const LandmarkMap::Node* LandmarkMap::ChildOf(const Node* inner, unsigned digit) {
  return static_cast<const Inner*>(inner)->child[digit];
}

void LandmarkMap::Set(uint32_t id, const LandmarkEstimate& estimate) {
  // Grow by new root levels until the id fits; the old root becomes the first child.
  while (!Fits(id, depth_)) {
    if (root_ != nullptr) {
      auto* grown = new Inner();
      grown->child[0] = root_;
      root_ = grown;
    }
    ++depth_;
  }
  bool added = false;
  SetIn(root_, depth_, id, estimate, added);
  if (added) ++size_;
}

void LandmarkMap::ForEach(const std::function<void(uint32_t, const LandmarkEstimate&)>& visit) const {
  const std::function<void(const Node*, int, uint32_t)> walk = [&](const Node* node, int level, uint32_t prefix) {
    if (node == nullptr) return;
    if (level == 0) {
      visit(prefix, static_cast<const Leaf*>(node)->estimate);
      return;
    }
    for (unsigned d = 0; d < kFanout; ++d) {
      walk(static_cast<const Inner*>(node)->child[d], level - 1, (prefix << kBitsPerLevel) | d);
    }
  };
  walk(root_, depth_, 0);
}

size_t LandmarkMap::NodeCount() const {
  std::unordered_set<const void*> nodes;
  const std::function<void(const Node*)> walk = [&](const Node* n) {
    if (n == nullptr || !nodes.insert(n).second || n->is_leaf) return;
    for (const Node* c : static_cast<const Inner*>(n)->child) walk(c);
  };
  walk(root_);
  return nodes.size();
}

size_t LandmarkMap::SharedNodesWith(const LandmarkMap& other) const {
  std::unordered_set<const void*> mine, theirs;
  const std::function<void(const Node*, std::unordered_set<const void*>&)> walk =
      [&](const Node* n, std::unordered_set<const void*>& out) {
        if (n == nullptr || !out.insert(n).second || n->is_leaf) return;
        for (const Node* c : static_cast<const Inner*>(n)->child) walk(c, out);
      };
  walk(root_, mine);
  walk(other.root_, theirs);
  size_t shared = 0;
  for (const void* n : mine) shared += theirs.count(n);
  return shared;
}

}  // namespace ddslam::fastslam
