// The dds: section every process reads: defaults, choices, per-topic QoS overrides.
#include <gtest/gtest.h>

#include "common/component.hpp"

namespace ddslam {
namespace {

using transport::QosProfile;

TEST(TransportConfig, DefaultsAreCycloneLocalhostDomainZero) {
  ConfigTree tree;
  const auto c = LoadTransportConfig(tree);
  EXPECT_EQ(c.vendor, transport::Vendor::kCycloneDds);
  EXPECT_EQ(c.discovery, transport::Discovery::kLocalhost);
  EXPECT_EQ(c.domain_id, 0u);
  EXPECT_TRUE(c.topic_qos.empty());
}

TEST(TransportConfig, PerTopicQosOverridesAreRead) {
  ConfigTree tree;
  tree.LoadText("dds:\n  vendor: fastdds\n  domain_id: 7\n  topic_qos:\n    /scan: lossless\n    /odom: lossless\n",
                "graph.yaml");
  tree.Set("dds.topic_qos./map=latched");
  const auto c = LoadTransportConfig(tree);
  EXPECT_EQ(c.vendor, transport::Vendor::kFastDds);
  EXPECT_EQ(c.domain_id, 7u);
  EXPECT_EQ(c.ProfileFor("/scan", QosProfile::kSensor), QosProfile::kLossless);
  EXPECT_EQ(c.ProfileFor("/odom", QosProfile::kSensor), QosProfile::kLossless);
  EXPECT_EQ(c.ProfileFor("/map", QosProfile::kState), QosProfile::kLatched);
  EXPECT_EQ(c.ProfileFor("/tf", QosProfile::kState), QosProfile::kState);
  EXPECT_NO_THROW(tree.RejectUnknown());
}

TEST(TransportConfig, BadOverridesNameTheKey) {
  ConfigTree bad_profile;
  bad_profile.LoadText("dds:\n  topic_qos:\n    /scan: fast\n", "g.yaml");
  try {
    LoadTransportConfig(bad_profile);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "g.yaml:3: dds.topic_qos./scan: expected one of sensor, lossless, latched, state, got 'fast'");
  }
  ConfigTree bad_topic;
  bad_topic.Set("dds.topic_qos.scan=sensor");
  EXPECT_THROW(LoadTransportConfig(bad_topic), ConfigError);
}

}  // namespace
}  // namespace ddslam
