// The persistent landmark trie: lookups, growth, copies that share nodes and never see each other's
// changes, O(log4 N) nodes copied per update, in-place updates of a path a map holds alone.
#include "fastslam/landmark_map.hpp"

#include <gtest/gtest.h>

namespace ddslam::fastslam {
namespace {

LandmarkEstimate At(double x, double y) {
  LandmarkEstimate e;
  e.mean = {x, y};
  return e;
}

TEST(LandmarkMap, FindsWhatWasSetAndGrowsForLargerIds) {
  LandmarkMap map;
  EXPECT_EQ(map.Find(0), nullptr);
  map.Set(0, At(1, 2));
  map.Set(5, At(3, 4));
  map.Set(1000, At(5, 6));
  map.Set(5, At(7, 8));  // replaces
  EXPECT_EQ(map.size(), 3u);
  EXPECT_EQ(map.depth(), 5);  // 1000 < 4^5
  ASSERT_NE(map.Find(5), nullptr);
  EXPECT_DOUBLE_EQ(map.Find(5)->mean.x(), 7);
  EXPECT_DOUBLE_EQ(map.Find(0)->mean.y(), 2);
  EXPECT_DOUBLE_EQ(map.Find(1000)->mean.x(), 5);
  EXPECT_EQ(map.Find(6), nullptr);
  EXPECT_EQ(map.Find(4096), nullptr);
  std::vector<uint32_t> ids;
  map.ForEach([&](uint32_t id, const LandmarkEstimate&) { ids.push_back(id); });
  EXPECT_EQ(ids, (std::vector<uint32_t>{0, 5, 1000}));
}

TEST(LandmarkMap, CopiesShareEverythingButTheChangedPath) {
  LandmarkMap parent;
  for (uint32_t id = 0; id < 1024; ++id) parent.Set(id, At(id, 0));
  const size_t nodes = parent.NodeCount();
  EXPECT_EQ(nodes, 1365u);     // a full 4-ary trie of depth 5: 1024 + 256 + 64 + 16 + 4 + 1
  LandmarkMap child = parent;  // O(1): one shared root
  EXPECT_EQ(child.SharedNodesWith(parent), nodes);
  child.Set(517, At(-1, -1));
  EXPECT_DOUBLE_EQ(parent.Find(517)->mean.x(), 517);  // the parent never sees the child's change
  EXPECT_DOUBLE_EQ(child.Find(517)->mean.x(), -1);
  // Only the root-to-leaf path (depth + 1 nodes) was copied.
  EXPECT_EQ(child.SharedNodesWith(parent), nodes - static_cast<size_t>(parent.depth() + 1));
  // The copied path is now the child's alone: a second update changes it in place.
  const LandmarkEstimate* before = child.Find(517);
  child.Set(517, At(-2, -2));
  EXPECT_EQ(child.Find(517), before);
  EXPECT_DOUBLE_EQ(child.Find(517)->mean.x(), -2);
  EXPECT_EQ(child.SharedNodesWith(parent), nodes - static_cast<size_t>(parent.depth() + 1));
  EXPECT_DOUBLE_EQ(parent.Find(517)->mean.x(), 517);
}

TEST(LandmarkMap, AssignmentAndMovesKeepEveryMapIntact) {
  LandmarkMap a;
  for (uint32_t id = 0; id < 40; ++id) a.Set(id, At(id, 1));
  LandmarkMap b;
  b.Set(3, At(-3, 0));
  b = a;  // b's own node is freed, a's are shared
  b.Set(7, At(70, 0));
  LandmarkMap c(std::move(b));
  EXPECT_EQ(b.size(), 0u);  // NOLINT(bugprone-use-after-move): a moved-from map is empty and valid
  EXPECT_EQ(b.Find(7), nullptr);
  EXPECT_EQ(c.size(), 40u);
  LandmarkMap d;
  d = std::move(c);
  LandmarkMap& d_again = d;
  d = d_again;  // self-assignment keeps it
  EXPECT_DOUBLE_EQ(d.Find(7)->mean.x(), 70);
  EXPECT_DOUBLE_EQ(a.Find(7)->mean.x(), 7);
  EXPECT_DOUBLE_EQ(d.Find(39)->mean.x(), 39);
  EXPECT_EQ(d.size(), 40u);
}

TEST(LandmarkMap, EraseRemovesOneLandmarkAndLeavesCopiesUntouched) {
  LandmarkMap map;
  for (uint32_t id = 0; id < 40; ++id) map.Set(id, At(id, 0));
  const LandmarkMap copy = map;
  EXPECT_TRUE(map.Erase(17));
  EXPECT_FALSE(map.Erase(17));    // already gone
  EXPECT_FALSE(map.Erase(4000));  // beyond the trie
  EXPECT_EQ(map.size(), 39u);
  EXPECT_EQ(map.Find(17), nullptr);
  ASSERT_NE(map.Find(16), nullptr);
  EXPECT_DOUBLE_EQ(map.Find(16)->mean.x(), 16);
  ASSERT_NE(copy.Find(17), nullptr);  // the copy shared the path and still holds it
  EXPECT_EQ(copy.size(), 40u);
  EXPECT_GT(map.SharedNodesWith(copy), 0u);  // only the erased path was copied
  for (uint32_t id = 0; id < 40; ++id) map.Erase(id);
  EXPECT_EQ(map.size(), 0u);
  EXPECT_EQ(map.NodeCount(), 0u);  // empty subtrees are freed
  map.Set(3, At(1, 1));            // and the map is usable again
  EXPECT_EQ(map.size(), 1u);
}

TEST(LandmarkMap, ARangeVisitsExactlyItsIdsInOrder) {
  LandmarkMap map;
  for (uint32_t id : {1u, 5u, 64u, 65u, 255u, 256u, 1000u, 70000u}) map.Set(id, At(id, 0));
  std::vector<uint32_t> visited;
  map.ForEachInRange(5, 256, [&](uint32_t id, const LandmarkEstimate& e) {
    visited.push_back(id);
    EXPECT_DOUBLE_EQ(e.mean.x(), id);
  });
  EXPECT_EQ(visited, (std::vector<uint32_t>{5, 64, 65, 255, 256}));
  visited.clear();
  map.ForEachInRange(2, 4, [&](uint32_t id, const LandmarkEstimate&) { visited.push_back(id); });
  EXPECT_TRUE(visited.empty());
  map.ForEachInRange(0, UINT32_MAX, [&](uint32_t id, const LandmarkEstimate&) { visited.push_back(id); });
  EXPECT_EQ(visited.size(), map.size());
  // Blocks of 4^levels ids: the same as the range, found by walking down to the block.
  for (const auto& [first, levels] : std::vector<std::pair<uint32_t, int>>{
           {0, 1}, {0, 3}, {64, 3}, {192, 3}, {256, 4}, {65536, 8}, {1u << 20, 2}, {0, 12}}) {
    std::vector<uint32_t> by_block, by_range;
    map.ForEachInBlock(first, levels, [&](uint32_t id, const LandmarkEstimate&) { by_block.push_back(id); });
    map.ForEachInRange(first, first + (1u << (2 * levels)) - 1,
                       [&](uint32_t id, const LandmarkEstimate&) { by_range.push_back(id); });
    EXPECT_EQ(by_block, by_range) << first << " " << levels;
  }
}

}  // namespace
}  // namespace ddslam::fastslam
