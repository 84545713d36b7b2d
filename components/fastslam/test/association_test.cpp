// Maximum-likelihood association: the nearest landmark under the innovation covariance, a new one
// beyond p0, two sightings of one frame never on one landmark, the id hint deciding between equals;
// existence counters that drop a landmark gone and keep one seen; the label's majority vote.
#include "fastslam/association.hpp"

#include <gtest/gtest.h>

namespace ddslam::fastslam {
namespace {

FastSlamConfig MlConfig() {
  FastSlamConfig c;
  c.association = Association::kMaximumLikelihood;
  c.range_variance_m2 = 0.01;
  c.bearing_variance_rad2 = 0.001;
  return c;
}

// A map of landmarks at `points` (keys by cell), labelled 100, 101, ...
LandmarkMap MapOf(const LandmarkKeys& keys, const std::vector<Eigen::Vector2d>& points) {
  LandmarkMap map;
  int32_t label = 100;
  for (const auto& p : points) {
    LandmarkEstimate e;
    e.mean = p;
    e.covariance = Eigen::Matrix2d::Identity() * 1e-3;
    e.label = label++;
    e.label_votes = 1;
    e.existence = 3;
    map.Set(*keys.FreeKey(map, p), e);
  }
  return map;
}

Observation Sight(const grid::Pose2& x, const Eigen::Vector2d& m, uint32_t id, double range_error_m = 0) {
  const Eigen::Vector2d z = PredictMeasurement(x, m);
  return {id, z(0) + range_error_m, z(1), {}};
}

uint32_t KeyAt(const LandmarkMap& map, const Eigen::Vector2d& p) {
  uint32_t found = Match::kNewLandmark;
  map.ForEach([&](uint32_t key, const LandmarkEstimate& e) {
    if ((e.mean - p).norm() < 1e-9) found = key;
  });
  return found;
}

TEST(Association, EachSightingTakesItsNearestLandmarkOrANewOneBeyondP0) {
  const FastSlamConfig config = MlConfig();
  const LandmarkKeys keys(config.association_cell_m);
  const LandmarkMap map = MapOf(keys, {{3, 0}, {3, 1.5}, {0, 4}});
  const PoseGaussian pose{{0, 0, 0}, Eigen::Matrix3d::Zero()};
  const std::vector<Observation> z{Sight(pose.mean, {3, 1.5}, 0, 0.05), Sight(pose.mean, {3, 0}, 0),
                                   Sight(pose.mean, {-3, -3}, 0)};
  const Eigen::Matrix2d Q = Eigen::Vector2d(config.range_variance_m2, config.bearing_variance_rad2).asDiagonal();
  const auto matches = AssociateMaximumLikelihood(config, keys, pose, map, z, {Q, Q, Q}, 2e-3);
  EXPECT_EQ(matches[0].key, KeyAt(map, {3, 1.5}));
  EXPECT_EQ(matches[1].key, KeyAt(map, {3, 0}));
  EXPECT_EQ(matches[2].key, Match::kNewLandmark);  // nothing mapped there
  EXPECT_DOUBLE_EQ(matches[2].log_likelihood, NewLandmarkLogLikelihood(config, Q));
  EXPECT_GT(matches[1].log_likelihood, matches[2].log_likelihood);
}

TEST(Association, TwoSightingsOfOneFrameNeverTakeOneLandmark) {
  const FastSlamConfig config = MlConfig();
  const LandmarkKeys keys(config.association_cell_m);
  // Two landmarks 0.3 m apart; both sightings lie nearer the first: the likelier pair wins it and
  // the other sighting takes the second landmark rather than share.
  const LandmarkMap map = MapOf(keys, {{3, 0}, {3, 0.3}});
  const PoseGaussian pose{{0, 0, 0}, Eigen::Matrix3d::Zero()};
  const std::vector<Observation> z{Sight(pose.mean, {3, 0.1}, 0), Sight(pose.mean, {3, 0.02}, 0)};
  const Eigen::Matrix2d Q = Eigen::Vector2d(0.01, 0.01).asDiagonal();
  FastSlamConfig wide = config;
  wide.new_landmark_mahalanobis2 = 50;
  const auto matches = AssociateMaximumLikelihood(wide, keys, pose, map, z, {Q, Q}, 2e-3);
  EXPECT_EQ(matches[1].key, KeyAt(map, {3, 0}));
  EXPECT_EQ(matches[0].key, KeyAt(map, {3, 0.3}));
}

TEST(Association, TheIdHintDecidesBetweenLandmarksTheGeometryCannotTellApart) {
  FastSlamConfig config = MlConfig();
  const LandmarkKeys keys(config.association_cell_m);
  const LandmarkMap map = MapOf(keys, {{3, 0.05}, {3, -0.05}});  // labels 100 and 101
  const PoseGaussian pose{{0, 0, 0}, Eigen::Matrix3d::Zero()};
  const Eigen::Matrix2d Q = Eigen::Vector2d(0.01, 0.01).asDiagonal();
  const std::vector<Observation> z{Sight(pose.mean, {3, 0.0}, 101)};
  EXPECT_EQ(AssociateMaximumLikelihood(config, keys, pose, map, z, {Q}, 2e-3)[0].key, KeyAt(map, {3, -0.05}));
  config.id_weight = 0;  // ids ignored: the geometry alone, and ids carry no weight
  const Match blind = AssociateMaximumLikelihood(config, keys, pose, map, z, {Q}, 2e-3)[0];
  EXPECT_NE(blind.key, Match::kNewLandmark);
  EXPECT_DOUBLE_EQ(blind.id_log_likelihood, 0.0);
  config.id_weight = 1;
  EXPECT_LT(IdLogLikelihood(config, 100, 101), -2.9);  // log(0.05 / 0.95)
  EXPECT_DOUBLE_EQ(IdLogLikelihood(config, 101, 101), 0.0);
}

TEST(Existence, ALandmarkExpectedAndNotSeenLeavesAfterItsCountAndOneSeenStays) {
  ExistenceConfig e;
  e.range_m = 5;
  e.fov_rad = 2;
  e.view_fraction = 1;
  e.detection_probability = 1;  // a miss costs a whole count
  const SensorReach reach(e);
  const LandmarkKeys keys(2.0);
  LandmarkMap map = MapOf(keys, {{3, 0}, {0, 3}, {3, 0.5}});  // ahead, beside (out of view), ahead
  const uint32_t seen = KeyAt(map, {3, 0.5});
  const grid::Pose2 x{0, 0, 0};
  EXPECT_TRUE(reach.ExpectedInView(x, {3, 0}));
  EXPECT_FALSE(reach.ExpectedInView(x, {0, 3}));
  EXPECT_FALSE(reach.ExpectedInView(x, {6, 0}));
  size_t removed = 0;
  for (int frame = 0; frame < 4; ++frame) {
    const ExistenceCount count = DecayUnseen(&keys, reach, x, {seen}, {}, map);
    removed += count.removed;
    EXPECT_EQ(count.expected, 2u);
    EXPECT_EQ(count.seen, 1u);
  }
  EXPECT_EQ(removed, 1u);  // existence 3: gone at the fourth miss
  EXPECT_EQ(map.size(), 2u);
  EXPECT_EQ(KeyAt(map, {3, 0}), Match::kNewLandmark);
  EXPECT_NE(KeyAt(map, {0, 3}), Match::kNewLandmark);
  EXPECT_NE(KeyAt(map, {3, 0.5}), Match::kNewLandmark);
  LandmarkMap by_id;  // marker ids as keys: every landmark is looked at
  LandmarkEstimate l;
  l.mean = {2, 0};
  by_id.Set(7, l);
  EXPECT_EQ(DecayUnseen(nullptr, reach, x, {}, {7}, by_id).removed, 0u);  // created this frame: not judged
  EXPECT_EQ(DecayUnseen(nullptr, reach, x, {}, {}, by_id).removed, 1u);
}

TEST(Existence, AMissCostsTheDetectionProbabilityMeasuredFromTheFrames) {
  ExistenceConfig e;
  e.range_m = 5;
  e.fov_rad = 2;
  e.view_fraction = 1;
  SensorReach reach(e);
  EXPECT_DOUBLE_EQ(reach.detection_probability(), 0.5);  // the prior
  reach.CountDetections(180, 36);                        // a detector that sees one in five
  EXPECT_NEAR(reach.detection_probability(), (36 + 10) / 200.0, 1e-12);
  const LandmarkKeys keys(2.0);
  LandmarkMap map = MapOf(keys, {{3, 0}});  // existence 3
  int frames = 0;
  while (map.size() > 0 && frames < 100) {
    DecayUnseen(&keys, reach, {0, 0, 0}, {}, {}, map);
    ++frames;
  }
  EXPECT_EQ(frames, 14);  // 3 / 0.23 misses: more than three, as p_D is low
}

TEST(Existence, TheReachIsMeasuredFromTheSightings) {
  ExistenceConfig e;
  e.view_fraction = 1;
  SensorReach reach(e);
  EXPECT_FALSE(reach.ExpectedInView({0, 0, 0}, {1, 0}));  // nothing sighted yet: no reach
  reach.Observe({1, 4.0, 0.5, {}});
  reach.Observe({1, 2.0, -0.3, {}});
  EXPECT_DOUBLE_EQ(reach.range_m(), 4.0);
  EXPECT_TRUE(reach.ExpectedInView({0, 0, 0}, {3 * std::cos(0.4), 3 * std::sin(0.4)}));
  EXPECT_FALSE(reach.ExpectedInView({0, 0, 0}, {3 * std::cos(0.6), 3 * std::sin(0.6)}));
  EXPECT_FALSE(reach.ExpectedInView({0, 0, 0}, {3 * std::cos(-0.4), 3 * std::sin(-0.4)}));
}

TEST(Existence, TheLabelIsTheMajorityOfTheSightingsIds) {
  LandmarkEstimate e;
  e.label = 5;
  e.label_votes = 1;
  for (uint32_t id : {5u, 5u, 9u, 5u, 9u, 9u}) CountSighting(e, id, 3);
  EXPECT_EQ(e.label, 5);            // 5 seen four times, 9 three
  EXPECT_FLOAT_EQ(e.existence, 3);  // capped at max_count
  for (uint32_t id : {9u, 9u}) CountSighting(e, id, 3);
  EXPECT_EQ(e.label, 9);
}

}  // namespace
}  // namespace ddslam::fastslam
