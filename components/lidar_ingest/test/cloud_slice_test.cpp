// A point cloud's height band to a planar scan: the nearest point per beam in the band, +Inf where
// none fell, a tilted or raised mount taken into account, organised and unorganised clouds, and
// every malformed declaration named.
#include "lidar_ingest/cloud_slice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "synthetic_cloud.hpp"

namespace ddslam::lidar_ingest {
namespace {

// The cloud as lidar_ingest sees it.
CloudView ViewOf(const testing::SyntheticCloud& cloud) {
  CloudView view;
  view.height = cloud.height;
  view.width = cloud.width();
  view.point_step = testing::SyntheticCloud::kPointStep;
  view.row_step = view.width * view.point_step;
  for (const auto& f : cloud.fields) view.fields.push_back({f.name, f.offset, f.datatype, 1});
  view.data = cloud.data.data();
  view.size = cloud.data.size();
  return view;
}

CloudSliceConfig Degrees(double step_deg) {
  CloudSliceConfig c;
  c.angle_min_rad = -M_PI;
  c.angle_increment_rad = step_deg * M_PI / 180;
  c.angle_max_rad = M_PI - c.angle_increment_rad;
  return c;
}

TEST(CloudSlice, TheNearestPointInTheBandPerBeamAndInfWhereNoneFell) {
  testing::SyntheticCloud cloud;
  cloud.Add(2.0f, 0.0f, 0.0f, 7.0f);   // ahead, in the band
  cloud.Add(3.0f, 0.0f, 0.05f, 9.0f);  // behind it in the same beam: not the nearest
  cloud.Add(1.0f, 0.0f, 0.5f);         // nearer but above the band
  cloud.Add(0.0f, 1.5f, -0.05f);       // to the left
  cloud.Add(0.0f, -0.05f, 0.0f);       // closer than range_min
  const CheckedCloud checked = CheckCloud(ViewOf(cloud));
  ASSERT_TRUE(checked.layout) << checked.problem;
  const CloudSliceConfig config = Degrees(1.0);
  const grid::LaserScan scan = SliceCloud(ViewOf(cloud), *checked.layout, Mount3{}, config);
  ASSERT_EQ(scan.ranges_m.size(), 360u);
  const size_t ahead = 180, left = 270;
  EXPECT_FLOAT_EQ(scan.ranges_m[ahead], 2.0f);
  EXPECT_FLOAT_EQ(scan.intensities[ahead], 7.0f);
  EXPECT_FLOAT_EQ(scan.ranges_m[left], 1.5f);
  size_t returns = 0;
  for (float r : scan.ranges_m) returns += std::isfinite(r) ? 1 : 0;
  EXPECT_EQ(returns, 2u);
  EXPECT_TRUE(std::isinf(scan.ranges_m[90]));
}

TEST(CloudSlice, TheMountRaisesAndTiltsThePointsIntoTheBaseFrameAndTheScanSitsAtTheSensor) {
  // The sensor 0.5 m above the base, pitched down 0.1 rad, 0.2 m ahead, turned 90 degrees left.
  Mount3 mount;
  mount.x_m = 0.2;
  mount.z_m = 0.5;
  mount.pitch_rad = 0.1;
  mount.yaw_rad = M_PI / 2;
  // A wall point 3 m ahead of the sensor at the base's height (0 in the base frame): in the sensor's
  // frame it lies along its pitched axes.
  const double forward = 3.0, up = -0.5;  // base-aligned, relative to the sensor
  const double sensor_x = std::cos(0.1) * forward - std::sin(0.1) * up;
  const double sensor_z = std::sin(0.1) * forward + std::cos(0.1) * up;
  testing::SyntheticCloud cloud;
  cloud.Add(static_cast<float>(sensor_x), 0.0f, static_cast<float>(sensor_z));
  const CheckedCloud checked = CheckCloud(ViewOf(cloud));
  ASSERT_TRUE(checked.layout);
  const grid::LaserScan scan = SliceCloud(ViewOf(cloud), *checked.layout, mount, Degrees(1.0));
  EXPECT_NEAR(scan.ranges_m[180], 3.0, 1e-5);  // ahead of the sensor, in the scan's plane
  // Unpitched, the same point is 0.3 m above the base (outside the band): nothing.
  mount.pitch_rad = 0;
  const grid::LaserScan level = SliceCloud(ViewOf(cloud), *checked.layout, mount, Degrees(1.0));
  EXPECT_TRUE(std::isinf(level.ranges_m[180]));
}

TEST(CloudSlice, AnOrganisedCloudOfSixteenRingsSlicesToItsLevelRing) {
  // 16 rings from -15 to +15 degrees, 2 degrees apart, 360 columns, in a 4 m x 4 m square room
  // around the sensor; the band keeps the rings that hit the walls within +-0.1 m of the sensor's
  // height: the level ring (at 1 degree: rings -1 and +1 reach 0.07 m at 4 m).
  const testing::SyntheticCloud cloud = testing::SquareRoomCloud(2.0, 16, -15.0, 2.0, 360);
  const CheckedCloud checked = CheckCloud(ViewOf(cloud));
  ASSERT_TRUE(checked.layout) << checked.problem;
  const grid::LaserScan scan = SliceCloud(ViewOf(cloud), *checked.layout, Mount3{}, Degrees(1.0));
  for (size_t beam = 0; beam < scan.ranges_m.size(); ++beam) {
    const double wall = testing::SquareRoomRange(2.0, -M_PI + static_cast<double>(beam) * M_PI / 180);
    ASSERT_NEAR(scan.ranges_m[beam], wall, 1e-4) << "beam " << beam;
  }
}

TEST(CloudSlice, EveryMalformedDeclarationIsNamed) {
  testing::SyntheticCloud good;
  good.Add(1, 0, 0);
  good.Add(2, 0, 0);
  const auto problem_of = [](const CloudView& view) { return CheckCloud(view).problem; };
  CloudView view = ViewOf(good);
  EXPECT_EQ(problem_of(view), "");
  CloudView no_z = view;
  no_z.fields.erase(no_z.fields.begin() + 2);
  EXPECT_EQ(problem_of(no_z), "no field 'z'");
  CloudView bad_type = view;
  bad_type.fields[2].datatype = static_cast<uint8_t>(PointType::kUint8);
  EXPECT_EQ(problem_of(bad_type), "field 'z' is UINT8: x, y and z must be FLOAT32 or FLOAT64");
  CloudView unknown_type = view;
  unknown_type.fields[3].datatype = 9;
  EXPECT_EQ(problem_of(unknown_type), "field 'intensity' has datatype 9 (1..8)");
  CloudView past_point = view;
  past_point.fields[4].offset = 17;
  EXPECT_EQ(problem_of(past_point), "field 'ring' (offset 17, UINT16 x 1) ends past point_step 18");
  CloudView short_rows = view;
  short_rows.row_step = 20;
  EXPECT_EQ(problem_of(short_rows), "row_step 20 is less than width x point_step = 36");
  CloudView short_data = view;
  short_data.size = 30;
  EXPECT_EQ(problem_of(short_data), "data holds 30 bytes, height x row_step needs 36");
  CloudView big_endian = view;
  big_endian.is_bigendian = true;
  EXPECT_EQ(problem_of(big_endian), "is_bigendian: big-endian clouds are not supported");
}

TEST(CloudSlice, PointsThatAreNotFiniteAreSkipped) {
  testing::SyntheticCloud cloud;
  cloud.Add(NAN, 0, 0);
  cloud.Add(1.0f, INFINITY, 0);
  cloud.Add(3e38f, 3e38f, 3e38f);  // finite but far beyond any range (FLOAT64 overflows are the fuzz target's)
  cloud.Add(1.0f, 0.0f, 0.0f);
  const CheckedCloud checked = CheckCloud(ViewOf(cloud));
  Mount3 tilted;
  tilted.pitch_rad = 0.01;
  tilted.roll_rad = 0.01;
  const grid::LaserScan scan = SliceCloud(ViewOf(cloud), *checked.layout, tilted, Degrees(1.0));
  size_t returns = 0;
  for (float r : scan.ranges_m) returns += std::isfinite(r) ? 1 : 0;
  EXPECT_EQ(returns, 1u);
}

}  // namespace
}  // namespace ddslam::lidar_ingest
