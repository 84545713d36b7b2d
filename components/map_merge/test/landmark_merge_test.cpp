// Landmark maps of several robots, each in its own frame with its own noise: aligned (robustly, an
// outlier left out), fused (better than each alone), a robot sharing too little kept apart.
#include "map_merge/landmark_merge.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ddslam::map_merge {
namespace {

constexpr double kNoiseM = 0.05;

std::vector<grid::Point2> TrueLandmarks(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> x(0.0, 10.0), y(0.0, 8.0);
  std::vector<grid::Point2> truth;
  for (int i = 0; i < count; ++i) truth.push_back({x(rng), y(rng)});
  return truth;
}

// The truth seen from a robot whose map frame is `frame` in the truth's frame, with noise.
RobotLandmarkMap SeenFrom(const std::string& robot, const grid::Pose2& frame, const std::vector<grid::Point2>& truth,
                          const std::vector<int>& ids, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, kNoiseM);
  const grid::Pose2 inverse = grid::Between(frame, grid::Pose2{});
  RobotLandmarkMap map{robot, {}};
  for (int id : ids) {
    const grid::Point2 p = grid::Transform(inverse, truth[static_cast<size_t>(id)]);
    LandmarkEstimate l;
    l.id = id;
    l.x_m = p.x_m + noise(rng);
    l.y_m = p.y_m + noise(rng);
    l.covariance_m2[0] = l.covariance_m2[3] = kNoiseM * kNoiseM;
    l.observations = 10;
    map.landmarks.push_back(l);
  }
  return map;
}

double RmseAgainst(const std::vector<LandmarkEstimate>& estimate, const std::vector<grid::Point2>& truth,
                   const grid::Pose2& frame) {
  const grid::Pose2 inverse = grid::Between(frame, grid::Pose2{});
  double sum = 0;
  for (const LandmarkEstimate& l : estimate) {
    const grid::Point2 t = grid::Transform(inverse, truth[static_cast<size_t>(l.id)]);
    sum += std::pow(l.x_m - t.x_m, 2) + std::pow(l.y_m - t.y_m, 2);
  }
  return std::sqrt(sum / static_cast<double>(estimate.size()));
}

TEST(LandmarkMerge, TwoRobotsFramesAreFoundAndTheFusedMapBeatsEitherAlone) {
  std::mt19937 rng(7);
  const std::vector<grid::Point2> truth = TrueLandmarks(rng, 15);
  std::vector<int> all(15);
  for (int i = 0; i < 15; ++i) all[static_cast<size_t>(i)] = i;
  const grid::Pose2 frame_a{1.0, 2.0, 0.3}, frame_b{6.0, -1.0, 2.5};
  RobotLandmarkMap a = SeenFrom("robot1", frame_a, truth, all, rng);
  RobotLandmarkMap b = SeenFrom("robot2", frame_b, truth, all, rng);
  b.landmarks[4].x_m += 3.0;  // one wrong sighting (a misread id, say): 3 m off
  const MergedLandmarkMap merged = MergeLandmarkMaps({a, b}, {});
  ASSERT_EQ(merged.alignments.size(), 2u);
  EXPECT_TRUE(merged.alignments[0].aligned);
  const RobotAlignment& ab = merged.alignments[1];
  ASSERT_TRUE(ab.aligned) << ab.why_apart;
  EXPECT_EQ(ab.shared, 15);
  EXPECT_EQ(ab.inliers, 14);  // the outlier is left out
  // merged (= robot1's map frame) -> robot2's map frame, against the truth's.
  const grid::Pose2 expected = grid::Between(frame_a, frame_b);
  EXPECT_NEAR(ab.robot_in_merged.x_m, expected.x_m, 0.05);
  EXPECT_NEAR(ab.robot_in_merged.y_m, expected.y_m, 0.05);
  EXPECT_NEAR(ab.robot_in_merged.yaw_rad, expected.yaw_rad, 0.01);
  EXPECT_GT(ab.covariance[0], 0.0);
  EXPECT_LT(std::sqrt(ab.covariance[0]), 0.05);
  EXPECT_LT(ab.rms_m, 3 * kNoiseM);
  ASSERT_EQ(merged.landmarks.size(), 15u);
  // Fused: better than robot1's own map on the landmarks both saw well (the outlier id left out).
  std::vector<LandmarkEstimate> fused_good, a_good;
  for (const auto& l : merged.landmarks) {
    if (l.id != 4) fused_good.push_back(l);
  }
  for (const auto& l : a.landmarks) {
    if (l.id != 4) a_good.push_back(l);
  }
  EXPECT_LT(RmseAgainst(fused_good, truth, frame_a), RmseAgainst(a_good, truth, frame_a));
  EXPECT_EQ(merged.landmarks.front().observations, 20u);
}

TEST(LandmarkMerge, ARobotSharingTooFewLandmarksStaysApartUntilItsMapGrows) {
  std::mt19937 rng(11);
  const std::vector<grid::Point2> truth = TrueLandmarks(rng, 15);
  const RobotLandmarkMap a = SeenFrom("robot1", {}, truth, {0, 1, 2, 3, 4, 5, 6}, rng);
  RobotLandmarkMap c = SeenFrom("robot3", {2.0, 2.0, -1.0}, truth, {6, 7, 8, 9}, rng);  // shares only id 6
  MergedLandmarkMap merged = MergeLandmarkMaps({RobotLandmarkMap{"robot0", {}}, a, c}, {});
  EXPECT_FALSE(merged.alignments[0].aligned);  // no landmarks: not the merged frame
  EXPECT_EQ(merged.alignments[0].why_apart, "no landmarks yet");
  EXPECT_TRUE(merged.alignments[1].aligned);
  EXPECT_FALSE(merged.alignments[2].aligned);
  EXPECT_EQ(merged.alignments[2].why_apart, "1 landmarks shared with the merged map, 3 needed");
  EXPECT_EQ(merged.landmarks.size(), 7u);
  c = SeenFrom("robot3", {2.0, 2.0, -1.0}, truth, {4, 5, 6, 7, 8, 9}, rng);  // it saw two more
  merged = MergeLandmarkMaps({a, c}, {});
  EXPECT_TRUE(merged.alignments[1].aligned) << merged.alignments[1].why_apart;
  EXPECT_EQ(merged.alignments[1].shared, 3);
  EXPECT_EQ(merged.landmarks.size(), 10u);
}

TEST(LandmarkMerge, SharedLandmarksThatAgreeOnNoAlignmentKeepTheRobotApart) {
  std::mt19937 rng(3);
  const std::vector<grid::Point2> truth = TrueLandmarks(rng, 6);
  const RobotLandmarkMap a = SeenFrom("robot1", {}, truth, {0, 1, 2, 3, 4, 5}, rng);
  RobotLandmarkMap b = a;
  b.robot = "robot2";
  std::mt19937 shuffle_rng(5);
  std::uniform_real_distribution<double> anywhere(-20.0, 20.0);
  for (auto& l : b.landmarks) {  // every id somewhere unrelated
    l.x_m = anywhere(shuffle_rng);
    l.y_m = anywhere(shuffle_rng);
  }
  const MergedLandmarkMap merged = MergeLandmarkMaps({a, b}, {});
  EXPECT_FALSE(merged.alignments[1].aligned);
  EXPECT_NE(merged.alignments[1].why_apart.find("agree on one alignment"), std::string::npos)
      << merged.alignments[1].why_apart;
}

}  // namespace
}  // namespace ddslam::map_merge
