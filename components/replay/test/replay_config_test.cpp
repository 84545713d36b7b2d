// The replay's keys: the forms the graph and the verb pass (rate or lossless, X,Y,YAW or dataset,
// all or a topic list), and their errors.
#include "replay/replay_config.hpp"

#include <gtest/gtest.h>

#include "common/key_loader.hpp"

namespace ddslam::replay {
namespace {

ReplayConfig Load(const std::vector<std::string>& sets) {
  ConfigTree tree;
  for (const std::string& s : sets) tree.Set(s);
  ReplayConfig c = LoadKeys(ReplayKeys(), tree, "replay");
  tree.RejectUnknown();
  return c;
}

std::string ErrorOf(const std::vector<std::string>& sets) {
  try {
    Load(sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ReplayKeys, RateIsANumberOrLossless) {
  EXPECT_DOUBLE_EQ(Load({"replay.dataset=d", "replay.rate=2.5"}).rate, 2.5);
  EXPECT_FALSE(Load({"replay.dataset=d", "replay.rate=2.5"}).lossless);
  EXPECT_TRUE(Load({"replay.dataset=d", "replay.rate=lossless"}).lossless);
  EXPECT_EQ(ErrorOf({"replay.dataset=d", "replay.rate=0"}),
            "--set replay.rate: replay.rate: expected a number > 0 (1 = real time) or lossless, got '0'");
}

TEST(ReplayKeys, PacedReplaysOnOneClockSendEachStampAtItsSharedTime) {
  const ReplayConfig own = Load({"replay.dataset=d", "replay.rate=2"});
  EXPECT_FALSE(own.OnSharedClock());
  EXPECT_DOUBLE_EQ(own.PacedSendTime_s(110.0, 100.0), 5.0) << "after its own start";
  // Two robots' replays on one clock: the same stamp goes out at the same time, however they began.
  const ReplayConfig shared = Load({"replay.dataset=d", "replay.rate=2", "replay.clock_start_unix_s=1800000000",
                                    "replay.clock_origin_s=1248272000"});
  EXPECT_TRUE(shared.OnSharedClock());
  EXPECT_DOUBLE_EQ(shared.PacedSendTime_s(1248272010.0, 1248272004.0), 1800000005.0);
  EXPECT_DOUBLE_EQ(shared.PacedSendTime_s(1248272010.0, 1248272001.0), 1800000005.0);
  EXPECT_NE(ErrorOf({"replay.dataset=d", "replay.clock_start_unix_s=-1"}).find("replay.clock_start_unix_s"),
            std::string::npos);
}

TEST(ReplayKeys, TheLaserMountIsXYYawOrTheDatasets) {
  const ReplayConfig c = Load({"replay.dataset=d", "replay.laser_mount=0.1,-0.2,0.03"});
  ASSERT_TRUE(c.laser_mount.has_value());
  EXPECT_DOUBLE_EQ(c.laser_mount->y_m, -0.2);
  EXPECT_FALSE(Load({"replay.dataset=d", "replay.laser_mount=dataset"}).laser_mount.has_value());
  EXPECT_NE(ErrorOf({"replay.dataset=d", "replay.laser_mount=1,2"}).find("is not X,Y,YAW"), std::string::npos);
  EXPECT_NE(ErrorOf({"replay.dataset=d", "replay.laser_mount=1,x,2"}).find("is not X,Y,YAW"), std::string::npos);
}

TEST(ReplayKeys, WaitForIsAllOrTopics) {
  EXPECT_TRUE(Load({"replay.dataset=d"}).WaitForTopics().empty());
  EXPECT_EQ(Load({"replay.dataset=d", "replay.wait_for=/scan_raw,/odom_raw"}).WaitForTopics(),
            (std::vector<std::string>{"/scan_raw", "/odom_raw"}));
  EXPECT_EQ(Load({"replay.dataset=d", "replay.wait_for=scan_raw,/odom_raw"}).WaitForTopics(),
            (std::vector<std::string>{"scan_raw", "/odom_raw"}));  // relative: in the replay's namespace
  EXPECT_EQ(ErrorOf({"replay.dataset=d", "replay.wait_for=2scan"}),
            "--set replay.wait_for: replay.wait_for: topic '2scan': has a name token starting with a digit");
}

TEST(ReplayKeys, SubscribersWantedDefaultToOneWhenLossless) {
  EXPECT_EQ(Load({"replay.dataset=d"}).SubscribersWanted(), 0u);
  EXPECT_EQ(Load({"replay.dataset=d", "replay.lossless=true"}).SubscribersWanted(), 1u);
  EXPECT_EQ(Load({"replay.dataset=d", "replay.lossless=true", "replay.wait_subscribers=2"}).SubscribersWanted(), 2u);
}

TEST(ReplayKeys, TheDatasetIsRequiredAndAutoTopicsAreChosenByType) {
  EXPECT_EQ(ErrorOf({}), "(default): replay.dataset: required: the dataset to replay");
  EXPECT_EQ(Load({"replay.dataset=d", "replay.scan_topic=auto", "replay.odom_topic=/o"}).scan_topic, "");
  EXPECT_EQ(Load({"replay.dataset=d", "replay.odom_topic=/o"}).odom_topic, "/o");
}

}  // namespace
}  // namespace ddslam::replay
