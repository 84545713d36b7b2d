// Both backends in one process: each vendor's writer reaches each vendor's reader with the exact
// content. (The cross-process tests in tests/integration do the same between real processes.)
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sensor_msgs.h"
#include "transport/node.hpp"
#include "transport/topic_discovery.hpp"

namespace ddslam::transport {
namespace {

using sensor_msgs::msg::dds_::LaserScan_;

LaserScan_ MakeScan(int beams) {
  LaserScan_ scan;
  scan.header().frame_id("laser");
  scan.header().stamp().sec(12);
  scan.header().stamp().nanosec(345);
  scan.angle_min(-1.5f);
  scan.angle_max(1.5f);
  scan.angle_increment(3.0f / static_cast<float>(beams - 1));
  scan.range_max(30.0f);
  for (int i = 0; i < beams; ++i) scan.ranges().push_back(0.5f + 0.01f * static_cast<float>(i));
  return scan;
}

struct VendorPair {
  Vendor writer;
  Vendor reader;
};

class InProcessTest : public ::testing::TestWithParam<VendorPair> {};

TEST_P(InProcessTest, ScanArrivesIntact) {
  const uint32_t domain = 40 + static_cast<uint32_t>(GetParam().writer) * 2 + static_cast<uint32_t>(GetParam().reader);
  Node writer_node({GetParam().writer, domain, Discovery::kLocalhost});
  Node reader_node({GetParam().reader, domain, Discovery::kLocalhost});
  // Latched (transient local): matching is not symmetric in time, and a Fast DDS writer can report
  // a match before it will deliver to that reader; a volatile sample sent then can be lost (seen
  // once in CI, Fast DDS -> Cyclone). With the history kept, a late-completing match still gets it.
  auto pub = writer_node.CreatePublisher<LaserScan_>("/scan", QosProfile::kLatched);
  std::vector<LaserScan_> received;
  auto& sub = reader_node.Subscribe<LaserScan_>(
      "/scan", QosProfile::kLatched, [&](const LaserScan_& s, const MessageInfo&) { received.push_back(s); });
  // Each node's wake signal hears its own endpoints: wait on each side for its own match.
  ASSERT_TRUE(writer_node.SpinUntil([&] { return pub->MatchedCount() > 0; }, std::chrono::seconds(10)));
  ASSERT_TRUE(reader_node.SpinUntil([&] { return sub.MatchedCount() > 0; }, std::chrono::seconds(10)));
  const LaserScan_ sent = MakeScan(1081);
  ASSERT_TRUE(pub->Publish(sent));
  ASSERT_TRUE(reader_node.SpinUntil([&] { return !received.empty(); }, std::chrono::seconds(10)));
  EXPECT_EQ(received.front(), sent);
  EXPECT_EQ(sub.rejected_count(), 0u);
}

// A paused subscription takes nothing: its samples wait in the reader until the pause lifts, and the
// final drain takes them even while paused.
TEST_P(InProcessTest, APausedSubscriptionLeavesItsSamplesInTheReader) {
  // 44..47: 140..143 are the security cases' (an unsecured stranger there heard this case's scans).
  const uint32_t domain = 44 + static_cast<uint32_t>(GetParam().writer) * 2 + static_cast<uint32_t>(GetParam().reader);
  Node writer_node({GetParam().writer, domain, Discovery::kLocalhost});
  Node reader_node({GetParam().reader, domain, Discovery::kLocalhost});
  auto pub = writer_node.CreatePublisher<LaserScan_>("/scan", QosProfile::kLossless);
  bool paused = true;
  std::vector<LaserScan_> received;
  auto& sub = reader_node.Subscribe<LaserScan_>(
      "/scan", QosProfile::kLossless, [&](const LaserScan_& s, const MessageInfo&) { received.push_back(s); },
      [&] { return paused; });
  ASSERT_TRUE(writer_node.SpinUntil([&] { return pub->MatchedCount() > 0; }, std::chrono::seconds(10)));
  ASSERT_TRUE(reader_node.SpinUntil([&] { return sub.MatchedCount() > 0; }, std::chrono::seconds(10)));
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(pub->Publish(MakeScan(10 + i)));
  // Acknowledged: the samples are in the reader (reliable), not taken.
  ASSERT_TRUE(pub->WaitForAcknowledgments(std::chrono::seconds(10)));
  EXPECT_EQ(reader_node.SpinSome(), 0u);
  EXPECT_TRUE(received.empty());
  paused = false;
  ASSERT_TRUE(reader_node.SpinUntil([&] { return received.size() == 5; }, std::chrono::seconds(10)));
  EXPECT_EQ(received[4].ranges().size(), 14u);  // in order
  paused = true;
  ASSERT_TRUE(pub->Publish(MakeScan(20)));
  ASSERT_TRUE(pub->WaitForAcknowledgments(std::chrono::seconds(10)));
  EXPECT_EQ(reader_node.SpinSome(), 0u);
  EXPECT_EQ(reader_node.SpinSome(/*include_paused=*/true), 1u);
  ASSERT_EQ(received.size(), 6u);
  EXPECT_EQ(received[5].ranges().size(), 20u);
}

TEST_P(InProcessTest, MalformedSamplesFromTheWireAreCountedAndDropped) {
  const uint32_t domain = 50 + static_cast<uint32_t>(GetParam().writer) * 2 + static_cast<uint32_t>(GetParam().reader);
  Node writer_node({GetParam().writer, domain, Discovery::kLocalhost});
  Node reader_node({GetParam().reader, domain, Discovery::kLocalhost});
  // A foreign writer that claims the LaserScan type but sends broken bytes.
  auto raw = writer_node.participant().CreateWriter(
      {DdsTopicName("/scan"), DdsTypeName<LaserScan_>(), WriterQos(QosProfile::kState)}, writer_node.wake());
  auto good = writer_node.CreatePublisher<LaserScan_>("/scan", QosProfile::kState);
  std::vector<LaserScan_> received;
  auto& sub = reader_node.Subscribe<LaserScan_>(
      "/scan", QosProfile::kState, [&](const LaserScan_& s, const MessageInfo&) { received.push_back(s); });
  ASSERT_TRUE(writer_node.SpinUntil([&] { return raw->MatchedCount() > 0 && good->MatchedCount() > 0; },
                                    std::chrono::seconds(10)));
  // Both writers (the raw one and the typed one) must be matched on the reader side too.
  ASSERT_TRUE(reader_node.SpinUntil([&] { return sub.MatchedCount() >= 2; }, std::chrono::seconds(10)));
  std::vector<uint8_t> cdr;
  SerializeCdr(MakeScan(10), cdr);
  std::vector<uint8_t> truncated(cdr.begin(), cdr.begin() + 30);
  std::vector<uint8_t> huge_length = cdr;
  huge_length[4 + 8 + 4 + 6 + 2 + 28] = 0xff;  // most significant byte of the ranges length
  ASSERT_TRUE(raw->Write(truncated.data(), truncated.size()));
  ASSERT_TRUE(raw->Write(huge_length.data(), huge_length.size()));
  ASSERT_TRUE(reader_node.SpinUntil([&] { return sub.rejected_count() == 2; }, std::chrono::seconds(10)));
  ASSERT_TRUE(good->Publish(MakeScan(10)));
  ASSERT_TRUE(reader_node.SpinUntil([&] { return !received.empty(); }, std::chrono::seconds(10)));
  EXPECT_EQ(received.front(), MakeScan(10));
  EXPECT_EQ(sub.rejected_count(), 2u);
}

// A participant's own endpoints are not another participant's: alone it counts none, and once a
// writer on another participant matches, it counts that one (what the CLI's "nobody found" notice asks).
TEST_P(InProcessTest, OtherParticipantsAreCountedWithoutTheParticipantItself) {
  const uint32_t domain = 60 + static_cast<uint32_t>(GetParam().writer) * 2 + static_cast<uint32_t>(GetParam().reader);
  Node reader_node({GetParam().reader, domain, Discovery::kLocalhost});
  auto& sub =
      reader_node.Subscribe<LaserScan_>("/scan", QosProfile::kSensor, [](const LaserScan_&, const MessageInfo&) {});
  reader_node.SpinSome();
  EXPECT_FALSE(reader_node.participant().key().empty());
  EXPECT_EQ(OtherParticipantCount(reader_node.participant()), 0u);
  Node writer_node({GetParam().writer, domain, Discovery::kLocalhost});
  auto pub = writer_node.CreatePublisher<LaserScan_>("/scan", QosProfile::kSensor);
  ASSERT_TRUE(reader_node.SpinUntil([&] { return sub.MatchedCount() > 0; }, std::chrono::seconds(10)));
  ASSERT_TRUE(reader_node.SpinUntil([&] { return OtherParticipantCount(reader_node.participant()) > 0; },
                                    std::chrono::seconds(10)));
  EXPECT_EQ(OtherParticipantCount(reader_node.participant()), 1u);
  EXPECT_NE(writer_node.participant().key(), reader_node.participant().key());
}

// Two robots' nodes on one domain, each in its namespace (robot1 on the writer's vendor, robot2 on
// the reader's): each one's relative `scan` is its own topic, matched by its own endpoints only, and
// a root-namespace observer naming /robot2/scan hears robot2 alone.
TEST_P(InProcessTest, TwoNamespacesOnOneDomainNeverCross) {
  constexpr uint32_t kDomains[] = {68, 72, 78, 79};
  const uint32_t domain =
      kDomains[static_cast<uint32_t>(GetParam().writer) * 2 + static_cast<uint32_t>(GetParam().reader)];
  TransportConfig robot1_config{GetParam().writer, domain, Discovery::kLocalhost};
  robot1_config.ros_namespace = "/robot1";
  TransportConfig robot2_config{GetParam().reader, domain, Discovery::kLocalhost};
  robot2_config.ros_namespace = "/robot2";
  Node robot1(robot1_config), robot2(robot2_config), observer({GetParam().reader, domain, Discovery::kLocalhost});
  std::map<std::string, std::vector<std::string>> frames_heard;  // subscriber -> frames of what it took
  const auto hear = [&](const std::string& who) {
    return [&frames_heard, who](const LaserScan_& s, const MessageInfo&) {
      frames_heard[who].push_back(s.header().frame_id());
    };
  };
  auto& robot1_in = robot1.Subscribe<LaserScan_>("scan", QosProfile::kState, hear("robot1"));
  auto& robot2_in = robot2.Subscribe<LaserScan_>("scan", QosProfile::kState, hear("robot2"));
  auto& observed = observer.Subscribe<LaserScan_>("/robot2/scan", QosProfile::kState, hear("observer"));
  auto robot1_out = robot1.CreatePublisher<LaserScan_>("scan", QosProfile::kState);
  auto robot2_out = robot2.CreatePublisher<LaserScan_>("scan", QosProfile::kState);
  EXPECT_EQ(robot1_out->topic(), "/robot1/scan");
  EXPECT_EQ(robot2_in.topic(), "/robot2/scan");
  EXPECT_EQ(robot1.Frame("laser"), "robot1/laser");
  const auto spin_all = [&](const std::function<bool()>& done) {
    for (int round = 0; round < 2000 && !done(); ++round) {
      robot1.SpinSome();
      robot2.SpinSome();
      observer.SpinUntil(done, std::chrono::milliseconds(5));
    }
    return done();
  };
  ASSERT_TRUE(spin_all([&] { return robot1_out->MatchedCount() == 1 && robot2_out->MatchedCount() == 2; }));
  constexpr int kScans = 5;
  for (int i = 0; i < kScans; ++i) {
    LaserScan_ scan = MakeScan(10);
    scan.header().frame_id(robot1.Frame("laser"));
    ASSERT_TRUE(robot1_out->Publish(scan));
    scan.header().frame_id(robot2.Frame("laser"));
    ASSERT_TRUE(robot2_out->Publish(scan));
  }
  ASSERT_TRUE(spin_all([&] {
    return frames_heard["robot1"].size() == kScans && frames_heard["robot2"].size() == kScans &&
           frames_heard["observer"].size() == kScans;
  }));
  EXPECT_EQ(frames_heard["robot1"], std::vector<std::string>(kScans, "robot1/laser"));
  EXPECT_EQ(frames_heard["robot2"], std::vector<std::string>(kScans, "robot2/laser"));
  EXPECT_EQ(frames_heard["observer"], std::vector<std::string>(kScans, "robot2/laser"));
  // Matched only by their own robot's endpoints (robot2's writer: robot2's reader and the observer).
  EXPECT_EQ(robot1_in.MatchedCount(), 1u);
  EXPECT_EQ(robot2_in.MatchedCount(), 1u);
  EXPECT_EQ(observed.MatchedCount(), 1u);
  EXPECT_EQ(robot1_out->MatchedCount(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Vendors, InProcessTest,
                         ::testing::Values(VendorPair{Vendor::kCycloneDds, Vendor::kCycloneDds},
                                           VendorPair{Vendor::kFastDds, Vendor::kFastDds},
                                           VendorPair{Vendor::kFastDds, Vendor::kCycloneDds},
                                           VendorPair{Vendor::kCycloneDds, Vendor::kFastDds}),
                         [](const auto& param_info) {
                           return std::string(ToString(param_info.param.writer)) + "_to_" +
                                  std::string(ToString(param_info.param.reader));
                         });

}  // namespace
}  // namespace ddslam::transport
