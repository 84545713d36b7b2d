// lidar_ingest with a 3D lidar (`source: cloud`): a 16-ring organised cloud of a square room,
// published as a driver would on /points, comes out on /scan as the room's planar scan seen from the
// sensor's place, in the cloud's frame, with the mount on /tf_static; a cloud whose fields are
// declared wrong is dropped and named. Across both vendors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "child_process.hpp"
#include "ddslam_msgs.h"
#include "geometry_msgs.h"
#include "process_vendors.hpp"
#include "sensor_msgs.h"
#include "synthetic_cloud.hpp"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam::testing {
namespace {

using namespace std::chrono;
using transport::QosProfile;

sensor_msgs::msg::dds_::PointCloud2_ ToMessage(const SyntheticCloud& cloud, int32_t sec) {
  sensor_msgs::msg::dds_::PointCloud2_ m;
  m.header().frame_id("velodyne");
  m.header().stamp().sec(sec);
  m.height(cloud.height);
  m.width(cloud.width());
  for (const auto& f : cloud.fields) {
    sensor_msgs::msg::dds_::PointField_ field;
    field.name(f.name);
    field.offset(f.offset);
    field.datatype(f.datatype);
    field.count(1);
    m.fields().push_back(field);
  }
  m.point_step(SyntheticCloud::kPointStep);
  m.row_step(cloud.width() * SyntheticCloud::kPointStep);
  m.data(cloud.data);
  m.is_dense(true);
  return m;
}

// lidar_ingest slicing /points to the band 0.3 to 0.5 m at one degree, on the vendor and domain of
// `v`, with the `sets` of the case.
std::vector<std::string> CloudIngestArgs(const Vendors& v, const std::vector<std::string>& sets) {
  std::vector<std::string> args{BinPath("lidar_ingest"), "--config", SourcePath("config/lidar_ingest.yaml")};
  std::vector<std::string> all{"lidar_ingest.source=cloud",
                               "lidar_ingest.cloud.min_height_m=0.3",
                               "lidar_ingest.cloud.max_height_m=0.5",
                               "lidar_ingest.cloud.angle_increment_rad=0.0174532925",
                               "dds.vendor=" + v.slam,
                               "dds.domain_id=" + std::to_string(v.domain)};
  all.insert(all.end(), sets.begin(), sets.end());
  for (const std::string& set : all) args.insert(args.end(), {"--set", set});
  return args;
}

class CloudIngest : public ::testing::TestWithParam<Vendors> {};

TEST_P(CloudIngest, ASixteenRingCloudBecomesTheRoomsPlanarScanAndABadDeclarationIsNamed) {
  const Vendors v = GetParam();
  // The sensor 0.4 m above base_link, 0.1 m ahead; the band 0.3 to 0.5 m keeps its +-1 degree rings.
  ChildProcess ingest(CloudIngestArgs(v, {"lidar_ingest.mount=[0.1, 0, 0]", "lidar_ingest.cloud.height_m=0.4",
                                          "lidar_ingest.cloud.use_tf_static_mount=false"}));
  ASSERT_NE(ingest.WaitForLine("slicing /points", seconds(20)), "") << ingest.output();

  transport::Node node(TestTransport(v));
  std::vector<sensor_msgs::msg::dds_::LaserScan_> scans;
  std::vector<tf2_msgs::msg::dds_::TFMessage_> mounts;
  uint32_t dropped = 0;  // as lidar_ingest's status counts them
  node.Subscribe<ddslam_msgs::msg::dds_::FrontEndStatus_>(
      "/lidar_ingest/status", QosProfile::kState,
      [&](const auto& m, const auto&) { dropped = std::max(dropped, m.dropped_count()); });
  auto& reader = node.Subscribe<sensor_msgs::msg::dds_::LaserScan_>(
      "/scan", QosProfile::kState, [&](const auto& m, const auto&) { scans.push_back(m); });
  node.Subscribe<tf2_msgs::msg::dds_::TFMessage_>("/tf_static", QosProfile::kLatched,
                                                  [&](const auto& m, const auto&) { mounts.push_back(m); });
  ASSERT_TRUE(node.SpinUntil([&] { return reader.MatchedCount() > 0; }, seconds(20))) << ingest.output();
  auto points = node.CreatePublisher<sensor_msgs::msg::dds_::PointCloud2_>("/points", QosProfile::kSensor);
  ASSERT_TRUE(node.SpinUntil([&] { return points->MatchedCount() > 0; }, seconds(20))) << ingest.output();

  SyntheticCloud bad = SquareRoomCloud(3.0, 2, -1.0, 2.0, 10);
  bad.fields[2].datatype = 2;  // z as UINT8
  const SyntheticCloud cloud = SquareRoomCloud(3.0, 16, -15.0, 2.0, 360);
  // Read best effort, as a driver's clouds are: both sent until a scan came out of the good one and
  // the status counted the bad one dropped (either may be lost on the way).
  const auto both_arrived = [&] { return !scans.empty() && dropped > 0; };
  for (int sent = 0; !both_arrived() && sent < 100; ++sent) {
    points->Publish(ToMessage(bad, 99));
    points->Publish(ToMessage(cloud, 100 + sent));
    node.SpinUntil(both_arrived, milliseconds(100));
  }
  ASSERT_FALSE(scans.empty()) << ingest.output();
  ASSERT_GT(dropped, 0u) << ingest.output();
  const auto& s = scans.front();
  EXPECT_EQ(s.header().frame_id(), "velodyne");
  EXPECT_GE(s.header().stamp().sec(), 100);
  ASSERT_EQ(s.ranges().size(), 360u);
  for (size_t beam = 0; beam < s.ranges().size(); ++beam) {
    const double azimuth = s.angle_min() + static_cast<double>(beam) * s.angle_increment();
    ASSERT_NEAR(s.ranges()[beam], SquareRoomRange(3.0, azimuth), 0.01) << "beam " << beam;
  }
  ASSERT_TRUE(node.SpinUntil([&] { return !mounts.empty(); }, seconds(10)));
  EXPECT_EQ(mounts.front().transforms().front().child_frame_id(), "velodyne");
  EXPECT_NEAR(mounts.front().transforms().front().transform().translation().x(), 0.1, 1e-9);

  ingest.Signal(SIGINT);
  ASSERT_EQ(ingest.WaitForExit(seconds(20)), 0) << ingest.output();
  EXPECT_NE(ingest.output().find("/points: dropped a cloud: field 'z' is UINT8: x, y and z must be FLOAT32 or FLOAT64"),
            std::string::npos)
      << ingest.output();
}

// The sensor's mount from the robot's /tf_static (base_link -> velodyne 0.4 m up, pitched 0.1 rad
// down), not from the configuration (which says level, at base_link's height): the pitched cloud is
// levelled by the published mount and its band is the room's planar scan. The configured mount
// would leave the far walls' returns 0.4 m out of the band.
TEST(CloudIngestTfStatic, TheSensorsMountComesFromTheRobotsStaticTransforms) {
  const Vendors v{"cyclonedds", "cyclonedds", 136};
  ChildProcess ingest(CloudIngestArgs(v, {"lidar_ingest.publish_mount=false", "lidar_ingest.cloud.mount_wait_s=30"}));
  ASSERT_NE(ingest.WaitForLine("slicing /points", seconds(20)), "") << ingest.output();
  transport::Node node(TestTransport(v));
  std::vector<sensor_msgs::msg::dds_::LaserScan_> scans;
  auto& reader = node.Subscribe<sensor_msgs::msg::dds_::LaserScan_>(
      "/scan", QosProfile::kState, [&](const auto& m, const auto&) { scans.push_back(m); });
  auto points = node.CreatePublisher<sensor_msgs::msg::dds_::PointCloud2_>("/points", QosProfile::kLossless);
  auto tf_static = node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>("/tf_static", QosProfile::kLatched);
  ASSERT_TRUE(node.SpinUntil([&] { return reader.MatchedCount() > 0 && points->MatchedCount() > 0; }, seconds(20)));
  // The cloud first: it waits for its mount (mount_wait_s 30), which comes after it. Clouds are read
  // best effort, as a driver's are: sent until a scan comes out.
  const double pitch = 0.1;
  const SyntheticCloud cloud = SquareRoomCloud(3.0, 16, -15.0, 2.0, 360, pitch);
  points->Publish(ToMessage(cloud, 100));
  geometry_msgs::msg::dds_::TransformStamped_ t;
  t.header().frame_id("base_link");
  t.child_frame_id("velodyne");
  t.transform().translation().x(0.1);
  t.transform().translation().z(0.4);
  t.transform().rotation().y(std::sin(pitch / 2));
  t.transform().rotation().w(std::cos(pitch / 2));
  tf2_msgs::msg::dds_::TFMessage_ chain;
  chain.transforms().push_back(t);
  tf_static->Publish(chain);
  for (int sent = 1; scans.empty() && sent < 100; ++sent) {
    node.SpinUntil([&] { return !scans.empty(); }, milliseconds(100));
    if (scans.empty()) points->Publish(ToMessage(cloud, 100 + sent));
  }
  ASSERT_FALSE(scans.empty()) << ingest.output();
  const auto& s = scans.front();
  ASSERT_EQ(s.ranges().size(), 360u);
  for (size_t beam = 0; beam < s.ranges().size(); ++beam) {
    const double azimuth = s.angle_min() + static_cast<double>(beam) * s.angle_increment();
    ASSERT_NEAR(s.ranges()[beam], SquareRoomRange(3.0, azimuth), 0.02) << "beam " << beam;
  }
  ingest.Signal(SIGINT);
  ASSERT_EQ(ingest.WaitForExit(seconds(20)), 0) << ingest.output();
  EXPECT_NE(
      ingest.output().find("cloud mount base_link -> velodyne from /tf_static: x 0.1 y 0 z 0.4 m, roll 0 pitch 0.1"),
      std::string::npos)
      << ingest.output();
}

INSTANTIATE_TEST_SUITE_P(Vendors, CloudIngest,
                         ::testing::Values(Vendors{"cyclonedds", "fastdds", 147}, Vendors{"fastdds", "cyclonedds", 148},
                                           Vendors{"fastdds", "fastdds", 225}),
                         [](const auto& param_info) {
                           return param_info.param.slam + "_drivers_" + param_info.param.test;
                         });

}  // namespace
}  // namespace ddslam::testing
