// The DDS-free parts of a replay on real bundled data: streams, waits, span, ground truth, mounts.
#include "replay/replay_plan.hpp"

#include <gtest/gtest.h>

#include "common/topics.hpp"
#include "datasets/dataset.hpp"

namespace ddslam::replay {
namespace {

const std::string kIntel100 = std::string(DDSLAM_SOURCE_ROOT) + "/tests/data/carmen/intel-first100.clf.gz";
const std::string kMrclam = std::string(DDSLAM_SOURCE_ROOT) + "/tests/data/mrclam/Dataset6";

datasets::Dataset Read(const std::string& path) {
  return datasets::ReadDataset(path, datasets::DetectFormat(path), datasets::DatasetOptions{});
}

TEST(ReplayStreams, ACarmenLogHasScansOdometryAndTheLaserMount) {
  const Streams s = StreamsOf(Read(kIntel100));
  EXPECT_TRUE(s.scans);
  EXPECT_TRUE(s.odometry);
  EXPECT_FALSE(s.landmarks);
  EXPECT_FALSE(s.truth);
  EXPECT_FALSE(s.images_out());
  EXPECT_TRUE(s.mounts());
}

TEST(ReplayStreams, MrclamHasSightingsAndGroundTruthButNoScans) {
  datasets::Dataset d = Read(kMrclam);
  const size_t before = d.records.size();
  ASSERT_FALSE(d.ground_truth.empty());
  MergeGroundTruth(d);
  EXPECT_EQ(d.records.size(), before + d.ground_truth.size());
  for (size_t i = 1; i < d.records.size(); ++i) {
    ASSERT_LE(datasets::StampOf(d.records[i - 1]), datasets::StampOf(d.records[i])) << "record " << i;
  }
  const Streams s = StreamsOf(d);
  EXPECT_TRUE(s.landmarks);
  EXPECT_TRUE(s.truth);
  EXPECT_FALSE(s.scans);
  EXPECT_FALSE(s.mounts());
}

TEST(ReplayStreams, AWorldWithAnImuHasItsSamplesAndTheyAreWaitedForOnImu) {
  const datasets::Dataset d = Read(std::string(DDSLAM_SOURCE_ROOT) + "/config/sim/room_imu.yaml");
  const Streams s = StreamsOf(d);
  EXPECT_TRUE(s.imu);
  EXPECT_TRUE(s.scans);
  EXPECT_EQ(WaitedTopics(s, TopicWaits({"/imu"})), "/imu");
  EXPECT_FALSE(StreamsOf(Read(kIntel100)).imu);
  datasets::Dataset recorded;  // a recording's own Imu messages
  recorded.records.push_back(datasets::ForwardedRecord{1.0, datasets::ForwardedRecord::Kind::kImu, nullptr});
  EXPECT_TRUE(StreamsOf(recorded).imu);
}

TEST(ReplayWaits, EveryDataTopicUnlessSomeAreNamedGroundTruthAndMountsOnlyWhenNamed) {
  const TopicWaits all({});
  EXPECT_TRUE(all.WaitedFor(topics::kScanRaw));
  EXPECT_FALSE(all.WaitedFor(topics::kGroundTruth));
  EXPECT_FALSE(all.WaitedFor(topics::kTfStatic));
  EXPECT_FALSE(all.WaitedFor(topics::kCameraGroundTruth));
  const TopicWaits some({"/scan_raw", "/tf_static", "/camera/ground_truth"});
  EXPECT_TRUE(some.WaitedFor(topics::kScanRaw));
  EXPECT_FALSE(some.WaitedFor(topics::kOdomRaw));
  EXPECT_TRUE(some.WaitedFor(topics::kTfStatic));
  EXPECT_FALSE(some.WaitedFor(topics::kCameraGroundTruth));  // never: a tool's view
  // In a namespace, given names resolve in it: relative ones under it, absolute ones as they are.
  const TopicWaits robot2({"scan_raw", "/robot2/odom_raw", "/tf_static"}, "/robot2");
  EXPECT_TRUE(robot2.WaitedFor(topics::kScanRaw));
  EXPECT_TRUE(robot2.WaitedFor("/robot2/scan_raw"));
  EXPECT_TRUE(robot2.WaitedFor(topics::kOdomRaw));
  EXPECT_FALSE(robot2.WaitedFor(topics::kTfStatic));  // /robot2/tf_static was not named
  EXPECT_FALSE(robot2.WaitedFor(topics::kLandmarks));
  Streams s;
  s.scans = s.odometry = true;
  EXPECT_EQ(WaitedTopics(s, all), "/scan_raw, /odom_raw");
  EXPECT_EQ(WaitedTopics(s, some), "/scan_raw, /tf_static");
}

TEST(ReplaySpan, FromTheEarliestStampPlusTheStartForTheDuration) {
  const datasets::Dataset d = Read(kIntel100);
  const Span whole = SpanOf(d.records, 0, 0);
  double latest = whole.earliest_s;
  for (const auto& r : d.records) latest = std::max(latest, datasets::StampOf(r));
  EXPECT_DOUBLE_EQ(whole.first_s, whole.earliest_s);
  EXPECT_DOUBLE_EQ(whole.last_s, latest);
  const Span part = SpanOf(d.records, 2.0, 3.0);
  EXPECT_DOUBLE_EQ(part.first_s, whole.earliest_s + 2.0);
  EXPECT_DOUBLE_EQ(part.last_s, whole.earliest_s + 5.0);
  EXPECT_DOUBLE_EQ(SpanOf({}, 1, 1).last_s, 0.0);
}

TEST(ReplayMounts, ALogsLaserMountGoesOutAsBaseToLaserAtTheFirstStamp) {
  datasets::DatasetOptions options;
  options.laser_mount = grid::Pose2{0.1, -0.02, 0.03};
  const datasets::Dataset d = datasets::ReadDataset(kIntel100, datasets::Format::kCarmen, options);
  const auto mounts = MountTransforms(d, StreamsOf(d));
  ASSERT_EQ(mounts.transforms().size(), 1u);
  const auto& t = mounts.transforms()[0];
  EXPECT_EQ(t.header().frame_id(), d.frames.base);
  EXPECT_EQ(t.child_frame_id(), d.frames.laser);
  EXPECT_NEAR(t.transform().translation().x(), 0.1, 1e-12);
  EXPECT_NEAR(t.transform().translation().y(), -0.02, 1e-12);
  EXPECT_NEAR(t.header().stamp().sec() + t.header().stamp().nanosec() * 1e-9, datasets::StampOf(d.records.front()),
              1e-6);
}

// A replay in a namespace publishes the dataset's frames as that robot's drivers would name them.
TEST(ReplayFrames, InANamespaceEveryFrameCarriesItsPrefixAndAtTheRootNone) {
  const datasets::DatasetFrames root = NamespacedFrames({}, "");
  EXPECT_EQ(root.base, "base_link");
  EXPECT_EQ(root.optical, "camera_optical_frame");
  const datasets::DatasetFrames robot2 = NamespacedFrames({}, "/robot2");
  EXPECT_EQ(robot2.odom, "robot2/odom");
  EXPECT_EQ(robot2.base, "robot2/base_link");
  EXPECT_EQ(robot2.laser, "robot2/laser");
  EXPECT_EQ(robot2.camera, "robot2/camera_link");
  EXPECT_EQ(robot2.optical, "robot2/camera_optical_frame");
}

}  // namespace
}  // namespace ddslam::replay
