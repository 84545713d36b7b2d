// The micro-simulator: deterministic for a seed; the true path reaches the waypoints; laser ranges
// are the distances to the walls; sightings respect range, field of view and walls; the odometry
// drifts from the truth by the configured noise only; world-file errors name the file and key.
#include "datasets/simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "common/config.hpp"
#include "datasets/dataset.hpp"

namespace ddslam::datasets {
namespace {

// A 4 m x 4 m box with one landmark inside and one behind a short wall, a robot going back and forth.
const char* kWorld = R"(simulation:
  seed: 7
  duration_s: 20.0
  odometry_rate_hz: 10.0
  scan_rate_hz: 2.0
  landmark_rate_hz: 2.0
  robot:
    start: [1.0, 2.0, 0.0]
    waypoints: [3.0, 2.0, 1.0, 2.0]
    speed_mps: 0.5
    linear_noise_relative: 0.0
    angular_noise_relative: 0.0
    angular_bias_rad_per_m: 0.0
  laser:
    mount: [0.0, 0.0, 0.0]
    beams: 4
    fov_rad: 4.71238898038469
    range_max_m: 10.0
    range_sigma_m: 0.0
  landmark_sensor:
    range_max_m: 3.0
    fov_rad: 3.0
    range_sigma_m: 0.0
    bearing_sigma_rad: 0.0
  walls:
    box: [0.0, 0.0, 4.0, 0.0, 4.0, 4.0, 0.0, 4.0, 0.0, 0.0]
    screen: [2.5, 2.5, 2.5, 3.5]
  landmarks:
    "6": [2.0, 2.5]
    "7": [3.0, 3.0]
)";

// Writes the world to a file of this test's own (ctest runs the cases in parallel) and loads it.
SimulationConfig Load(const std::string& text, const std::string& name = "") {
  const std::string file =
      name.empty() ? std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".yaml" : name;
  const std::string path = ::testing::TempDir() + "/" + file;
  std::ofstream(path) << text;
  ConfigTree tree;
  tree.LoadFile(path);
  SimulationConfig c = LoadSimulationConfig(tree);
  tree.RejectUnknown();
  return c;
}

TEST(Simulator, ScansAreTheDistancesToTheWalls) {
  const SimulationOutput out = Simulate(Load(kWorld));
  const auto& first = std::get<LaserRecord>(out.records[1]);   // at the start pose (1, 2) facing +x
  ASSERT_EQ(first.ranges_m.size(), 4u);                        // beams at -135, -45, 45, 135 degrees
  EXPECT_NEAR(first.ranges_m[1], std::sqrt(2.0) * 2.0, 1e-5);  // to (3, 0) on the bottom wall
  EXPECT_NEAR(first.ranges_m[2], std::sqrt(2.0) * 1.5, 1e-5);  // to (2.5, 3.5), the screen's end
  EXPECT_NEAR(first.ranges_m[0], std::sqrt(2.0), 1e-5);        // to (0, 1)
  EXPECT_NEAR(first.angle_min_rad, -0.75 * M_PI, 1e-12);
}

TEST(Simulator, SightingsRespectRangeFieldOfViewAndWalls) {
  const SimulationOutput out = Simulate(Load(kWorld));
  ASSERT_EQ(out.landmarks.size(), 2u);
  const auto& first = std::get<LandmarkRecord>(out.records[2]);
  ASSERT_EQ(first.sightings.size(), 1u);  // landmark 7 is behind the screen at x = 2.5
  EXPECT_EQ(first.sightings[0].id, 6);
  EXPECT_NEAR(first.sightings[0].range_m, std::hypot(1.0, 0.5), 1e-9);
  EXPECT_NEAR(first.sightings[0].bearing_rad, std::atan2(0.5, 1.0), 1e-9);
  for (const auto& r : out.records) {
    if (const auto* l = std::get_if<LandmarkRecord>(&r)) {
      for (const auto& s : l->sightings) {
        EXPECT_LE(s.range_m, 3.0);
        EXPECT_LE(std::abs(s.bearing_rad), 1.5);
      }
    }
  }
}

TEST(Simulator, TheRobotReachesItsWaypointsAndNoiseFreeOdometryIsTheTruth) {
  const SimulationOutput out = Simulate(Load(kWorld));
  ASSERT_EQ(out.ground_truth.size(), 201u);  // 20 s at 10 Hz, both ends
  double furthest_x = 0;
  for (const auto& g : out.ground_truth) furthest_x = std::max(furthest_x, g.pose.x_m);
  EXPECT_GT(furthest_x, 2.85);  // within the tolerance of the waypoint at x = 3
  size_t k = 0;
  for (const auto& r : out.records) {
    const auto* o = std::get_if<OdometryRecord>(&r);
    if (o == nullptr) continue;
    // The odometry frame starts at the start pose: odometry = start^-1 * truth.
    const grid::Pose2 expected = grid::Between(out.ground_truth[0].pose, out.ground_truth[k].pose);
    EXPECT_NEAR(o->pose.x_m, expected.x_m, 1e-9);
    EXPECT_NEAR(o->pose.y_m, expected.y_m, 1e-9);
    EXPECT_DOUBLE_EQ(o->stamp_s, out.ground_truth[k].stamp_s);
    ++k;
  }
  EXPECT_EQ(k, out.ground_truth.size());
}

TEST(Simulator, TheSameSeedGivesTheSameDataAndNoiseMakesOdometryDrift) {
  std::string noisy = kWorld;
  noisy.replace(noisy.find("angular_bias_rad_per_m: 0.0"), 27, "angular_bias_rad_per_m: 0.1");
  const SimulationOutput a = Simulate(Load(noisy)), b = Simulate(Load(noisy));
  ASSERT_EQ(a.records.size(), b.records.size());
  const auto& last_a = std::get<OdometryRecord>(a.records[a.records.size() - 3]);
  const auto& last_b = std::get<OdometryRecord>(b.records[b.records.size() - 3]);
  EXPECT_DOUBLE_EQ(last_a.pose.yaw_rad, last_b.pose.yaw_rad);
  const grid::Pose2 truth = grid::Between(a.ground_truth.front().pose, a.ground_truth.back().pose);
  EXPECT_GT(std::abs(grid::WrapAngle(last_a.pose.yaw_rad - truth.yaw_rad)), 0.1);  // ~8 m driven x 0.1 rad/m
}

TEST(Simulator, WorldFileErrorsNameTheKey) {
  std::string odd = kWorld;
  odd.replace(odd.find("waypoints: [3.0, 2.0, 1.0, 2.0]"), 31, "waypoints: [3.0, 2.0, 1.0]");
  try {
    Load(odd, "odd.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.robot.waypoints"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("odd.yaml"), std::string::npos) << e.what();
  }
  std::string typo = kWorld;
  typo.replace(typo.find("speed_mps"), 9, "speed_mph");
  EXPECT_THROW(Load(typo, "typo.yaml"), ConfigError);  // an unknown key
  const std::string path = ::testing::TempDir() + "/detect.yaml";
  std::ofstream(path) << kWorld;
  EXPECT_EQ(DetectFormat(path), Format::kSimulation);
  const Dataset d = ReadDataset(path, Format::kSimulation);
  EXPECT_EQ(d.ground_truth.size(), 201u);
  std::ofstream(path) << "simulation:\n  duration_s: -1\n";
  EXPECT_THROW(ReadDataset(path, Format::kSimulation), DatasetError);
}

// The scans of a world in record order.
std::vector<LaserRecord> ScansOf(const SimulationOutput& out) {
  std::vector<LaserRecord> scans;
  for (const Record& r : out.records) {
    if (const auto* scan = std::get_if<LaserRecord>(&r)) scans.push_back(*scan);
  }
  return scans;
}

// The LDS-01 ROS 2 driver's conventions: a scan stamped at its last beam is the same scan a sweep
// later (records still in stamp order; a turn the end of the recording cuts is not sent), and an array filled backwards
// differs from the forward one only where the robot moved during the sweep.
TEST(Simulator, TheDriversStampAndBeamOrderAreModelled) {
  SimulationConfig c = LoadSimulationConfig([] {
    ConfigTree tree;
    const char* root = std::getenv("DDSLAM_SOURCE_DIR");
    tree.LoadFile(std::string(root != nullptr ? root : ".") + "/config/sim/room.yaml");
    return tree;
  }());
  c.duration_s = 20;
  c.laser_range_sigma_m = 0;
  c.laser_sweep_s = 0.2;
  const std::vector<LaserRecord> forward = ScansOf(Simulate(c));

  SimulationConfig late = c;
  late.laser_imperfections.stamped_at_last_beam = true;
  const SimulationOutput late_out = Simulate(late);
  const std::vector<LaserRecord> stamped_late = ScansOf(late_out);
  ASSERT_EQ(stamped_late.size() + 1, forward.size());  // the turn the recording's end cut is never sent
  ASSERT_GT(forward.size(), 50u);
  for (size_t i = 0; i < stamped_late.size(); ++i) {
    EXPECT_NEAR(stamped_late[i].stamp_s, forward[i].stamp_s + 0.2, 1e-9);
    EXPECT_EQ(stamped_late[i].ranges_m, forward[i].ranges_m);
  }
  for (size_t i = 1; i < late_out.records.size(); ++i)
    EXPECT_LE(StampOf(late_out.records[i - 1]), StampOf(late_out.records[i]));

  SimulationConfig backwards = c;
  backwards.laser_imperfections.reverse_chronological = true;
  const std::vector<LaserRecord> reversed = ScansOf(Simulate(backwards));
  size_t differ = 0;
  for (size_t i = 0; i < forward.size(); ++i) differ += reversed[i].ranges_m != forward[i].ranges_m;
  EXPECT_GT(differ, forward.size() / 2);  // the robot moves or turns in most scans
  backwards.laser_sweep_s = 0;            // no sweep: every beam at the stamp, the order does not matter
  c.laser_sweep_s = 0;
  const std::vector<LaserRecord> instant = ScansOf(Simulate(c)), instant_reversed = ScansOf(Simulate(backwards));
  for (size_t i = 0; i < instant.size(); ++i) EXPECT_EQ(instant_reversed[i].ranges_m, instant[i].ranges_m);
}

}  // namespace
}  // namespace ddslam::datasets

namespace ddslam::datasets {
namespace {

// A bundled world from config/sim, loaded as `ddslam run` loads it.
SimulationOutput SimulateBundled(const std::string& name) {
  const char* root = std::getenv("DDSLAM_SOURCE_DIR");
  ConfigTree tree;
  LoadWorldFile(tree, std::string(root != nullptr ? root : ".") + "/config/sim/" + name);
  SimulationConfig c = LoadSimulationConfig(tree);
  tree.RejectUnknown();
  return Simulate(c);
}

// The angle the robot's true path sweeps around `centre`, every pose between `min_r_m` and `max_r_m`
// from it (a test failure otherwise).
double SweptAround(const SimulationOutput& out, const grid::Point2& centre, double min_r_m, double max_r_m) {
  const auto angle_of = [&](const grid::Pose2& p) { return std::atan2(p.y_m - centre.y_m, p.x_m - centre.x_m); };
  double swept_rad = 0, last = angle_of(out.ground_truth.front().pose);
  for (const GroundTruthRecord& g : out.ground_truth) {
    const double r = std::hypot(g.pose.x_m - centre.x_m, g.pose.y_m - centre.y_m);
    EXPECT_GT(r, min_r_m) << "at " << g.stamp_s;
    EXPECT_LT(r, max_r_m) << "at " << g.stamp_s;
    swept_rad += std::remainder(angle_of(g.pose) - last, 2 * M_PI);
    last = angle_of(g.pose);
  }
  return swept_rad;
}

// The round room: the robot laps between the pillar ring (3 m from the centre) and the wall (5.5 m),
// and every 3.5 m scan sees the wall or a pillar.
TEST(BundledWorlds, TheRoundRoomKeepsTheRobotBetweenThePillarsAndTheWall) {
  const SimulationOutput out = SimulateBundled("round_room.yaml");
  ASSERT_GT(out.ground_truth.size(), 1000u);
  EXPECT_GT(std::abs(SweptAround(out, {6.0, 6.0}, 3.4, 5.2)), 2 * 2 * M_PI * 0.9);  // about two laps
  size_t scans = 0;
  for (const Record& r : out.records) {
    const auto* scan = std::get_if<LaserRecord>(&r);
    if (scan == nullptr) continue;
    ++scans;
    EXPECT_EQ(scan->ranges_m.size(), 360u);
    const auto seen = std::count_if(scan->ranges_m.begin(), scan->ranges_m.end(), [](float m) { return m < 3.5f; });
    EXPECT_GT(seen, 20) << "a scan at " << scan->stamp_s << " sees almost nothing";
  }
  EXPECT_EQ(scans, 1201u);
}

// The corridor: end to end inside its 2 m width.
TEST(BundledWorlds, TheCorridorIsDrivenEndToEndInsideItsWidth) {
  const SimulationOutput out = SimulateBundled("corridor.yaml");
  double min_x = 1e9, max_x = -1e9;
  for (const GroundTruthRecord& g : out.ground_truth) {
    ASSERT_GT(g.pose.y_m, 0.2) << "at " << g.stamp_s;
    ASSERT_LT(g.pose.y_m, 1.8) << "at " << g.stamp_s;
    min_x = std::min(min_x, g.pose.x_m);
    max_x = std::max(max_x, g.pose.x_m);
  }
  EXPECT_LT(min_x, 1.5);
  EXPECT_GT(max_x, 38.5);
}

// The gyro reads the true turn rate + its bias + noise at its own rate; the accelerometer reads g.
}  // namespace
}  // namespace ddslam::datasets

namespace ddslam::datasets {
namespace {

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

// The ring corridor's laser against what a real TurtleBot3's LDS-01 recorded in such a corridor
// (issue "real robots first"): half the beams of a scan read 0 (median 47 %, p5 32 %, p95 60 %),
// valid ranges p50 1.65 m and p95 3.2 m, 360 beams from 0 in 1 degree steps, a time_increment of
// 2.99e-5 s declared; and the robot drives one loop around the core, ending near its start.
TEST(BundledWorlds, TheRingCorridorsLaserReadsLikeTheRealLds01) {
  const SimulationOutput out = SimulateBundled("ring_corridor.yaml");
  std::vector<double> zero_fraction, valid_m;
  for (const Record& r : out.records) {
    const auto* scan = std::get_if<LaserRecord>(&r);
    if (scan == nullptr) continue;
    ASSERT_EQ(scan->ranges_m.size(), 360u);
    EXPECT_DOUBLE_EQ(scan->angle_min_rad, 0.0);
    EXPECT_NEAR(scan->angle_increment_rad, M_PI / 180, 1e-4);
    EXPECT_DOUBLE_EQ(scan->time_increment_s, 2.99e-5);
    EXPECT_DOUBLE_EQ(scan->range_min_m, 0.12);
    size_t zeros = 0;
    for (float m : scan->ranges_m) {
      ASSERT_TRUE(std::isfinite(m));  // no return reads 0, never +Inf
      if (m == 0.0f) {
        ++zeros;
      } else {
        valid_m.push_back(m);
      }
    }
    zero_fraction.push_back(static_cast<double>(zeros) / 360.0);
  }
  ASSERT_GT(zero_fraction.size(), 1000u);
  const double median_zeros = Quantile(zero_fraction, 0.5);
  std::printf("zero returns: p5 %.2f p50 %.2f p95 %.2f; valid ranges p50 %.2f m p95 %.2f m\n",
              Quantile(zero_fraction, 0.05), median_zeros, Quantile(zero_fraction, 0.95), Quantile(valid_m, 0.5),
              Quantile(valid_m, 0.95));
  EXPECT_GT(median_zeros, 0.37);
  EXPECT_LT(median_zeros, 0.57);
  EXPECT_GT(Quantile(valid_m, 0.5), 1.2);
  EXPECT_LT(Quantile(valid_m, 0.5), 2.1);
  EXPECT_GT(Quantile(valid_m, 0.95), 2.8);
  // Around the core (centre 10, 10) inside the corridor, one loop, ending within 0.5 m of the start.
  EXPECT_NEAR(SweptAround(out, {10.0, 10.0}, 5.5, 8.0), 2 * M_PI, 0.3);
  const grid::Pose2& first = out.ground_truth.front().pose;
  const grid::Pose2& end = out.ground_truth.back().pose;
  EXPECT_LT(std::hypot(end.x_m - first.x_m, end.y_m - first.y_m), 0.5);
}

// An ideal laser's world is unchanged by the imperfections' keys: the same seed, the same bytes.
TEST(Simulator, TheLaserImperfectionsDrawFromTheirOwnGenerator) {
  const SimulationOutput plain = SimulateBundled("room.yaml");
  ConfigTree tree;
  const char* root = std::getenv("DDSLAM_SOURCE_DIR");
  tree.LoadFile(std::string(root != nullptr ? root : ".") + "/config/sim/room.yaml");
  SimulationConfig c = LoadSimulationConfig(tree);
  c.laser_imperfections.spike_probability = 0.5;  // every other beam a spike
  const SimulationOutput spiked = Simulate(c);
  ASSERT_EQ(plain.records.size(), spiked.records.size());
  size_t scans = 0, changed = 0, beams = 0;
  for (size_t i = 0; i < plain.records.size(); ++i) {
    if (const auto* o = std::get_if<OdometryRecord>(&plain.records[i])) {
      EXPECT_EQ(o->pose.x_m, std::get<OdometryRecord>(spiked.records[i]).pose.x_m);  // same odometry noise
    }
    const auto* a = std::get_if<LaserRecord>(&plain.records[i]);
    if (a == nullptr) continue;
    const auto& b = std::get<LaserRecord>(spiked.records[i]);
    ++scans;
    for (size_t k = 0; k < a->ranges_m.size(); ++k, ++beams) changed += a->ranges_m[k] != b.ranges_m[k];
  }
  ASSERT_GT(scans, 100u);
  EXPECT_NEAR(static_cast<double>(changed) / static_cast<double>(beams), 0.5, 0.02);
}

// The gyro reads the true turn rate + its bias + noise at its own rate; the accelerometer reads g.
TEST(Simulator, TheImuReadsTheTrueTurnRatePlusItsBias) {
  SimulationConfig c = Load(kWorld);
  c.imu.rate_hz = 50;
  c.imu.gyro_sigma_radps = 0.0;
  c.imu.gyro_bias_radps = 0.02;
  c.imu.gyro_bias_walk_radps_per_sqrt_s = 0.0;
  c.imu.accel_sigma_mps2 = 0.0;
  c.turn_rate_radps = 0.5;
  const SimulationOutput out = Simulate(c);
  std::vector<ImuRecord> imu;
  for (const Record& r : out.records)
    if (const auto* s = std::get_if<ImuRecord>(&r)) imu.push_back(*s);
  ASSERT_EQ(imu.size(), static_cast<size_t>(20.0 * 50 + 0.5 + 5));  // 50 Hz to the last step's end (0.1 s)
  for (size_t i = 1; i < imu.size(); ++i) ASSERT_NEAR(imu[i].stamp_s - imu[i - 1].stamp_s, 0.02, 1e-9);
  // The heading the gyro integrates, bias removed, is the truth's (turns of 0.5 rad/s at most).
  double heading = c.start.yaw_rad;
  for (size_t i = 0; i + 1 < imu.size() && imu[i + 1].stamp_s <= out.ground_truth.back().stamp_s; ++i)
    heading += (imu[i].angular_velocity_z_radps - 0.02) * 0.02;
  EXPECT_NEAR(grid::WrapAngle(heading - out.ground_truth.back().pose.yaw_rad), 0.0, 0.02);
  for (const ImuRecord& s : imu) {
    ASSERT_LE(std::abs(s.angular_velocity_z_radps - 0.02), 0.5 + 1e-9);
    ASSERT_DOUBLE_EQ(s.accel_z_mps2, 9.80665);
  }
  EXPECT_TRUE(std::is_sorted(out.records.begin(), out.records.end(),
                             [](const Record& a, const Record& b) { return StampOf(a) < StampOf(b); }));
}

// A slipping base's odometry turns more than the robot, the gyro does not; a world without the
// IMU, the slip or the stops keeps every number it had (room.yaml's figures are measured on it).
TEST(Simulator, SlippingWheelsMisreportTheTurnAndTheIdealWorldIsUnchanged) {
  SimulationConfig c = Load(kWorld);
  const SimulationOutput plain = Simulate(c);
  c.slip.turn_slip_relative = 0.2;
  const SimulationOutput slipping = Simulate(c);
  ASSERT_EQ(plain.records.size(), slipping.records.size());
  // The robot turns around at each end (pi each time): the wheels say 20 % more.
  const auto last_odometry = [](const SimulationOutput& out) {
    for (auto it = out.records.rbegin(); it != out.records.rend(); ++it)
      if (const auto* o = std::get_if<OdometryRecord>(&*it)) return o->pose;
    return grid::Pose2{};
  };
  const double turned = grid::WrapAngle(last_odometry(slipping).yaw_rad - last_odometry(plain).yaw_rad);
  EXPECT_GT(std::abs(turned), 0.2) << "the slip's extra turn shows in the heading";
  c.slip = WheelSlip{};
  c.imu.rate_hz = 100;
  const SimulationOutput with_imu = Simulate(c);
  size_t i = 0;
  for (const Record& r : with_imu.records) {
    if (std::holds_alternative<ImuRecord>(r)) continue;
    ASSERT_LT(i, plain.records.size());
    if (const auto* o = std::get_if<OdometryRecord>(&r)) {
      ASSERT_EQ(o->pose.x_m, std::get<OdometryRecord>(plain.records[i]).pose.x_m) << "an IMU changes nothing else";
    }
    ++i;
  }
  EXPECT_EQ(i, plain.records.size());
}

TEST(Simulator, TheRobotStandsStillAtTheStartAndAtEachWaypoint) {
  SimulationConfig c = Load(kWorld);
  c.still_at_start_s = 2.0;
  c.pause_at_waypoint_s = 1.0;
  const SimulationOutput out = Simulate(c);
  const auto moved = [&out](size_t i) {
    const grid::Pose2 &a = out.ground_truth[i - 1].pose, &b = out.ground_truth[i].pose;
    return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) > 1e-12 || std::abs(b.yaw_rad - a.yaw_rad) > 1e-12;
  };
  for (size_t i = 1; i <= 20; ++i) ASSERT_FALSE(moved(i)) << "still for the first 2 s (10 Hz), step " << i;
  EXPECT_TRUE(moved(21));
  size_t still_runs = 0, run = 0;  // stretches of 10 still steps (1 s) after the start
  for (size_t i = 22; i < out.ground_truth.size(); ++i) {
    run = moved(i) ? 0 : run + 1;
    still_runs += run == 10;
  }
  EXPECT_GE(still_runs, 2u) << "a pause at each waypoint reached";
}

TEST(Simulator, AWorldExtendsAnotherAndReplacesItsKeys) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/base_world.yaml") << kWorld;
  std::ofstream(dir + "/imu_world.yaml")
      << "extends: base_world.yaml\nsimulation:\n  seed: 9\n  imu:\n    rate_hz: 40\n";
  ConfigTree tree;
  LoadWorldFile(tree, dir + "/imu_world.yaml");
  const SimulationConfig c = LoadSimulationConfig(tree);
  tree.RejectUnknown();
  EXPECT_EQ(c.seed, 9u);
  EXPECT_EQ(c.imu.rate_hz, 40.0);
  EXPECT_EQ(c.landmarks.size(), 2u) << "the base world's keys";
  EXPECT_TRUE(IsSimulationWorld(dir + "/imu_world.yaml"));
  std::ofstream(dir + "/loop_world.yaml") << "extends: loop_world.yaml\nsimulation:\n  seed: 1\n";
  ConfigTree loop;
  try {
    LoadWorldFile(loop, dir + "/loop_world.yaml");
    FAIL() << "a world extending itself loads";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("loop_world.yaml:1: extends: more than 8 worlds deep"), std::string::npos)
        << e.what();
  }
  std::ofstream(dir + "/orphan_world.yaml") << "extends: no_such_world.yaml\n";
  ConfigTree orphan;
  EXPECT_THROW(LoadWorldFile(orphan, dir + "/orphan_world.yaml"), ConfigError);
}

// A team world: each entry of simulation.robots is one robot's own keys over the world's.
TEST(Simulator, ATeamWorldGivesEachRobotItsOwnKeysAndSeed) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/solo_world.yaml") << kWorld;
  std::ofstream(dir + "/team_world.yaml") << "extends: solo_world.yaml\nsimulation:\n  robots:\n    - seed: 4\n"
                                             "    - seed: 5\n      start: [3.0, 3.0, 3.1416]\n"
                                             "      waypoints: [1.0, 3.0]\n";
  const auto robot = [&](int n) {
    ConfigTree tree;
    LoadWorldFile(tree, dir + "/team_world.yaml");
    EXPECT_EQ(SimulatedRobotCount(tree), 2);
    SelectSimulatedRobot(tree, n);
    const SimulationConfig c = LoadSimulationConfig(tree);
    tree.RejectUnknown();
    return c;
  };
  const SimulationConfig first = robot(1), second = robot(2);
  EXPECT_EQ(first.seed, 4u);
  EXPECT_EQ(first.start.x_m, 1.0) << "the world's start";
  EXPECT_EQ(second.seed, 5u);
  EXPECT_EQ(second.start.x_m, 3.0);
  EXPECT_NEAR(second.start.yaw_rad, 3.1416, 1e-12);
  ASSERT_EQ(second.waypoints.size(), 1u);
  EXPECT_EQ(second.walls.size(), first.walls.size()) << "one world";
  const Dataset one = ReadDataset(dir + "/team_world.yaml", Format::kSimulation, DatasetOptions{2});
  ASSERT_FALSE(one.ground_truth.empty());
  EXPECT_NEAR(one.ground_truth.front().pose.x_m, 3.0, 1e-9);
  // A robot the world does not have, an entry that is not a map, a key no robot has: each by name.
  const auto error_of = [&](const std::string& text, int n) -> std::string {
    std::ofstream(dir + "/bad_team.yaml") << "extends: solo_world.yaml\nsimulation:\n  robots:\n" << text;
    try {
      ConfigTree tree;
      LoadWorldFile(tree, dir + "/bad_team.yaml");
      SelectSimulatedRobot(tree, n);
      LoadSimulationConfig(tree);
      tree.RejectUnknown();
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("    - seed: 1\n", 3).find("bad_team.yaml:4: robot 3 asked, the world has 1 robot"),
            std::string::npos)
      << error_of("    - seed: 1\n", 3);
  EXPECT_NE(error_of("    - 7\n", 1).find("robots[1]: expected a map of robot keys"), std::string::npos)
      << error_of("    - 7\n", 1);
  EXPECT_NE(error_of("    - speed_mph: 1\n", 1).find("simulation.robot.speed_mph"), std::string::npos)
      << error_of("    - speed_mph: 1\n", 1);
  EXPECT_THROW(ReadDataset(dir + "/solo_world.yaml", Format::kSimulation, DatasetOptions{2}), DatasetError);
}

}  // namespace
}  // namespace ddslam::datasets
