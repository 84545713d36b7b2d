// ATE, RPE, landmark and alignment metrics on hand-computed cases.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "eval/alignment.hpp"
#include "eval/landmarks.hpp"
#include "eval/trajectory.hpp"
#include "eval/trajectory_metrics.hpp"

namespace ddslam::eval {
namespace {

// Poses sharing a stamp (an odometry message and a sighting stamped alike) are written once, the
// last: what WriteTum writes, ReadTum reads back.
TEST(Tum, PosesSharingAStampAreWrittenOnceTheLastAndTheFileReadsBack) {
  const std::string path = ::testing::TempDir() + "shared_stamps.tum";
  WriteTum(path, {{1.0, {0, 0, 0}}, {2.0, {1, 0, 0}}, {2.0, {1.5, 0, 0.1}}, {3.0, {2, 0, 0}}});
  const Trajectory read = ReadTum(path);
  ASSERT_EQ(read.size(), 3u);
  EXPECT_DOUBLE_EQ(read[1].stamp_s, 2.0);
  EXPECT_NEAR(read[1].pose.x_m, 1.5, 1e-9);
  EXPECT_NEAR(read[1].pose.yaw_rad, 0.1, 1e-9);
  unlink(path.c_str());
}

TEST(Alignment, RecoversAKnownRigidMotion) {
  const grid::Pose2 motion{1.5, -2.0, 0.7};
  const std::vector<grid::Point2> from{{0, 0}, {1, 0}, {0, 2}, {3, 1}};
  std::vector<grid::Point2> to;
  for (const auto& p : from) to.push_back(grid::Transform(motion, p));
  const grid::Pose2 found = AlignPoints(from, to);
  EXPECT_NEAR(found.x_m, 1.5, 1e-12);
  EXPECT_NEAR(found.y_m, -2.0, 1e-12);
  EXPECT_NEAR(found.yaw_rad, 0.7, 1e-12);
  EXPECT_THROW(AlignPoints({{1, 1}}, {{2, 2}}), std::invalid_argument);
  EXPECT_THROW(AlignPoints({{1, 1}, {1, 1}}, {{2, 2}, {2, 2}}), std::invalid_argument);
}

TEST(Ate, RigidlyMovedTrajectoryHasZeroErrorAndAnOffsetHasItsSize) {
  Trajectory reference, moved, bent;
  const grid::Pose2 motion{3.0, 1.0, -1.2};
  for (int i = 0; i <= 10; ++i) {
    const grid::Pose2 p{0.5 * i, 0.1 * i * i, 0.2 * i};
    reference.push_back({static_cast<double>(i), p});
    moved.push_back({static_cast<double>(i), grid::Compose(motion, p)});
    // Points 0..9 exact, the last 1 m off: the alignment spreads it, the RMSE is computed by hand below.
    bent.push_back({static_cast<double>(i), i == 10 ? grid::Pose2{p.x_m, p.y_m + 1.0, p.yaw_rad} : p});
  }
  const AteResult exact = EvaluateAte(moved, reference);
  EXPECT_EQ(exact.pairs, 11u);
  EXPECT_NEAR(exact.rmse_m, 0.0, 1e-9);
  EXPECT_NEAR(grid::WrapAngle(exact.alignment.yaw_rad - 1.2), 0.0, 1e-9);  // undoes the motion
  const AteResult off = EvaluateAte(bent, reference);
  EXPECT_GT(off.rmse_m, 0.0);
  EXPECT_LT(off.rmse_m, 1.0 / std::sqrt(11.0));  // alignment can only reduce the unaligned RMSE
  EXPECT_EQ(off.errors_m.size(), 11u);
}

TEST(Ate, TwoPoseCaseByHand) {
  // Estimate (0,0), (2,0); reference (0,0), (0,1): after the best rotation and translation both
  // segments share their midpoint and direction, leaving residuals of (2 - 1) / 2 = 0.5 m each.
  const Trajectory estimate{{0, {0, 0, 0}}, {1, {2, 0, 0}}};
  const Trajectory reference{{0, {0, 0, 0}}, {1, {0, 1, 0}}};
  const AteResult r = EvaluateAte(estimate, reference);
  EXPECT_NEAR(r.rmse_m, 0.5, 1e-12);
  EXPECT_NEAR(r.max_m, 0.5, 1e-12);
  EXPECT_NEAR(r.alignment.yaw_rad, M_PI / 2, 1e-12);
}

TEST(Rpe, StraightLineWithScaleErrorGivesItsRatio) {
  // Reference drives 1 m per second along x; the estimate 1.1 m per second: 0.1 m/m, 0 rad/m.
  Trajectory reference, estimate;
  for (int i = 0; i <= 20; ++i) {
    reference.push_back({static_cast<double>(i), {1.0 * i, 0, 0}});
    estimate.push_back({static_cast<double>(i), {1.1 * i, 0, 0}});
  }
  const RpeResult r = EvaluateRpe(estimate, reference, 5.0);
  EXPECT_EQ(r.pairs, 16u);  // i = 0..15 reach i + 5
  EXPECT_NEAR(r.translation_m_per_m.mean, 0.1, 1e-12);
  EXPECT_NEAR(r.rotation_rad_per_m.mean, 0.0, 1e-12);
}

TEST(Rpe, HeadingDriftPerMetre) {
  // The estimate turns 0.01 rad per metre more than the reference, which drives straight.
  Trajectory reference, estimate;
  for (int i = 0; i <= 10; ++i) {
    reference.push_back({static_cast<double>(i), {1.0 * i, 0, 0}});
    grid::Pose2 e{0, 0, 0};
    for (int k = 0; k < i; ++k) e = grid::Compose(e, {1.0, 0, 0.01});
    estimate.push_back({static_cast<double>(i), e});
  }
  const RpeResult r = EvaluateRpe(estimate, reference, 2.0);
  EXPECT_NEAR(r.rotation_rad_per_m.mean, 0.01, 1e-12);
  EXPECT_THROW(EvaluateRpe(estimate, reference, 0.0), std::invalid_argument);
}

TEST(Landmarks, KabschAlignedSseAndRmse) {
  const grid::Pose2 motion{-1.0, 4.0, 2.0};
  LandmarkPositions reference{{6, {0, 0}}, {7, {4, 0}}, {8, {4, 3}}, {9, {0, 3}}};
  LandmarkPositions estimate;
  for (const auto& [id, p] : reference) estimate[id] = grid::Transform(motion, p);
  estimate[42] = {100, 100};  // not in the reference
  const LandmarkResult exact = EvaluateLandmarks(estimate, reference);
  EXPECT_EQ(exact.matched, 4u);
  EXPECT_EQ(exact.only_estimate, 1u);
  EXPECT_NEAR(exact.rmse_m, 0.0, 1e-9);
  // Two landmarks 0.1 m apart vs 0.3 m apart in the reference: aligned residuals 0.1 m each,
  // SSE 0.02 m^2, RMSE 0.1 m.
  const LandmarkResult pair = EvaluateLandmarks({{1, {0, 0}}, {2, {0.1, 0}}}, {{1, {5, 5}}, {2, {5.3, 5}}});
  EXPECT_NEAR(pair.sse_m2, 0.02, 1e-12);
  EXPECT_NEAR(pair.rmse_m, 0.1, 1e-12);
}

TEST(Landmarks, ReadsCsvAndMrclamAndNamesBadLines) {
  char dir[] = "/tmp/ddslam_landmarks_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string csv = std::string(dir) + "/l.csv", dat = std::string(dir) + "/l.dat",
                    bad = std::string(dir) + "/bad.csv";
  WriteLandmarksCsv(csv, {{3, {1.5, -2.0}}, {11, {0.25, 4.0}}});
  std::ofstream(dat) << "# Subject #    x [m]    y [m]    x std-dev [m]    y std-dev [m]\n"
                     << "6\t1.0\t2.0\t0.001\t0.001\n7\t-3.5\t0.5\t0.001\t0.001\n";
  std::ofstream(bad) << "id,x_m,y_m\n1,2,3\n2,oops,3\n";
  const auto a = ReadLandmarks(csv);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_DOUBLE_EQ(a.at(11).y_m, 4.0);
  const auto b = ReadLandmarks(dat);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_DOUBLE_EQ(b.at(7).x_m, -3.5);
  try {
    ReadLandmarks(bad);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":3: expected"), std::string::npos) << e.what();
  }
  // An id no int holds is named, not wrapped round to another landmark's.
  const std::string huge = std::string(dir) + "/huge.csv";
  std::ofstream(huge) << "id,x_m,y_m\n1,2,3\n99999999999,1,1\n";
  try {
    ReadLandmarks(huge);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(huge + ":3: landmark id out of range"), std::string::npos) << e.what();
  }
  std::system((std::string("rm -rf ") + dir).c_str());
}

}  // namespace
}  // namespace ddslam::eval

namespace ddslam::eval {
namespace {

TEST(EndError, TheEstimateIsAnchoredAtItsFirstPoseAndComparedAtItsLast) {
  // The reference drives 2 m along x from (5, 5, pi/2) in its own frame: north, then ends at (5, 7).
  const Trajectory reference{{0, {5, 5, M_PI / 2}}, {1, {5, 6, M_PI / 2}}, {2, {5, 7, M_PI / 2}}};
  // The estimate in its own frame from the origin: 2 m ahead, ending 0.1 m left and 0.05 rad turned.
  const Trajectory estimate{{0, {0, 0, 0}}, {2, {2, 0.1, 0.05}}};
  const EndErrorResult r = EvaluateEndError(estimate, reference);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.position_m, 0.1, 1e-12);  // 0.1 m to the robot's left: west of (5, 7)
  EXPECT_NEAR(r.yaw_rad, 0.05, 1e-12);
  EXPECT_FALSE(EvaluateEndError({{0, {0, 0, 0}}, {3, {2, 0, 0}}}, reference).valid);  // past the reference's end
}

TEST(HeadingDrift, EveryPosesYawErrorAfterAnchoringTheFirst) {
  const Trajectory reference{{0, {5, 5, M_PI / 2}}, {1, {5, 6, M_PI / 2}}, {2, {5, 7, M_PI / 2}}};
  // Anchored at 0 (a frame turned by pi/2); then 0.03 rad off at 1 s, 0.04 rad the other way at 2 s,
  // and a pose past the reference's end that is not compared.
  const Trajectory estimate{{0, {0, 0, 0}}, {1, {1, 0, 0.03}}, {2, {2, 0, -0.04}}, {3, {3, 0, 1.0}}};
  const HeadingDriftResult r = EvaluateHeadingDrift(estimate, reference);
  EXPECT_EQ(r.poses, 3u);
  EXPECT_NEAR(r.max_rad, 0.04, 1e-12);
  EXPECT_NEAR(r.rms_rad, std::sqrt((0.03 * 0.03 + 0.04 * 0.04) / 3), 1e-12);
  EXPECT_EQ(EvaluateHeadingDrift({{5, {0, 0, 0}}}, reference).poses, 0u) << "the reference does not span it";
}

}  // namespace
}  // namespace ddslam::eval
