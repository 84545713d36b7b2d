// Localization on a fixed map: a saved map of the room (trinary cells, as map_server writes them),
// the robot driven around it with drifting odometry, started from a wrong pose, from no pose, and
// kidnapped mid-run. The map never changes.
#include "tinyslam/localization.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "synthetic_world.hpp"
#include "tinyslam/scan_inserter.hpp"

namespace ddslam::tinyslam {
namespace {

constexpr double kFovRad = 2 * M_PI * 359 / 360;

// A world mapped from exact poses at 0.05 m cells (`width` x `height` from (-0.5, -0.5)) and saved
// as a trinary map (100 occupied, 0 free, -1 unknown), as `ddslam map save` writes it.
grid::OccupancyMap SavedMap(const testing::SyntheticWorld& world, int width, int height,
                            const std::vector<grid::Pose2>& mapped_from) {
  MapConfig config;
  grid::OccupancyGrid grid(0.05, width, height, {-0.5, -0.5}, false, 0.0f);
  for (const grid::Pose2& p : mapped_from) {
    const Scan scan = world.ScanFrom(p, 360, kFovRad, 12.0);
    ScanInserter(config).Insert(grid, p, scan, UsableReturns(scan), 0.9f);
  }
  grid::OccupancyMap map;
  map.resolution_m = grid.resolution_m();
  map.width = grid.width();
  map.height = grid.height();
  map.origin = {grid.origin().x_m, grid.origin().y_m, 0.0};
  for (const int8_t v : grid.ToOccupancyData()) map.data.push_back(v < 0 ? -1 : v >= 65 ? 100 : v <= 19 ? 0 : -1);
  return map;
}

grid::OccupancyMap SavedRoomMap(const testing::SyntheticWorld& world) {
  return SavedMap(world, 180, 140,
                  {{3.0, 2.5, 0.3}, {5.0, 3.5, 2.0}, {2.0, 4.0, -1.0}, {6.5, 1.0, 1.5}, {1.0, 1.0, 0.0}});
}

// Two closed 4.8 m x 3.6 m rooms side by side (0.2 m cells), alike in their east halves (a pillar and
// an L-shaped wall); only the west one has a 1.8 m wall across its west half. Looking east, a robot
// cannot tell which room it is in.
testing::SyntheticWorld TwinRooms() {
  constexpr int kCols = 51, kRows = 20;
  std::vector<std::string> rows(kRows, std::string(kCols, '.'));
  const auto wall = [&](int col, int row_from_bottom) {
    rows[static_cast<size_t>(kRows - 1 - row_from_bottom)][static_cast<size_t>(col)] = '#';
  };
  for (int c = 0; c < kCols; ++c) wall(c, 0), wall(c, kRows - 1);
  for (int r = 0; r < kRows; ++r) wall(0, r), wall(25, r), wall(50, r);
  for (const int room : {0, 25}) {
    for (int c = 18; c <= 19; ++c) wall(room + c, 12), wall(room + c, 13);  // the pillar
    for (int c = 15; c <= 20; ++c) wall(room + c, 4);                       // the L
    for (int r = 5; r <= 7; ++r) wall(room + 20, r);
  }
  for (int r = 4; r <= 12; ++r) wall(5, r);  // the west room's own wall
  return testing::SyntheticWorld(rows, 0.2);
}

// The twin rooms mapped from eight poses across both, as the localizer matches the map.
grid::OccupancyGrid TwinRoomsMatchGrid(const testing::SyntheticWorld& world) {
  return MatchGridFromMap(SavedMap(world, 215, 90,
                                   {{2.6, 1.9, 0.0},
                                    {1.0, 3.0, 0.0},
                                    {7.6, 1.9, 0.0},
                                    {6.0, 3.0, 0.0},
                                    {4.6, 0.6, 2.0},
                                    {9.6, 0.6, 2.0},
                                    {0.6, 0.6, 1.0},
                                    {5.6, 0.6, 1.0}}),
                          0.0f, LocalizationConfig{}.map_blur_sigma_cells * 0.05);
}

// Twice around an ellipse through the room, facing along it.
std::vector<grid::Pose2> EllipsePath(const testing::SyntheticWorld& world) {
  std::vector<grid::Pose2> path;
  for (int i = 0; i < 240; ++i) {
    const double t = 2 * M_PI * i / 120;
    const grid::Pose2 p{4.3 + 2.0 * std::cos(t), 2.7 + 0.9 * std::sin(t),
                        std::atan2(0.9 * std::cos(t), -2.0 * std::sin(t))};
    EXPECT_FALSE(world.Occupied(static_cast<int>(p.x_m / world.cell_m()), static_cast<int>(p.y_m / world.cell_m())));
    path.push_back(p);
  }
  return path;
}

// Odometry from the true steps, 3 % too long and turning 0.5 degrees per metre too far, starting at 0.
std::vector<grid::Pose2> DriftedOdometry(const std::vector<grid::Pose2>& path) {
  std::vector<grid::Pose2> odometry{grid::Pose2{}};
  for (size_t i = 1; i < path.size(); ++i) {
    const grid::Pose2 step = grid::Between(path[i - 1], path[i]);
    const double d = std::hypot(step.x_m, step.y_m);
    odometry.push_back(
        grid::Compose(odometry.back(), {step.x_m * 1.03, step.y_m * 1.03, step.yaw_rad + 0.5 * M_PI / 180 * d}));
  }
  return odometry;
}

// The saved map as the localizer matches it (the default blur).
grid::OccupancyGrid RoomMatchGrid(const testing::SyntheticWorld& world) {
  return MatchGridFromMap(SavedRoomMap(world), 0.0f, LocalizationConfig{}.map_blur_sigma_cells * 0.05);
}

double PositionError(const grid::Pose2& a, const grid::Pose2& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

struct Drive {
  std::vector<Localizer::Update> updates;
  double max_error_m = 0;  // over the scans with a pose, from the first one on
  size_t localized = 0;
};

// Drives `localizer` along `truth` with `odometry`; the laser on the robot's centre.
Drive DriveAlong(Localizer& localizer, const testing::SyntheticWorld& world, const std::vector<grid::Pose2>& truth,
                 const std::vector<grid::Pose2>& odometry, size_t first_judged = 0) {
  Drive drive;
  for (size_t i = 0; i < truth.size(); ++i) {
    const Scan scan = world.ScanFrom(truth[i], 360, kFovRad, 8.0);
    drive.updates.push_back(localizer.AddScan(scan, odometry[i]));
    const Localizer::Update& u = drive.updates.back();
    EXPECT_TRUE(u.accepted) << u.rejection;
    if (!u.localized) continue;
    ++drive.localized;
    if (i >= first_judged) drive.max_error_m = std::max(drive.max_error_m, PositionError(u.pose, truth[i]));
  }
  return drive;
}

TinySlamConfig Config() {
  TinySlamConfig config;
  config.map.resolution_m = 0.05;
  return config;
}

TEST(MatchGridFromMap, KeepsValuesAndUnknownsAndRefusesWhatItCannotUse) {
  grid::OccupancyMap map;
  map.resolution_m = 0.1;
  map.width = 3;
  map.height = 2;
  map.origin = {-1.0, 2.0, 0.0};
  map.data = {0, 100, -1, 50, 0, 100};
  const grid::OccupancyGrid g = MatchGridFromMap(map, 0.0f);
  EXPECT_DOUBLE_EQ(g.resolution_m(), 0.1);
  EXPECT_DOUBLE_EQ(g.origin().x_m, -1.0);
  EXPECT_FLOAT_EQ(g.MatchValue({1, 0}), 1.0f);
  EXPECT_FLOAT_EQ(g.MatchValue({0, 1}), 0.5f);
  EXPECT_EQ(g.Count({2, 0}), 0);  // unknown
  EXPECT_FLOAT_EQ(g.MatchValue({2, 0}), 0.0f);
  EXPECT_FALSE(g.growable());
  EXPECT_EQ(g.ToOccupancyData(), map.data);

  grid::OccupancyMap rotated = map;
  rotated.origin.yaw_rad = 0.1;
  EXPECT_THROW(MatchGridFromMap(rotated, 0.0f), std::invalid_argument);
  grid::OccupancyMap short_data = map;
  short_data.data.pop_back();
  EXPECT_THROW(MatchGridFromMap(short_data, 0.0f), std::invalid_argument);
  grid::OccupancyMap bad_value = map;
  bad_value.data[0] = 101;
  EXPECT_THROW(MatchGridFromMap(bad_value, 0.0f), std::invalid_argument);
}

TEST(Localizer, RecoversFromAnInitialPose2MetresAnd90DegreesOffAndTracksDriftingOdometry) {
  const auto world = testing::Room();
  const grid::OccupancyGrid map = RoomMatchGrid(world);
  Localizer localizer(Config(), map);
  const std::vector<grid::Pose2> truth = EllipsePath(world);
  const grid::Pose2 wrong{truth[0].x_m - 2.0, truth[0].y_m, truth[0].yaw_rad + M_PI / 2};
  ASSERT_FALSE(world.Occupied(static_cast<int>(wrong.x_m / 0.2), static_cast<int>(wrong.y_m / 0.2)));
  localizer.SetInitialPose(wrong, Eigen::Matrix3d::Zero());
  const Drive drive = DriveAlong(localizer, world, truth, DriftedOdometry(truth));
  // Not found near the wrong pose: found on the whole map at the first scan, confirmed, kept.
  ASSERT_TRUE(drive.updates[0].relocalised);
  EXPECT_LT(PositionError(drive.updates[0].pose, truth[0]), 0.05);
  EXPECT_EQ(drive.updates[0].state, LocalizationState::kRelocalised);
  EXPECT_EQ(drive.updates[10].state, LocalizationState::kTracking);
  EXPECT_EQ(drive.localized, truth.size());
  EXPECT_EQ(localizer.relocalisations(), 1u);
  EXPECT_EQ(localizer.losses(), 0u);
  EXPECT_LT(drive.max_error_m, 0.05);
  // The odometry alone ends far from the truth: the map did the work.
  const std::vector<grid::Pose2> odometry = DriftedOdometry(truth);
  const grid::Pose2 dead_reckoned = grid::Compose(truth[0], odometry.back());
  EXPECT_GT(PositionError(dead_reckoned, truth.back()), 0.3);
  // Nothing was inserted.
  EXPECT_EQ(localizer.map().probability_cells(), map.probability_cells());
  EXPECT_EQ(localizer.map().count_cells(), map.count_cells());
}

TEST(Localizer, WithoutAnInitialPoseSearchesTheWholeMapAtTheFirstScan) {
  const auto world = testing::Room();
  Localizer localizer(Config(), RoomMatchGrid(world));
  EXPECT_EQ(localizer.state(), LocalizationState::kLost);
  std::vector<grid::Pose2> truth = EllipsePath(world);
  truth.resize(40);
  const Drive drive = DriveAlong(localizer, world, truth, DriftedOdometry(truth));
  EXPECT_TRUE(drive.updates[0].relocalised);
  EXPECT_EQ(drive.localized, 40u);
  EXPECT_LT(drive.max_error_m, 0.05);
}

TEST(Localizer, AnInitialPoseNearTheTruthIsRefinedWithinItsCovariance) {
  const auto world = testing::Room();
  Localizer localizer(Config(), RoomMatchGrid(world));
  const std::vector<grid::Pose2> truth = EllipsePath(world);
  const grid::Pose2 near{truth[0].x_m + 0.4, truth[0].y_m - 0.3, truth[0].yaw_rad + 0.2};
  localizer.SetInitialPose(near, Eigen::Vector3d(0.25, 0.25, 0.04).asDiagonal());
  const Localizer::Update u = localizer.AddScan(world.ScanFrom(truth[0], 360, kFovRad, 8.0), grid::Pose2{});
  ASSERT_TRUE(u.relocalised);
  EXPECT_LT(PositionError(u.pose, truth[0]), 0.05);
  EXPECT_LT(std::abs(grid::WrapAngle(u.pose.yaw_rad - truth[0].yaw_rad)), 0.02);
  EXPECT_GT(u.covariance(0, 0), 0.0);
}

TEST(Localizer, AKidnappedRobotIsLostThenRelocalised) {
  const auto world = testing::Room();
  TinySlamConfig config = Config();
  Localizer localizer(config, RoomMatchGrid(world));
  const std::vector<grid::Pose2> truth = EllipsePath(world);
  // After scan 59 the robot is carried 40 scans further along the ellipse; its odometry notices
  // nothing (it goes on from scan 59 by the steps after the jump).
  std::vector<grid::Pose2> carried(truth.begin(), truth.begin() + 60);
  carried.insert(carried.end(), truth.begin() + 100, truth.end());
  std::vector<grid::Pose2> carried_odometry = DriftedOdometry(carried);
  for (size_t i = 60; i < carried.size(); ++i) {
    carried_odometry[i] = grid::Compose(carried_odometry[59], grid::Between(carried[60], carried[i]));
  }
  const Drive drive = DriveAlong(localizer, world, carried, carried_odometry);
  ASSERT_GE(localizer.losses(), 1u);
  EXPECT_EQ(localizer.relocalisations(), 2u);
  // Lost within lost_after_scans of the kidnapping, found again at once (a search every scan while lost).
  size_t lost_at = 0;
  for (size_t i = 60; i < drive.updates.size(); ++i) {
    if (!drive.updates[i].localized) {
      lost_at = i;
      break;
    }
  }
  ASSERT_GT(lost_at, 0u);
  EXPECT_LE(lost_at, 60u + static_cast<size_t>(config.localization.lost_after_scans));
  EXPECT_TRUE(drive.updates[lost_at + 1].relocalised);
  for (size_t i = lost_at + 1; i < drive.updates.size(); ++i) {
    ASSERT_TRUE(drive.updates[i].localized) << "scan " << i;
    EXPECT_LT(PositionError(drive.updates[i].pose, carried[i]), 0.05) << "scan " << i;
  }
}

// One odometry step 0.6 m and 25 degrees wrong (a wheel slip, or a turn between scans seconds apart):
// the matcher's walk stays in its basin around the wrong prediction, the search of the window around
// it finds the pose at that scan. Without the search the tracker is lost.
TEST(Localizer, APoorMatchAfterABadOdometryStepIsSearchedAroundThePrediction) {
  const auto world = testing::Room();
  const std::vector<grid::Pose2> truth = EllipsePath(world);
  std::vector<grid::Pose2> odometry = DriftedOdometry(truth);
  const grid::Pose2 at_59 = odometry[59];
  for (size_t i = 60; i < odometry.size(); ++i) {
    odometry[i] = grid::Compose(grid::Compose(at_59, {0.6, 0.0, 0.44}), grid::Between(at_59, odometry[i]));
  }
  for (const bool search : {true, false}) {
    TinySlamConfig config = Config();
    config.localization.poor_match_search = search;
    Localizer localizer(config, RoomMatchGrid(world));
    localizer.SetInitialPose(truth[0], Eigen::Matrix3d::Zero());
    const Drive drive = DriveAlong(localizer, world, truth, odometry);
    std::printf(
        "poor-match search %s: %zu of %zu scans localized, %zu losses, %zu matches replaced, max error %.3f m\n",
        search ? "on" : "off", drive.localized, truth.size(), localizer.losses(), localizer.recovered_matches(),
        drive.max_error_m);
    if (search) {
      EXPECT_EQ(drive.localized, truth.size());
      EXPECT_EQ(localizer.losses(), 0u);
      EXPECT_GE(localizer.recovered_matches(), 1u);
      EXPECT_LT(drive.max_error_m, 0.05);
    } else {
      EXPECT_GE(localizer.losses() + (drive.max_error_m > 0.3 ? 1 : 0), 1u)
          << "the matcher alone took the bad step: the case tests nothing";
    }
  }
}

// A featureless corridor 30 m long and 2 m wide, its ends beyond the laser's 8 m: a scan fixes the
// robot across the corridor and in heading, and says nothing about where along it. One odometry
// step 0.5 m sideways and 20 degrees wrong defeats the matcher; the search around the prediction
// fits every place along the corridor in its window about equally, so its pose is taken as a match
// and weighed against the odometry, which pulls the position along the corridor back toward the
// odometry's (exact here). Measured: 0.12 m off along it at worst; 0.23 m with the searched pose
// taken as it is (its best lay 0.23 m ahead).
TEST(Localizer, ASearchedPoseAlongAFeaturelessCorridorKeepsTheOdometrysPositionAlongIt) {
  constexpr int kCols = 150, kRows = 12;  // 0.2 m cells
  std::vector<std::string> rows(kRows, std::string(kCols, '.'));
  for (int c = 0; c < kCols; ++c) rows[0][static_cast<size_t>(c)] = rows[kRows - 1][static_cast<size_t>(c)] = '#';
  for (int r = 0; r < kRows; ++r) rows[static_cast<size_t>(r)][0] = rows[static_cast<size_t>(r)][kCols - 1] = '#';
  const testing::SyntheticWorld world(rows, 0.2);
  std::vector<grid::Pose2> mapped, truth;
  for (double x = 1.0; x < 29.5; x += 1.0) mapped.push_back({x, 1.2, 0.0});
  for (int i = 0; i < 32; ++i) truth.push_back({11.0 + 0.25 * i, 1.2, 0.0});
  std::vector<grid::Pose2> odometry = truth;
  for (size_t i = 16; i < odometry.size(); ++i) {
    odometry[i] = grid::Compose(grid::Compose(truth[15], {0.25, 0.5, 0.35}), grid::Between(truth[16], truth[i]));
  }
  const grid::OccupancyGrid map =
      MatchGridFromMap(SavedMap(world, 620, 60, mapped), 0.0f, LocalizationConfig{}.map_blur_sigma_cells * 0.05);
  TinySlamConfig config = Config();
  Localizer localizer(config, map);
  localizer.SetInitialPose(truth[0], Eigen::Matrix3d::Zero());
  const Drive drive = DriveAlong(localizer, world, truth, odometry);
  double worst_along_m = 0, worst_across_m = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (!drive.updates[i].localized) continue;
    worst_along_m = std::max(worst_along_m, std::abs(drive.updates[i].pose.x_m - truth[i].x_m));
    worst_across_m = std::max(worst_across_m, std::abs(drive.updates[i].pose.y_m - truth[i].y_m));
  }
  std::printf("corridor: %zu of %zu localized, %zu matches replaced by the search, worst along %.3f m, across %.3f m\n",
              drive.localized, truth.size(), localizer.recovered_matches(), worst_along_m, worst_across_m);
  EXPECT_GE(localizer.recovered_matches(), 1u);  // the bad step did defeat the matcher
  EXPECT_EQ(drive.localized, truth.size());
  EXPECT_LT(worst_across_m, 0.05);
  EXPECT_LT(worst_along_m, 0.15);
}

// The robot wakes up in the west twin room looking east, then turns round on the spot: a 180-degree
// scan (Intel's laser) sees the room's east half only, which both rooms share. The whole-map search
// keeps both rooms as hypotheses, and no pose is given until the west wall comes into view and tells
// them apart; from then on the pose is the true one. (Measured: 4 hypotheses, then 2 from scan 7, the
// west room alone from scan 24; with `hypotheses: 1` the search's best is the east room.)
TEST(Localizer, TwinRoomsStayHypothesesUntilAScanTellsThemApart) {
  const testing::SyntheticWorld world = TwinRooms();
  const grid::OccupancyGrid map = TwinRoomsMatchGrid(world);
  Localizer localizer(Config(), map);
  std::vector<grid::Pose2> truth;
  for (int i = 0; i < 60; ++i) truth.push_back({2.6, 1.9, grid::WrapAngle(i * M_PI / 30)});  // 6 degrees a scan
  size_t first_localized = truth.size();
  for (size_t i = 0; i < truth.size(); ++i) {
    const Localizer::Update u = localizer.AddScan(world.ScanFrom(truth[i], 181, M_PI, 8.0), truth[i]);
    ASSERT_TRUE(u.accepted) << u.rejection;
    if (i == 0) {
      // Both rooms fit the first scan: a single best pose would have been a guess.
      EXPECT_GE(u.hypotheses, 2u);
      EXPECT_FALSE(u.localized);
    }
    if (!u.localized) continue;
    first_localized = std::min(first_localized, i);
    EXPECT_LT(PositionError(u.pose, truth[i]), 0.1) << "scan " << i;  // never the twin room
    EXPECT_LT(std::abs(grid::WrapAngle(u.pose.yaw_rad - truth[i].yaw_rad)), 0.05) << "scan " << i;
  }
  // Facing east (the first 10 scans, within 60 degrees of east) the rooms look alike: no pose.
  EXPECT_GE(first_localized, 10u);
  EXPECT_LT(first_localized, 45u);
  EXPECT_EQ(localizer.state(), LocalizationState::kTracking);
  EXPECT_EQ(localizer.relocalisations(), 1u);
  EXPECT_EQ(localizer.losses(), 0u);
}

// Tracked in the west twin room looking east (from an initial pose), the robot stands still while
// its laser reads garbage (returns at random ranges) until it is lost; then the view east, which both
// rooms share, comes back. The pose dead-reckoned since the loss (here exact) is searched as well as
// the whole map: it fits as well as the twin room 5 m east, so it is taken at once. Without it the
// rooms stay two hypotheses and no pose is given while the robot looks east.
TEST(Localizer, LostInPlaceTheDeadReckonedPoseWinsOverAPlaceThatLooksTheSame) {
  const testing::SyntheticWorld world = TwinRooms();
  const grid::OccupancyGrid map = TwinRoomsMatchGrid(world);
  const TinySlamConfig config = Config();
  Localizer localizer(config, map);
  const grid::Pose2 truth{2.6, 1.9, 0.0};
  localizer.SetInitialPose(truth, Eigen::Matrix3d::Zero());
  const Scan clear = world.ScanFrom(truth, 181, M_PI, 8.0);
  Scan blocked = clear;  // returns at random ranges: fits nowhere
  std::mt19937 random(7);
  std::uniform_real_distribution<float> range_m(0.3f, 7.5f);
  for (float& r : blocked.ranges_m) r = range_m(random);
  const size_t blocked_from = 10,
               blocked_to = blocked_from + 2 * static_cast<size_t>(config.localization.lost_after_scans);
  size_t lost_at = 0, found_again_at = 0;
  for (size_t i = 0; i < 40; ++i) {
    const bool is_blocked = i >= blocked_from && i < blocked_to;
    const Localizer::Update u = localizer.AddScan(is_blocked ? blocked : clear, truth);
    ASSERT_TRUE(u.accepted) << u.rejection;
    if (i < blocked_from) {
      EXPECT_TRUE(u.localized) << "scan " << i;
    }
    if (!u.localized && lost_at == 0) lost_at = i;
    if (u.localized && lost_at > 0 && found_again_at == 0) found_again_at = i;
    if (u.localized && !is_blocked) {
      EXPECT_LT(PositionError(u.pose, truth), 0.1) << "scan " << i;  // never the twin room
    }
  }
  ASSERT_GT(lost_at, 0u) << "the blocked laser did not lose the tracking: the case tests nothing";
  EXPECT_LE(lost_at, blocked_from + static_cast<size_t>(config.localization.lost_after_scans));
  EXPECT_EQ(found_again_at, blocked_to);  // at the first clear scan
  EXPECT_EQ(localizer.state(), LocalizationState::kTracking);
  EXPECT_EQ(localizer.losses(), 1u);
}

TEST(LocalizationState, NamesAreTheStatusStrings) {
  EXPECT_STREQ(LocalizationStateName(LocalizationState::kLost), "lost");
  EXPECT_STREQ(LocalizationStateName(LocalizationState::kRelocalised), "relocalised");
  EXPECT_STREQ(LocalizationStateName(LocalizationState::kTracking), "tracking");
}

TEST(LocalizationConfig, BadValuesNameTheirKey) {
  TinySlamConfig config;
  config.localization.lost_after_scans = 0;
  try {
    config.Validate();
    FAIL() << "accepted lost_after_scans 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("localization.lost_after_scans"), std::string::npos) << e.what();
  }
  config = TinySlamConfig{};
  config.localization.relocalise_min_score = 1.0;
  EXPECT_THROW(config.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace ddslam::tinyslam
