// The dds: section every process reads: defaults, choices, per-topic QoS overrides.
#include <gtest/gtest.h>

#include <map>

#include "runtime/component.hpp"

namespace ddslam {
namespace {

using transport::QosProfile;

TEST(TransportConfig, DefaultsAreCycloneOnRos2sDefaultDiscoveryDomainZero) {
  ConfigTree tree;
  const auto c = LoadTransportConfig(tree);
  EXPECT_EQ(c.vendor, transport::Vendor::kCycloneDds);
  EXPECT_EQ(c.discovery, transport::Discovery::kLan);  // ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET, ROS 2's default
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

// An environment of the given variables only.
EnvLookup Env(std::map<std::string, std::string> vars) {
  return [vars = std::move(vars)](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  };
}

TEST(TransportConfig, RosEnvironmentVariablesAreHonouredBelowDdslamsOwn) {
  ConfigTree ros;
  ros.LoadText("dds:\n  domain_id: 3\n  discovery: localhost\n", "config.yaml");
  ApplyEnvironment(ros, Env({{"ROS_DOMAIN_ID", "42"}, {"ROS_LOCALHOST_ONLY", "0"}}));
  auto c = LoadTransportConfig(ros);
  EXPECT_EQ(c.domain_id, 42u);  // over the file
  EXPECT_EQ(c.discovery, transport::Discovery::kLan);
  EXPECT_EQ(ros.SourceOf("dds.domain_id").rfind("env ROS_DOMAIN_ID", 0), 0u) << ros.SourceOf("dds.domain_id");

  ConfigTree both;
  ApplyEnvironment(both, Env({{"ROS_DOMAIN_ID", "42"},
                              {"DDSLAM_DOMAIN_ID", "9"},
                              {"ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET"},
                              {"ROS_LOCALHOST_ONLY", "1"}}));
  both.Set("dds.vendor=fastdds");  // --set, above everything
  c = LoadTransportConfig(both);
  EXPECT_EQ(c.domain_id, 9u);                          // ddslam's variable wins over ROS 2's
  EXPECT_EQ(c.discovery, transport::Discovery::kLan);  // the Jazzy variable wins over the Humble one
  EXPECT_EQ(c.vendor, transport::Vendor::kFastDds);

  ConfigTree local;
  ApplyEnvironment(local, Env({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST"}}));
  EXPECT_EQ(LoadTransportConfig(local).discovery, transport::Discovery::kLocalhost);
}

TEST(TransportConfig, BadRosEnvironmentValuesNameTheVariable) {
  const auto error_of = [](std::map<std::string, std::string> vars) {
    try {
      ConfigTree tree;
      ApplyEnvironment(tree, Env(std::move(vars)));
      LoadTransportConfig(tree);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of({{"ROS_DOMAIN_ID", "300"}}).find("env ROS_DOMAIN_ID"), std::string::npos)
      << error_of({{"ROS_DOMAIN_ID", "300"}});
  EXPECT_NE(error_of({{"ROS_LOCALHOST_ONLY", "yes"}}).find("env ROS_LOCALHOST_ONLY: expected 0 or 1"),
            std::string::npos);
  EXPECT_NE(error_of({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "OFF"}}).find("ROS_AUTOMATIC_DISCOVERY_RANGE: 'OFF'"),
            std::string::npos);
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
  bad_topic.Set("dds.topic_qos.2scan=sensor");
  EXPECT_THROW(LoadTransportConfig(bad_topic), ConfigError);
  ConfigTree bad_namespace;
  bad_namespace.LoadText("dds:\n  namespace: robot-2\n", "n.yaml");
  try {
    LoadTransportConfig(bad_namespace);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("n.yaml:2: dds.namespace"), std::string::npos) << e.what();
  }
}

// dds.namespace (or DDSLAM_NAMESPACE): normalised, the enclave under it, relative topic_qos names in it.
TEST(TransportConfig, TheNamespaceComesFromTheKeyOrTheEnvironmentAndTheEnclaveFollowsIt) {
  ConfigTree root;
  EXPECT_EQ(LoadTransportConfig(root, "tinyslam").ros_namespace, "");
  ConfigTree keyed;
  keyed.Set("dds.namespace=robot2");
  keyed.Set("dds.topic_qos.scan=lossless");
  keyed.Set("dds.topic_qos./odom=lossless");
  const auto config = LoadTransportConfig(keyed, "tinyslam");
  EXPECT_EQ(config.ros_namespace, "/robot2");
  EXPECT_EQ(config.security.enclave, "/robot2/ddslam/tinyslam");
  EXPECT_EQ(config.ProfileFor("/robot2/scan", QosProfile::kSensor), QosProfile::kLossless);
  EXPECT_EQ(config.ProfileFor("/scan", QosProfile::kSensor), QosProfile::kSensor);
  EXPECT_EQ(config.ProfileFor("/odom", QosProfile::kSensor), QosProfile::kLossless);
  EXPECT_EQ(config.ProfileFor("/robot2/odom", QosProfile::kSensor), QosProfile::kSensor);
  ConfigTree from_env;
  ApplyEnvironment(from_env, [](const char* name) -> const char* {
    return std::string(name) == "DDSLAM_NAMESPACE" ? "/robot3" : nullptr;
  });
  EXPECT_EQ(LoadTransportConfig(from_env, "ddslam topic echo").security.enclave, "/robot3/ddslam/ddslam");
  ConfigTree explicit_enclave;
  explicit_enclave.Set("dds.namespace=robot2");
  explicit_enclave.Set("dds.security.enclave=/lab/slam");
  EXPECT_EQ(LoadTransportConfig(explicit_enclave, "tinyslam").security.enclave, "/lab/slam");
}

// dds.security: off by default with the process's own enclave; SROS2's variables set it; a secured
// process without a keystore, with a bad enclave path or a missing enclave stops with the key or file.
TEST(TransportConfig, SecurityComesFromTheSectionOrSros2sVariablesAndIsCheckedBeforeAnyDdsEntity) {
  ConfigTree plain;
  const auto off = LoadTransportConfig(plain, "tinyslam");
  EXPECT_FALSE(off.security.enabled);
  EXPECT_EQ(off.security.enclave, "/ddslam/tinyslam");

  ConfigTree env;
  ApplyEnvironment(env, Env({{"ROS_SECURITY_ENABLE", "true"},
                             {"ROS_SECURITY_KEYSTORE", "/nonexistent/keystore"},
                             {"ROS_SECURITY_ENCLAVE_OVERRIDE", "/robot/slam"}}));
  try {
    LoadTransportConfig(env, "tinyslam");
    ADD_FAILURE() << "a missing keystore was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("env ROS_SECURITY_ENABLE"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/nonexistent/keystore: not found"), std::string::npos) << e.what();
  }
  ConfigTree no_keystore;
  no_keystore.Set("dds.security.enabled=true");
  try {
    LoadTransportConfig(no_keystore);
    ADD_FAILURE() << "security without a keystore was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("dds.security.keystore"), std::string::npos) << e.what();
  }
  ConfigTree relative;
  relative.LoadText("dds:\n  security:\n    enabled: true\n    keystore: /tmp\n    enclave: ddslam/x\n", "c.yaml");
  try {
    LoadTransportConfig(relative);
    ADD_FAILURE() << "a relative enclave was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("dds.security.enclave"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected an absolute path"), std::string::npos) << e.what();
  }
  ConfigTree bad;
  EXPECT_THROW(ApplyEnvironment(bad, Env({{"ROS_SECURITY_ENABLE", "yes"}})), ConfigError);
  EXPECT_THROW(ApplyEnvironment(bad, Env({{"ROS_SECURITY_STRATEGY", "Permissive"}})), ConfigError);
  EXPECT_NO_THROW(ApplyEnvironment(bad, Env({{"ROS_SECURITY_STRATEGY", "Enforce"}})));
}

}  // namespace
}  // namespace ddslam
