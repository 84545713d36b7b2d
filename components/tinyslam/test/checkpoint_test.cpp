// tinyslam checkpoints: the state survives encoding exactly, and a damaged payload is an error.
#include "checkpoint.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/checkpoint_file.hpp"

namespace ddslam::tinyslam {
namespace {

TinySlamCheckpoint SampleState() {
  TinySlamCheckpoint s;
  s.session_start_s = 1.7e9;
  s.map_frame = "map";
  s.last_stamp_s = 42.5;
  s.pose = {1.0, -2.0, 0.5};
  s.last_odom = grid::Pose2{3.0, 4.0, -0.25};
  s.scans_inserted = 7;
  s.processed = 7;
  s.skipped = 2;
  s.rejected = 1;
  s.trajectory = {{40.0, {0.0, 0.0, 0.0}}, {42.5, {1.0, -2.0, 0.5}}};
  s.odometry_noise_scale = 3.9;
  return s;
}

grid::OccupancyGrid SampleMap() {
  grid::OccupancyGrid map(0.1, 30, 20, {-1.5, -1.0}, true, 0.0f);
  map.Observe({3, 4}, 0.95f, 0.9f, grid::CellModel::kModified);
  map.Observe({10, 5}, 0.01f, 0.6f, grid::CellModel::kModified);
  return map;
}

TEST(TinySlamCheckpoint, RoundTripsEveryField) {
  const grid::OccupancyGrid map = SampleMap();
  const TinySlamCheckpoint back = DecodeCheckpoint(EncodeCheckpoint(SampleState(), &map), "x.ckpt");
  EXPECT_EQ(back.session_start_s, 1.7e9);
  EXPECT_EQ(back.map_frame, "map");
  EXPECT_EQ(back.last_stamp_s, 42.5);
  EXPECT_EQ(back.pose.yaw_rad, 0.5);
  ASSERT_TRUE(back.last_odom.has_value());
  EXPECT_EQ(back.last_odom->x_m, 3.0);
  EXPECT_EQ(back.skipped, 2u);
  ASSERT_EQ(back.trajectory.size(), 2u);
  EXPECT_EQ(back.trajectory[1].pose.y_m, -2.0);
  ASSERT_TRUE(back.map.has_value());
  EXPECT_EQ(back.map->width(), 30);
  EXPECT_EQ(back.map->origin().x_m, -1.5);
  EXPECT_EQ(back.map->probability_cells(), map.probability_cells());
  EXPECT_EQ(back.map->count_cells(), map.count_cells());
  EXPECT_EQ(back.map->Probability({3, 4}), map.Probability({3, 4}));
  EXPECT_EQ(back.odometry_noise_scale, 3.9);
  // A checkpoint written before the scale was kept (no last field) resumes with 1.
  std::vector<uint8_t> older = EncodeCheckpoint(SampleState(), &map);
  older.resize(older.size() - sizeof(double));
  EXPECT_EQ(DecodeCheckpoint(older, "old.ckpt").odometry_noise_scale, 1.0);

  TinySlamCheckpoint empty = SampleState();
  empty.last_odom.reset();
  const TinySlamCheckpoint no_map = DecodeCheckpoint(EncodeCheckpoint(empty, nullptr), "y.ckpt");
  EXPECT_FALSE(no_map.map.has_value());
  EXPECT_FALSE(no_map.last_odom.has_value());
}

TEST(TinySlamCheckpoint, ADamagedPayloadIsAnErrorNamingTheSource) {
  const grid::OccupancyGrid map = SampleMap();
  std::vector<uint8_t> payload = EncodeCheckpoint(SampleState(), &map);
  std::vector<uint8_t> cut(payload.begin(), payload.end() - 100);
  EXPECT_THROW(
      {
        try {
          DecodeCheckpoint(cut, "robot.ckpt");
        } catch (const CheckpointError& e) {
          EXPECT_NE(std::string(e.what()).find("robot.ckpt: map"), std::string::npos) << e.what();
          throw;
        }
      },
      CheckpointError);
  // A probability outside [0, 1] (the last float of the probabilities before the counts).
  std::vector<uint8_t> bad = payload;
  const size_t counts_bytes = 8 + 600 * sizeof(uint16_t) + sizeof(double);  // and the noise scale after them
  const float two = 2.0f;
  std::memcpy(bad.data() + bad.size() - counts_bytes - sizeof(float), &two, sizeof two);
  try {
    DecodeCheckpoint(bad, "robot.ckpt");
    FAIL() << "no error";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("outside [0, 1]"), std::string::npos) << e.what();
  }
  std::vector<uint8_t> nan_scale = payload;
  const double nan = std::nan("");
  std::memcpy(nan_scale.data() + nan_scale.size() - sizeof(double), &nan, sizeof nan);
  try {
    DecodeCheckpoint(nan_scale, "robot.ckpt");
    FAIL() << "no error";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("odometry noise scale"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ddslam::tinyslam
