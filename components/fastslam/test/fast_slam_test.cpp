// The filter in a synthetic world of known landmarks: noise-free measurements put every landmark
// where it is; noisy ones converge within the estimated covariance (NEES over seeds); resampling
// happens only when Neff drops below M/2; bad observations change nothing.
#include "fastslam/fast_slam.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

namespace ddslam::fastslam {
namespace {

const std::vector<Eigen::Vector2d> kLandmarks{{4, 0}, {4, 4}, {0, 4}, {-3, 2}, {-2, -3}, {2, -3}, {1, 1.5}};

// A robot driving a circle of radius 2 m around (0.5, 0.5), 0.1 rad per step.
grid::Pose2 TruePose(int step) {
  const double a = 0.1 * step;
  return {0.5 + 2 * std::cos(a), 0.5 + 2 * std::sin(a), grid::WrapAngle(a + M_PI / 2)};
}

std::vector<Observation> Observe(const grid::Pose2& x, double range_sigma, double bearing_sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<Observation> out;
  for (size_t i = 0; i < kLandmarks.size(); ++i) {
    const Eigen::Vector2d z = PredictMeasurement(x, kLandmarks[i]);
    if (z(0) > 5.0) continue;  // sensor range
    out.push_back({static_cast<uint32_t>(10 + i), z(0) + range_sigma * unit(rng),
                   grid::WrapAngle(z(1) + bearing_sigma * unit(rng))});
  }
  return out;
}

FastSlamConfig Config(uint64_t seed, double range_sigma, double bearing_sigma, std::array<double, 4> alphas) {
  FastSlamConfig c;
  c.particles = 100;
  c.seed = seed;
  c.range_variance_m2 = std::max(range_sigma * range_sigma, 1e-6);
  c.bearing_variance_rad2 = std::max(bearing_sigma * bearing_sigma, 1e-8);
  c.alphas = alphas;
  return c;
}

TEST(FastSlam, NoiseFreeMeasurementsAndOdometryPlaceEveryLandmark) {
  FastSlam slam(Config(1, 0, 0, {0, 0, 0, 0}));
  slam.set_initial_pose(TruePose(0));
  std::mt19937_64 rng(1);
  for (int step = 0; step <= 60; ++step) {
    slam.Predict(TruePose(step));  // odometry = truth
    slam.Update(Observe(TruePose(step), 0, 0, rng));
  }
  const Particle& best = slam.best();
  EXPECT_EQ(best.landmarks.size(), kLandmarks.size());
  for (size_t i = 0; i < kLandmarks.size(); ++i) {
    const LandmarkEstimate* e = best.landmarks.Find(static_cast<uint32_t>(10 + i));
    ASSERT_NE(e, nullptr);
    EXPECT_NEAR((e->mean - kLandmarks[i]).norm(), 0.0, 1e-6) << "landmark " << i;
  }
  EXPECT_NEAR(grid::Between(TruePose(60), best.pose).x_m, 0.0, 1e-9);
}

// Runs two laps with noisy measurements; odometry noise per step (0: exact odometry and a filter
// that knows it). Returns the best particle's final pose and landmarks.
struct Laps {
  grid::Pose2 pose;
  LandmarkMap landmarks;
  size_t resamples = 0;
};
// `tune` changes the filter's configuration; `one_id`: every sighting carries id 0.
Laps TwoLaps(uint64_t seed, double odom_sigma, std::array<double, 4> alphas,
             const std::function<void(FastSlamConfig&)>& tune = {}, bool one_id = false) {
  const double range_sigma = 0.05, bearing_sigma = 0.02;
  FastSlamConfig config = Config(seed, range_sigma, bearing_sigma, alphas);
  if (tune) tune(config);
  FastSlam slam(config);
  slam.set_initial_pose(TruePose(0));
  std::mt19937_64 rng(100 + seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  grid::Pose2 odom = TruePose(0);
  for (int step = 0; step <= 126; ++step) {
    if (step > 0) {
      const grid::Pose2 motion = grid::Between(TruePose(step - 1), TruePose(step));
      odom = grid::Compose(odom, {motion.x_m + odom_sigma * unit(rng), motion.y_m + odom_sigma * unit(rng),
                                  motion.yaw_rad + 0.5 * odom_sigma * unit(rng)});
    }
    slam.Predict(odom);
    std::vector<Observation> z = Observe(TruePose(step), range_sigma, bearing_sigma, rng);
    if (one_id) {
      for (auto& o : z) o.id = 0;
    }
    slam.Update(z);
  }
  return {slam.best().pose, slam.best().landmarks, slam.resample_count()};
}

TEST(FastSlam, LandmarkEstimatesAreConsistentWithTheirCovariance) {
  // Exact odometry: each landmark EKF sees only measurement noise, so its normalised estimation
  // error squared (2 degrees of freedom) must average 2; over 10 seeds x 7 landmarks the mean's
  // standard deviation is 0.24, and [1, 3.5] is a wide band around it.
  double nees = 0;
  int count = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const Laps laps = TwoLaps(seed, 0.0, {0, 0, 0, 0});
    for (size_t i = 0; i < kLandmarks.size(); ++i) {
      const LandmarkEstimate* e = laps.landmarks.Find(static_cast<uint32_t>(10 + i));
      ASSERT_NE(e, nullptr);
      const Eigen::Vector2d d = e->mean - kLandmarks[i];
      nees += d.dot(e->covariance.inverse() * d);
      ++count;
    }
  }
  nees /= count;
  EXPECT_GT(nees, 1.0);
  EXPECT_LT(nees, 3.5);
}

TEST(FastSlam, NoisyOdometryIsCorrectedByTheLandmarks) {
  // Odometry with 1 cm (and 5 mrad) of noise per step over 126 steps: the best
  // particle ends within 10 cm of the truth and every landmark within 15 cm, on every seed.
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Laps laps = TwoLaps(seed, 0.01, {0.005, 0.005, 0.005, 0.005});
    const grid::Pose2 error = grid::Between(TruePose(126), laps.pose);
    EXPECT_LT(std::hypot(error.x_m, error.y_m), 0.10);
    for (size_t i = 0; i < kLandmarks.size(); ++i) {
      const LandmarkEstimate* e = laps.landmarks.Find(static_cast<uint32_t>(10 + i));
      ASSERT_NE(e, nullptr);
      EXPECT_LT((e->mean - kLandmarks[i]).norm(), 0.15) << "landmark " << i;
    }
    EXPECT_GT(laps.resamples, 0u);
  }
}

TEST(FastSlam, ResamplesOnlyWhenNeffFallsBelowHalfOfM) {
  FastSlamConfig c = Config(3, 0.1, 0.05, {0.01, 0.01, 0.01, 0.01});
  FastSlam slam(c);
  std::mt19937_64 rng(3);
  slam.Predict(TruePose(0));
  EXPECT_DOUBLE_EQ(slam.Update(Observe(TruePose(0), 0.1, 0.05, rng)), 100.0);  // new landmarks only
  EXPECT_EQ(slam.resample_count(), 0u);
  size_t resamples = 0;
  for (int step = 1; step < 40; ++step) {
    slam.Predict(TruePose(step));
    const double neff = slam.Update(Observe(TruePose(step), 0.1, 0.05, rng));
    const bool resampled = slam.resample_count() > resamples;
    EXPECT_EQ(resampled, neff < 50.0) << "step " << step << " Neff " << neff;
    resamples = slam.resample_count();
    EXPECT_EQ(slam.particles().size(), 100u);
  }
}

TEST(FastSlam, BadObservationsAreRejectedBeforeAnyParticleChanges) {
  FastSlam slam(Config(1, 0.1, 0.1, {0, 0, 0, 0}));
  slam.Predict({0, 0, 0});
  EXPECT_THROW(slam.Update({{1, 2.0, 0.1}, {2, std::nan(""), 0.0}}), std::invalid_argument);
  EXPECT_THROW(slam.Update({{1, -1.0, 0.1}}), std::invalid_argument);
  EXPECT_THROW(slam.Update({{1, 1.0, INFINITY}}), std::invalid_argument);
  EXPECT_EQ(slam.best().landmarks.size(), 0u);
  FastSlamConfig bad;
  bad.resample_threshold = 2;
  EXPECT_THROW(FastSlam{bad}, std::invalid_argument);
}

TEST(FastSlam, TheOutlierGateKeepsAWildObservationOut) {
  // A landmark seen at 2 m straight ahead, then once at 4 m: with the gate on, the second does
  // not move it; with the gate off, it does.
  for (const double gate : {0.0, 13.8}) {
    FastSlamConfig c = Config(1, 0.05, 0.02, {0, 0, 0, 0});
    c.outlier_gate_mahalanobis2 = gate;
    FastSlam slam(c);
    slam.Predict({0, 0, 0});
    slam.Update({{4, 2.0, 0.0}});
    slam.Update({{4, 4.0, 0.0}});
    const double x = slam.best().landmarks.Find(4)->mean.x();
    if (gate > 0) {
      EXPECT_NEAR(x, 2.0, 1e-9);
    } else {
      EXPECT_GT(x, 2.5);
    }
  }
}

TEST(FastSlam, MeanPoseAveragesYawOnTheCircle) {
  FastSlamConfig c;
  c.particles = 2;
  FastSlam slam(c);
  slam.set_initial_pose({1, 2, M_PI - 0.1});
  Eigen::Matrix3d cov;
  const grid::Pose2 mean = slam.MeanPose(&cov);
  EXPECT_NEAR(mean.x_m, 1, 1e-12);
  EXPECT_NEAR(grid::WrapAngle(mean.yaw_rad - (M_PI - 0.1)), 0, 1e-12);
  EXPECT_NEAR(cov.norm(), 0, 1e-12);
}

}  // namespace
}  // namespace ddslam::fastslam

namespace ddslam::fastslam {
namespace {

TEST(FastSlam, ASightingsOwnCovarianceReplacesQWhenAskedAndIsFlooredAtAFractionOfQ) {
  // One sighting of a new landmark 2 m ahead: its initial covariance follows the Q it was weighed with.
  const auto initial_variance = [](bool use, double floor, std::array<double, 4> covariance) {
    FastSlamConfig c = Config(1, 0.1, 0.05, {0, 0, 0, 0});
    c.particles = 1;
    c.use_observation_covariance = use;
    c.observation_variance_floor = floor;
    FastSlam slam(c);
    slam.Predict({});
    Observation z{7, 2.0, 0.0, covariance};
    slam.Update({z});
    return slam.best().landmarks.Find(7)->covariance(0, 0);  // x: along the range
  };
  const std::array<double, 4> tight = {1e-4, 0, 0, 1e-6};
  EXPECT_NEAR(initial_variance(false, 0, tight), 0.01, 1e-9);                      // Q's 0.1 m range sigma
  EXPECT_NEAR(initial_variance(true, 0, tight), 1e-4, 1e-12);                      // the sighting's 1 cm
  EXPECT_NEAR(initial_variance(true, 0.1, tight), 0.001, 1e-12);                   // floored at 0.1 Q
  EXPECT_NEAR(initial_variance(true, 0, {0, 0, 0, 0}), 0.01, 1e-9);                // none given: Q
  EXPECT_NEAR(initial_variance(true, 0, {std::nan(""), 0, 0, 1e-6}), 0.01, 1e-9);  // not finite: Q
}

// The world's landmarks as a fixed map, each with a 5 cm sigma, plus one the robot never sees.
LandmarkMap KnownMap() {
  LandmarkMap map;
  for (size_t i = 0; i < kLandmarks.size(); ++i) {
    LandmarkEstimate e;
    e.mean = kLandmarks[i];
    e.covariance = Eigen::Matrix2d::Identity() * 0.05 * 0.05;
    map.Set(static_cast<uint32_t>(10 + i), e);
  }
  return map;
}

// Two laps of odometry drifting 2 cm and 10 mrad per step, the filter localizing on KnownMap();
// sightings also of an id the map does not hold (99). Returns the largest position error of the
// mean pose over the second lap; `errors`, if given, gets the error at every step.
double LocalizeTwoLaps(FastSlam& slam, uint64_t seed, std::vector<double>* errors = nullptr) {
  std::mt19937_64 rng(200 + seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  grid::Pose2 odom = TruePose(0);
  double worst_m = 0;
  for (int step = 0; step <= 126; ++step) {
    if (step > 0) {
      const grid::Pose2 motion = grid::Between(TruePose(step - 1), TruePose(step));
      odom = grid::Compose(odom, {motion.x_m + 0.02 * unit(rng), motion.y_m + 0.02 * unit(rng),
                                  motion.yaw_rad + 0.01 + 0.01 * unit(rng)});
    }
    slam.Predict(odom);
    std::vector<Observation> seen = Observe(TruePose(step), 0.05, 0.02, rng);
    seen.push_back({99, 1.0, 0.0});
    slam.Update(seen);
    const grid::Pose2 mean = slam.MeanPose();
    const double error_m = std::hypot(mean.x_m - TruePose(step).x_m, mean.y_m - TruePose(step).y_m);
    if (errors) errors->push_back(error_m);
    if (step >= 63) worst_m = std::max(worst_m, error_m);
  }
  return worst_m;
}

TEST(FastSlamLocalization, TracksFromAKnownPoseAndNeverChangesTheMap) {
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    FastSlam slam(Config(seed, 0.05, 0.02, {0.1, 0.1, 0.1, 0.1}));
    const LandmarkMap map = KnownMap();
    slam.StartLocalization(map, TruePose(0), 0.1, 0.05, 0.0);
    EXPECT_TRUE(slam.localizing());
    const double worst_m = LocalizeTwoLaps(slam, seed);
    std::printf("seed %d: second lap at most %.3f m off\n", static_cast<int>(seed), worst_m);
    EXPECT_LT(worst_m, 0.15);
    // Every particle still holds the loaded map, and nothing was added for id 99.
    for (const Particle& p : slam.particles()) {
      ASSERT_EQ(p.landmarks.size(), kLandmarks.size());
      EXPECT_EQ(p.landmarks.Find(99), nullptr);
      p.landmarks.ForEach([&](uint32_t id, const LandmarkEstimate& e) {
        EXPECT_EQ(e.mean, kLandmarks[id - 10]);
        EXPECT_EQ(e.observations, 0u);
      });
    }
    EXPECT_EQ(slam.unknown_sightings(), 127u);
    EXPECT_GT(slam.resample_count(), 0u);
  }
}

TEST(FastSlamLocalization, FindsThePoseWithoutAnInitialOneAndDriftsWithoutTheMap) {
  // Global: 2000 particles spread over the landmarks' box (+1 m) with any heading; after the
  // first lap the mean is where the robot is.
  FastSlamConfig config = Config(4, 0.05, 0.02, {0.1, 0.1, 0.1, 0.1});
  config.particles = 2000;
  FastSlam global(config);
  global.StartLocalization(KnownMap(), std::nullopt, 0.0, 0.0, 1.0);
  double min_x = 1e9, max_x = -1e9;
  for (const Particle& p : global.particles()) {
    min_x = std::min(min_x, p.pose.x_m);
    max_x = std::max(max_x, p.pose.x_m);
  }
  EXPECT_LT(min_x, -3.5);  // the box is x in [-4, 5]
  EXPECT_GT(max_x, 4.5);
  const double global_m = LocalizeTwoLaps(global, 4);
  // The same drive on dead reckoning alone (a map of one landmark nobody sees): metres off.
  LandmarkMap elsewhere;
  elsewhere.Set(1000, LandmarkEstimate{});
  FastSlam blind(Config(4, 0.05, 0.02, {0.1, 0.1, 0.1, 0.1}));
  blind.StartLocalization(elsewhere, TruePose(0), 0.0, 0.0, 0.0);
  const double blind_m = LocalizeTwoLaps(blind, 4);
  std::printf("second lap at most %.3f m off from no initial pose, %.3f m on dead reckoning\n", global_m, blind_m);
  EXPECT_LT(global_m, 0.15);
  EXPECT_GT(blind_m, 0.5);
}

// The first step from which the error stays under 0.2 m.
size_t TrackedFrom(const std::vector<double>& errors_m) {
  size_t from = errors_m.size();
  while (from > 0 && errors_m[from - 1] < 0.2) --from;
  return from;
}

TEST(FastSlamLocalization, AWrongInitialPoseIsLeftAtOnceWithRelocalisationOn) {
  // Started 3.6 m and 3 rad from the truth: no particle explains the sightings. With relocalisation
  // the particles are drawn anew on a sighting after 3 such sets and the robot is found within a
  // few steps; without it, only the motion noise's spread of the particles finds it, much later.
  const grid::Pose2 wrong{TruePose(0).x_m - 3.0, TruePose(0).y_m + 2.0, TruePose(0).yaw_rad + 3.0};
  FastSlam recovering(Config(5, 0.05, 0.02, {0.1, 0.1, 0.1, 0.1}));
  recovering.StartLocalization(KnownMap(), wrong, 0.1, 0.05, 0.0);
  recovering.set_relocalisation(25.0, 3);
  std::vector<double> recovering_m, stuck_m;
  LocalizeTwoLaps(recovering, 5, &recovering_m);
  FastSlam stuck(Config(5, 0.05, 0.02, {0.1, 0.1, 0.1, 0.1}));
  stuck.StartLocalization(KnownMap(), wrong, 0.1, 0.05, 0.0);
  LocalizeTwoLaps(stuck, 5, &stuck_m);
  std::printf("from a wrong pose: %zu relocalisations, tracked from step %zu; without: from step %zu\n",
              recovering.relocalisations(), TrackedFrom(recovering_m), TrackedFrom(stuck_m));
  EXPECT_GE(recovering.relocalisations(), 1u);
  EXPECT_LE(TrackedFrom(recovering_m), 6u);
  EXPECT_EQ(stuck.relocalisations(), 0u);
  EXPECT_GT(TrackedFrom(stuck_m), 2 * TrackedFrom(recovering_m) + 5);
  // From the right pose nothing is surprising: no relocalisation.
  FastSlam right(Config(5, 0.05, 0.02, {0.1, 0.1, 0.1, 0.1}));
  right.StartLocalization(KnownMap(), TruePose(0), 0.1, 0.05, 0.0);
  right.set_relocalisation(25.0, 3);
  LocalizeTwoLaps(right, 5);
  EXPECT_EQ(right.relocalisations(), 0u);
  EXPECT_THROW(right.set_relocalisation(-1.0, 3), std::invalid_argument);
  EXPECT_THROW(right.set_relocalisation(25.0, 0), std::invalid_argument);
}

TEST(FastSlamLocalization, AnEmptyMapOrABadSigmaIsRefused) {
  FastSlam slam(Config(1, 0.05, 0.02, {0.1, 0.1, 0.1, 0.1}));
  EXPECT_THROW(slam.StartLocalization(LandmarkMap{}, std::nullopt, 0.1, 0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(slam.StartLocalization(KnownMap(), TruePose(0), -0.1, 0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(slam.StartLocalization(KnownMap(), grid::Pose2{NAN, 0, 0}, 0.1, 0.1, 1.0), std::invalid_argument);
  EXPECT_FALSE(slam.localizing());
}

// The nearest estimated landmark's distance from each true one.
std::vector<double> DistancesToTruth(const LandmarkMap& map) {
  std::vector<double> out;
  for (const auto& truth : kLandmarks) {
    double best = INFINITY;
    map.ForEach([&](uint32_t, const LandmarkEstimate& e) { best = std::min(best, (e.mean - truth).norm()); });
    out.push_back(best);
  }
  return out;
}

TEST(FastSlamUnknownAssociation, LandmarksThatAllLookAlikeAreToldApartByWhereTheyAre) {
  // Every sighting carries id 0: known association folds the seven landmarks into one; ml maps
  // each where it is (seeds 2 and 4 with one duplicate: 8), and the robot ends where it is, on every seed.
  const auto ml = [](FastSlamConfig& c) { c.association = Association::kMaximumLikelihood; };
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Laps laps = TwoLaps(seed, 0.01, {0.005, 0.005, 0.005, 0.005}, ml, true);
    EXPECT_GE(laps.landmarks.size(), kLandmarks.size());
    EXPECT_LE(laps.landmarks.size(), kLandmarks.size() + 1);
    for (double d : DistancesToTruth(laps.landmarks)) EXPECT_LT(d, 0.2);
    const grid::Pose2 error = grid::Between(TruePose(126), laps.pose);
    EXPECT_LT(std::hypot(error.x_m, error.y_m), 0.10);
  }
  const Laps known = TwoLaps(1, 0.01, {0.005, 0.005, 0.005, 0.005}, {}, true);
  EXPECT_EQ(known.landmarks.size(), 1u);  // what trusting the ids does here
}

TEST(FastSlamUnknownAssociation, ASpuriousLandmarkLeavesTheMapAndTheRealOnesStay) {
  // One sighting of a landmark that is not there, in the middle of the circle the robot drives:
  // it is in view again and again, never seen, and its existence counter takes it out.
  FastSlamConfig config = Config(2, 0.05, 0.02, {0.005, 0.005, 0.005, 0.005});
  config.association = Association::kMaximumLikelihood;
  config.existence.view_fraction = 0.8;  // the ghost, 2 m away, within 0.8 of the 5 m range sighted
  config.existence.max_count = 10;
  FastSlam slam(config);
  slam.set_initial_pose(TruePose(0));
  std::mt19937_64 rng(2);
  for (int step = 0; step <= 126; ++step) {
    slam.Predict(TruePose(step));
    std::vector<Observation> z = Observe(TruePose(step), 0.05, 0.02, rng);
    if (step == 3) {
      const Eigen::Vector2d ghost = PredictMeasurement(TruePose(step), {0.5, 0.5});
      z.push_back({99, ghost(0), ghost(1), {}});
    }
    slam.Update(z);
  }
  EXPECT_EQ(slam.best().landmarks.size(), kLandmarks.size());
  for (double d : DistancesToTruth(slam.best().landmarks)) EXPECT_LT(d, 0.15);
  EXPECT_GE(slam.association_stats().removed_landmarks, static_cast<uint64_t>(config.particles));
}

TEST(FastSlam2, WithFewParticlesTheProposalEndsNearerThanTheMotionModel) {
  // Odometry three times noisier than before and 5 particles: drawn from the motion model, most
  // land where the odometry put them; conditioned on the sightings (FastSLAM 2.0), where the
  // landmarks put them. The mean end error over 8 seeds: 0.168 m and 0.086 m measured.
  const std::array<double, 4> alphas{0.05, 0.05, 0.05, 0.05};
  double error1 = 0, error2 = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    const auto few = [](FastSlamConfig& c) { c.particles = 5; };
    const auto fastslam2 = [](FastSlamConfig& c) {
      c.particles = 5;
      c.proposal = Proposal::kFastSlam2;
    };
    const grid::Pose2 e1 = grid::Between(TruePose(126), TwoLaps(seed, 0.03, alphas, few).pose);
    const grid::Pose2 e2 = grid::Between(TruePose(126), TwoLaps(seed, 0.03, alphas, fastslam2).pose);
    error1 += std::hypot(e1.x_m, e1.y_m) / 8;
    error2 += std::hypot(e2.x_m, e2.y_m) / 8;
  }
  std::printf("5 particles, mean end error: FastSLAM 1.0 %.3f m, 2.0 %.3f m\n", error1, error2);
  EXPECT_LT(error2, 0.67 * error1);
}

}  // namespace
}  // namespace ddslam::fastslam
