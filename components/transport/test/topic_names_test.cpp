// ROS 2 name resolution: relative names under the namespace, absolute ones kept, frames prefixed.
#include "transport/topic_names.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ddslam::transport {
namespace {

TEST(TopicNames, RelativeNamesGoUnderTheNamespaceAndAbsoluteOnesStay) {
  EXPECT_EQ(ResolveTopicName("", "scan"), "/scan");
  EXPECT_EQ(ResolveTopicName("/robot2", "scan"), "/robot2/scan");
  EXPECT_EQ(ResolveTopicName("/robot2", "camera/image_raw"), "/robot2/camera/image_raw");
  EXPECT_EQ(ResolveTopicName("/robot2", "/clock"), "/clock");
  EXPECT_EQ(ResolveTopicName("/fleet/robot2", "tf"), "/fleet/robot2/tf");
  EXPECT_EQ(DdsTopicName("scan"), "rt/scan");
  EXPECT_EQ(DdsTopicName("/robot2/scan"), "rt/robot2/scan");
}

TEST(TopicNames, InvalidTopicsAreRefusedWithTheirName) {
  for (const char* bad : {"", "2scan", "/scan/", "scan//x", "sc an", "~/scan", "/robot2/3d"}) {
    try {
      ResolveTopicName("/robot2", bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(TopicNames, NamespacesAreNormalisedAndCheckedLikeNames) {
  EXPECT_EQ(NormalizeNamespace(""), "");
  EXPECT_EQ(NormalizeNamespace("/"), "");
  EXPECT_EQ(NormalizeNamespace("robot2"), "/robot2");
  EXPECT_EQ(NormalizeNamespace("/robot2"), "/robot2");
  EXPECT_EQ(NormalizeNamespace("fleet/robot2"), "/fleet/robot2");
  for (const char* bad : {"robot2/", "2robot", "robot-2", "//robot2"}) {
    EXPECT_THROW(NormalizeNamespace(bad), std::invalid_argument) << bad;
  }
}

TEST(TopicNames, FramesOfANamespacedProcessCarryItAsAPrefix) {
  EXPECT_EQ(NamespacedFrame("", "map"), "map");
  EXPECT_EQ(NamespacedFrame("/robot2", "map"), "robot2/map");
  EXPECT_EQ(NamespacedFrame("/fleet/robot2", "base_link"), "fleet/robot2/base_link");
}

}  // namespace
}  // namespace ddslam::transport
