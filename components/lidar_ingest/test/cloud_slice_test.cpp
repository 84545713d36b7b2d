// A point cloud's height band to a planar scan: the nearest point per beam in the band, +Inf where
// none fell, a tilted or raised mount taken into account, organised and unorganised clouds, and
// every malformed declaration named.
#include "lidar_ingest/cloud_slice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace ddslam::lidar_ingest {
namespace {

constexpr uint8_t kFloat32 = static_cast<uint8_t>(PointType::kFloat32);

// x y z intensity (float32) and ring (uint16), 18 bytes a point, as a Velodyne driver lays them out.
struct CloudBuilder {
  uint32_t height = 1;
  std::vector<uint8_t> data;
  std::vector<CloudField> fields{{"x", 0, kFloat32, 1},
                                 {"y", 4, kFloat32, 1},
                                 {"z", 8, kFloat32, 1},
                                 {"intensity", 12, kFloat32, 1},
                                 {"ring", 16, static_cast<uint8_t>(PointType::kUint16), 1}};
  static constexpr uint32_t kStep = 18;

  void Add(float x, float y, float z, float intensity = 1.0f, uint16_t ring = 0) {
    const size_t at = data.size();
    data.resize(at + kStep);
    std::memcpy(&data[at], &x, 4);
    std::memcpy(&data[at + 4], &y, 4);
    std::memcpy(&data[at + 8], &z, 4);
    std::memcpy(&data[at + 12], &intensity, 4);
    std::memcpy(&data[at + 16], &ring, 2);
  }
  CloudView View() const {
    CloudView view;
    view.height = height;
    view.width = static_cast<uint32_t>(data.size() / kStep / height);
    view.point_step = kStep;
    view.row_step = view.width * kStep;
    view.fields = fields;
    view.data = data.data();
    view.size = data.size();
    return view;
  }
};

CloudSliceConfig Degrees(double step_deg) {
  CloudSliceConfig c;
  c.angle_min_rad = -M_PI;
  c.angle_increment_rad = step_deg * M_PI / 180;
  c.angle_max_rad = M_PI - c.angle_increment_rad;
  return c;
}

TEST(CloudSlice, TheNearestPointInTheBandPerBeamAndInfWhereNoneFell) {
  CloudBuilder cloud;
  cloud.Add(2.0f, 0.0f, 0.0f, 7.0f);   // ahead, in the band
  cloud.Add(3.0f, 0.0f, 0.05f, 9.0f);  // behind it in the same beam: not the nearest
  cloud.Add(1.0f, 0.0f, 0.5f);         // nearer but above the band
  cloud.Add(0.0f, 1.5f, -0.05f);       // to the left
  cloud.Add(0.0f, -0.05f, 0.0f);       // closer than range_min
  const CheckedCloud checked = CheckCloud(cloud.View());
  ASSERT_TRUE(checked.layout) << checked.problem;
  const CloudSliceConfig config = Degrees(1.0);
  const grid::LaserScan scan = SliceCloud(cloud.View(), *checked.layout, Mount3{}, config);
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
  CloudBuilder cloud;
  cloud.Add(static_cast<float>(sensor_x), 0.0f, static_cast<float>(sensor_z));
  const CheckedCloud checked = CheckCloud(cloud.View());
  ASSERT_TRUE(checked.layout);
  const grid::LaserScan scan = SliceCloud(cloud.View(), *checked.layout, mount, Degrees(1.0));
  EXPECT_NEAR(scan.ranges_m[180], 3.0, 1e-5);  // ahead of the sensor, in the scan's plane
  // Unpitched, the same point is 0.3 m above the base (outside the band): nothing.
  mount.pitch_rad = 0;
  const grid::LaserScan level = SliceCloud(cloud.View(), *checked.layout, mount, Degrees(1.0));
  EXPECT_TRUE(std::isinf(level.ranges_m[180]));
}

TEST(CloudSlice, AnOrganisedCloudOfSixteenRingsSlicesToItsLevelRing) {
  // 16 rings from -15 to +15 degrees, 2 degrees apart, 360 columns, in a 4 m x 4 m square room
  // around the sensor; the band keeps the rings that hit the walls within +-0.1 m of the sensor's
  // height: the level ring (at 1 degree: rings -1 and +1 reach 0.07 m at 4 m).
  CloudBuilder cloud;
  cloud.height = 16;
  for (int ring = 0; ring < 16; ++ring) {
    const double elevation = (-15.0 + 2.0 * ring) * M_PI / 180;
    for (int column = 0; column < 360; ++column) {
      const double azimuth = -M_PI + column * M_PI / 180;
      const double horizontal = 2.0 / std::max(std::abs(std::cos(azimuth)), std::abs(std::sin(azimuth)));
      cloud.Add(static_cast<float>(horizontal * std::cos(azimuth)), static_cast<float>(horizontal * std::sin(azimuth)),
                static_cast<float>(horizontal * std::tan(elevation)), 1.0f, static_cast<uint16_t>(ring));
    }
  }
  const CheckedCloud checked = CheckCloud(cloud.View());
  ASSERT_TRUE(checked.layout) << checked.problem;
  const grid::LaserScan scan = SliceCloud(cloud.View(), *checked.layout, Mount3{}, Degrees(1.0));
  for (size_t beam = 0; beam < scan.ranges_m.size(); ++beam) {
    const double azimuth = -M_PI + static_cast<double>(beam) * M_PI / 180;
    const double wall = 2.0 / std::max(std::abs(std::cos(azimuth)), std::abs(std::sin(azimuth)));
    ASSERT_NEAR(scan.ranges_m[beam], wall, 1e-4) << "beam " << beam;
  }
}

TEST(CloudSlice, EveryMalformedDeclarationIsNamed) {
  CloudBuilder good;
  good.Add(1, 0, 0);
  good.Add(2, 0, 0);
  const auto problem_of = [](const CloudView& view) { return CheckCloud(view).problem; };
  CloudView view = good.View();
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
  CloudBuilder cloud;
  cloud.Add(NAN, 0, 0);
  cloud.Add(1.0f, INFINITY, 0);
  cloud.Add(1.0f, 0.0f, 0.0f);
  const CheckedCloud checked = CheckCloud(cloud.View());
  const grid::LaserScan scan = SliceCloud(cloud.View(), *checked.layout, Mount3{}, Degrees(1.0));
  size_t returns = 0;
  for (float r : scan.ranges_m) returns += std::isfinite(r) ? 1 : 0;
  EXPECT_EQ(returns, 1u);
}

}  // namespace
}  // namespace ddslam::lidar_ingest
