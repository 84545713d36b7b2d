// Landmark keys by cell: a cell's keys are one contiguous range, free slots are found, the cells
// near a point hold every landmark near it, and far-away points are clamped to the border cells.
#include "fastslam/landmark_keys.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ddslam::fastslam {
namespace {

LandmarkEstimate At(const Eigen::Vector2d& p) {
  LandmarkEstimate e;
  e.mean = p;
  return e;
}

TEST(LandmarkKeys, KeysOfACellAreConsecutiveAndTheFirstFreeSlotIsTaken) {
  const LandmarkKeys keys(2.0);
  LandmarkMap map;
  const Eigen::Vector2d p(3.1, -0.5);
  const uint32_t first = LandmarkKeys::First(keys.CellOf(p));
  EXPECT_EQ(keys.FreeKey(map, p), first);
  map.Set(first, At(p));
  map.Set(first + 1, At(p));
  map.Set(first + 3, At(p));
  EXPECT_EQ(keys.FreeKey(map, {2.5, -1.9}), first + 2);  // same cell: [2, 4) x [-2, 0)
  map.Set(first + 2, At(p));
  EXPECT_EQ(keys.FreeKey(map, p), first + 4);
  for (uint32_t slot = 0; slot < (1u << LandmarkKeys::kSlotBits); ++slot) map.Set(first + slot, At(p));
  EXPECT_FALSE(keys.FreeKey(map, p).has_value());                      // a full cell
  EXPECT_LT(LandmarkKeys::First(keys.CellOf({-1e9, 1e9})), 1u << 30);  // clamped, and fits an int32 id
}

TEST(LandmarkKeys, TheCellsNearAPointHoldEveryLandmarkWithinTheRadius) {
  const LandmarkKeys keys(1.5);
  LandmarkMap map;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coordinate(-40, 40);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d p(coordinate(rng), coordinate(rng));
    const auto key = keys.FreeKey(map, p);
    ASSERT_TRUE(key.has_value());
    map.Set(*key, At(p));
    points.push_back(p);
  }
  for (int query = 0; query < 50; ++query) {
    const Eigen::Vector2d centre(coordinate(rng), coordinate(rng));
    const double radius_m = 4.0;
    size_t expected = 0, found = 0, visited = 0;
    for (const auto& p : points) expected += (p - centre).norm() <= radius_m;
    keys.ForEachNear(map, centre, radius_m, [&](uint32_t, const LandmarkEstimate& e) {
      ++visited;
      found += (e.mean - centre).norm() <= radius_m;
    });
    EXPECT_EQ(found, expected) << "query " << query;
    EXPECT_LT(visited, points.size() / 10);  // a neighbourhood, not the map
  }
}

}  // namespace
}  // namespace ddslam::fastslam
