#pragma once
// The parts of a replay that need no DDS: which streams a dataset has, whose subscribers are waited
// for, the span of stamps to send, ground truth merged into the stream, and the mounts that go out
// latched on /tf_static.
#include <string>
#include <string_view>
#include <vector>

#include "datasets/dataset.hpp"
#include "tf2_msgs.h"

namespace ddslam::replay {

// The dataset's frames as a replay in the (normalised) namespace publishes them: each prefixed
// (robot2/laser in /robot2), as the robot's drivers under that namespace would name them.
datasets::DatasetFrames NamespacedFrames(datasets::DatasetFrames frames, std::string_view ros_namespace);

// Which kinds of record a dataset holds, each one topic.
struct Streams {
  bool scans = false, odometry = false, landmarks = false, ticks = false, truth = false;
  bool robot_sightings = false;                           // sightings of the other robots (MRCLAM)
  bool clouds = false;                                    // a multi-ring laser's point clouds
  bool imu = false;                                       // an IMU's samples
  bool frames = false;                                    // simulated camera frames, rendered as they are sent
  bool images = false, compressed = false, info = false;  // a recording's own camera messages
  bool recorded_mounts = false;                           // a recording's /tf_static
  bool mounts() const { return scans || frames || recorded_mounts; }
  bool images_out() const { return frames || images; }
  bool info_out() const { return frames || info; }
};
Streams StreamsOf(const datasets::Dataset& dataset);

// Whose subscribers are waited for: every data topic unless `wait_for` names some; ground truth and
// /tf_static only when named; the camera's ground truth never (a tool's view). Names, given and asked
// about, resolve in the replay's namespace ("scan_raw" and "/robot2/scan_raw" are one in /robot2).
class TopicWaits {
 public:
  explicit TopicWaits(const std::vector<std::string>& wait_for, std::string ros_namespace = "");
  bool Named(std::string_view topic) const;
  bool WaitedFor(std::string_view topic) const;
  std::string Resolve(std::string_view topic) const;

 private:
  std::vector<std::string> wait_for_;  // resolved
  std::string ros_namespace_;
};

// The waited-for topics among those the streams publish, "a, b" (for the message when none came).
std::string WaitedTopics(const Streams& streams, const TopicWaits& waits);

// The stamps to send: from the earliest + start_s, for duration_s (0: to the latest). By the smallest
// and largest stamps, so a file out of stamp order still replays whole.
struct Span {
  double earliest_s = 0, first_s = 0, last_s = 0;
};
Span SpanOf(const std::vector<datasets::Record>& records, double start_s, double duration_s);

// Ground truth merged into the records by stamp (both are in stamp order).
void MergeGroundTruth(datasets::Dataset& dataset);

// What goes out latched on /tf_static: a recording's static transforms merged (a later one of a
// child replaces an earlier), else base -> laser at the first stamp, plus a simulated camera's mount.
tf2_msgs::msg::dds_::TFMessage_ MountTransforms(const datasets::Dataset& dataset, const Streams& streams);

}  // namespace ddslam::replay
