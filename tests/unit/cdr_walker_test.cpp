// The run-time IDL schema against the generated classes: for every message type, the walker
// accepts exactly what Fast CDR writes, and rejects truncated, oversized and malformed samples.
#include "transport/cdr_walker.hpp"

#include <gtest/gtest.h>

#include "builtin_interfaces.h"
#include "ddslam_msgs.h"
#include "geometry_msgs.h"
#include "map_msgs.h"
#include "nav_msgs.h"
#include "sensor_msgs.h"
#include "std_msgs.h"
#include "tf2_msgs.h"
#include "transport/cdr.hpp"
#include "transport/subscriber.hpp"
#include "transport/type_name.hpp"
#include "visualization_msgs.h"

namespace ddslam {
namespace {

using Bytes = std::vector<uint8_t>;

template <typename Message>
class EveryMessageType : public ::testing::Test {};

using AllTypes = ::testing::Types<
    builtin_interfaces::msg::dds_::Time_, builtin_interfaces::msg::dds_::Duration_, std_msgs::msg::dds_::Header_,
    std_msgs::msg::dds_::ColorRGBA_, geometry_msgs::msg::dds_::Point_, geometry_msgs::msg::dds_::Vector3_,
    geometry_msgs::msg::dds_::Quaternion_, geometry_msgs::msg::dds_::Pose_, geometry_msgs::msg::dds_::PoseStamped_,
    geometry_msgs::msg::dds_::PoseWithCovariance_, geometry_msgs::msg::dds_::PoseWithCovarianceStamped_,
    geometry_msgs::msg::dds_::PoseArray_, geometry_msgs::msg::dds_::Twist_,
    geometry_msgs::msg::dds_::TwistWithCovariance_, geometry_msgs::msg::dds_::Transform_,
    geometry_msgs::msg::dds_::TransformStamped_, sensor_msgs::msg::dds_::LaserScan_,
    sensor_msgs::msg::dds_::CompressedImage_, sensor_msgs::msg::dds_::Image_, sensor_msgs::msg::dds_::CameraInfo_,
    sensor_msgs::msg::dds_::RegionOfInterest_, nav_msgs::msg::dds_::Odometry_, nav_msgs::msg::dds_::OccupancyGrid_,
    nav_msgs::msg::dds_::MapMetaData_, nav_msgs::msg::dds_::Path_, tf2_msgs::msg::dds_::TFMessage_,
    visualization_msgs::msg::dds_::Marker_, visualization_msgs::msg::dds_::MarkerArray_,
    visualization_msgs::msg::dds_::UVCoordinate_, visualization_msgs::msg::dds_::MeshFile_,
    map_msgs::msg::dds_::OccupancyGridUpdate_, ddslam_msgs::msg::dds_::LandmarkObservation_,
    ddslam_msgs::msg::dds_::LandmarkObservationArray_, ddslam_msgs::msg::dds_::Landmark_,
    ddslam_msgs::msg::dds_::LandmarkMap_, ddslam_msgs::msg::dds_::SlamStatus_, ddslam_msgs::msg::dds_::SaveMapRequest_,
    ddslam_msgs::msg::dds_::SaveMapResponse_>;

class TypeNames {
 public:
  template <typename T>
  static std::string GetName(int) {
    return idl::RosTypeName(transport::DdsTypeName<T>());
  }
};
TYPED_TEST_SUITE(EveryMessageType, AllTypes, TypeNames);

TYPED_TEST(EveryMessageType, RoundTripsAndMatchesTheSchema) {
  const idl::StructDef* schema = idl::Schema::Builtin().Find(transport::DdsTypeName<TypeParam>());
  ASSERT_NE(schema, nullptr) << transport::DdsTypeName<TypeParam>();
  TypeParam original{};
  Bytes bytes;
  transport::SerializeCdr(original, bytes);
  const auto check = idl::ValidateCdr(*schema, bytes.data(), bytes.size());
  EXPECT_TRUE(check.ok) << check.Describe();
  TypeParam decoded;
  ASSERT_TRUE(transport::DeserializeCdr(bytes.data(), bytes.size(), decoded));
  EXPECT_EQ(decoded, original);
  // One byte short must always be caught by the walker.
  EXPECT_FALSE(idl::ValidateCdr(*schema, bytes.data(), bytes.size() - 1).ok ||
               bytes.size() - 4 < schema->min_serialized_size);
}

TEST(CdrWalker, PopulatedMessagesRoundTrip) {
  visualization_msgs::msg::dds_::MarkerArray_ markers;
  for (int i = 0; i < 3; ++i) {
    visualization_msgs::msg::dds_::Marker_ m;
    m.header().frame_id("map");
    m.ns("landmarks");
    m.id(i);
    m.type(2);
    m.pose().position().x(0.5 * i);
    m.points().resize(static_cast<size_t>(i));
    m.text("id " + std::to_string(i));
    m.texture().data({1, 2, 3});
    m.mesh_file().filename("mesh.dae");
    m.frame_locked(i % 2 == 1);
    markers.markers().push_back(m);
  }
  Bytes bytes;
  transport::SerializeCdr(markers, bytes);
  const auto* schema = idl::Schema::Builtin().Find(transport::DdsTypeName<decltype(markers)>());
  ASSERT_TRUE(idl::ValidateCdr(*schema, bytes.data(), bytes.size()).ok);
  transport::ReceivedSample sample{bytes, 0};
  decltype(markers) decoded;
  std::string why;
  ASSERT_TRUE(transport::DecodeSample(*schema, sample, decoded, why)) << why;
  EXPECT_EQ(decoded, markers);
}

TEST(CdrWalker, RejectsAHugeSequenceLengthBeforeAnyAllocation) {
  geometry_msgs::msg::dds_::PoseArray_ poses;
  poses.poses().resize(2);
  Bytes bytes;
  transport::SerializeCdr(poses, bytes);
  // The sequence length follows the header (4) + stamp (8) + empty frame_id (4 + 1, padded to 4).
  const size_t length_at = 4 + 8 + 8;
  bytes[length_at] = 0xff;
  bytes[length_at + 1] = 0xff;
  bytes[length_at + 2] = 0xff;
  bytes[length_at + 3] = 0x7f;
  const auto* schema = idl::Schema::Builtin().Find(transport::DdsTypeName<decltype(poses)>());
  const auto result = idl::ValidateCdr(*schema, bytes.data(), bytes.size());
  EXPECT_FALSE(result.ok);
  EXPECT_EQ(result.field, "poses");
  EXPECT_NE(result.error.find("exceeds"), std::string::npos) << result.Describe();
}

TEST(CdrWalker, RejectsUnterminatedStringsBadBooleansAndOtherEncodings) {
  std_msgs::msg::dds_::Header_ header;
  header.frame_id("laser");
  Bytes bytes;
  transport::SerializeCdr(header, bytes);
  const auto* schema = idl::Schema::Builtin().Find("std_msgs::msg::dds_::Header_");
  Bytes no_nul = bytes;
  no_nul[4 + 8 + 4 + 5] = 'x';  // the NUL after "laser"
  EXPECT_NE(idl::ValidateCdr(*schema, no_nul.data(), no_nul.size()).error.find("NUL"), std::string::npos);
  Bytes xcdr2 = bytes;
  xcdr2[1] = 0x07;
  EXPECT_NE(idl::ValidateCdr(*schema, xcdr2.data(), xcdr2.size()).error.find("XCDR1"), std::string::npos);
  EXPECT_FALSE(idl::ValidateCdr(*schema, bytes.data(), 3).ok);

  ddslam_msgs::msg::dds_::SaveMapResponse_ response;
  Bytes r;
  transport::SerializeCdr(response, r);
  r[4 + 8] = 2;  // `success` after the uint64 request_id
  EXPECT_NE(
      idl::ValidateCdr(*idl::Schema::Builtin().Find("ddslam_msgs::msg::dds_::SaveMapResponse_"), r.data(), r.size())
          .error.find("boolean"),
      std::string::npos);
}

TEST(CdrWalker, AcceptsBigEndianSamples) {
  builtin_interfaces::msg::dds_::Time_ t;
  t.sec(1);
  t.nanosec(2);
  Bytes be = {0x00, 0x00, 0x00, 0x00, 0, 0, 0, 1, 0, 0, 0, 2};
  std::string yaml;
  ASSERT_TRUE(idl::DecodeToYaml(*idl::Schema::Builtin().Find("builtin_interfaces::msg::dds_::Time_"), be.data(),
                                be.size(), {}, yaml)
                  .ok);
  EXPECT_EQ(yaml, "sec: 1\nnanosec: 2\n");
}

TEST(IdlSchema, ReportsSyntaxErrorsWithFileAndLine) {
  try {
    idl::Schema::Parse({{"bad.idl", "module a {\n struct S {\n  int32 x\n };\n};\n"}});
    FAIL() << "no error";
  } catch (const idl::IdlError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.idl:4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(idl::Schema::Parse({{"u.idl", "module a { struct S { b::Missing m; }; };"}}), idl::IdlError);
}

TEST(IdlSchema, RosTypeNames) {
  EXPECT_EQ(idl::RosTypeName("sensor_msgs::msg::dds_::LaserScan_"), "sensor_msgs/msg/LaserScan");
  EXPECT_EQ(idl::RosTypeName("SomethingElse"), "SomethingElse");
}

}  // namespace
}  // namespace ddslam
