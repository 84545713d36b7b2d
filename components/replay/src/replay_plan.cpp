// The DDS-free parts of a replay (see replay_plan.hpp).
#include "replay/replay_plan.hpp"

#include <algorithm>
#include <iterator>
#include <map>

#include "camera_mounts.hpp"
#include "common/topics.hpp"
#include "runtime/msg_conversions.hpp"
#include "transport/cdr.hpp"
#include "transport/topic_names.hpp"

namespace ddslam::replay {

Streams StreamsOf(const datasets::Dataset& dataset) {
  using Kind = datasets::ForwardedRecord::Kind;
  Streams s;
  for (const auto& r : dataset.records) {
    if (const auto* f = std::get_if<datasets::ForwardedRecord>(&r)) {  // a recording's own bytes
      s.scans = s.scans || f->kind == Kind::kScan;
      s.odometry = s.odometry || f->kind == Kind::kOdometry;
      s.images = s.images || f->kind == Kind::kImage;
      s.compressed = s.compressed || f->kind == Kind::kCompressedImage;
      s.info = s.info || f->kind == Kind::kCameraInfo;
      s.imu = s.imu || f->kind == Kind::kImu;
      s.clouds = s.clouds || f->kind == Kind::kCloud;
    }
    s.scans = s.scans || std::holds_alternative<datasets::LaserRecord>(r);
    s.odometry = s.odometry || std::holds_alternative<datasets::OdometryRecord>(r);
    s.landmarks = s.landmarks || std::holds_alternative<datasets::LandmarkRecord>(r);
    s.ticks = s.ticks || std::holds_alternative<datasets::WheelTicksRecord>(r);
    s.robot_sightings = s.robot_sightings || std::holds_alternative<datasets::RobotSightingRecord>(r);
    s.truth = s.truth || std::holds_alternative<datasets::GroundTruthRecord>(r);
    s.frames = s.frames || std::holds_alternative<datasets::CameraFrameRecord>(r);
    s.clouds = s.clouds || std::holds_alternative<datasets::CloudRecord>(r);
    s.imu = s.imu || std::holds_alternative<datasets::ImuRecord>(r);
  }
  s.recorded_mounts = !dataset.static_transforms_cdr.empty();
  return s;
}

TopicWaits::TopicWaits(const std::vector<std::string>& wait_for, std::string ros_namespace)
    : ros_namespace_(std::move(ros_namespace)) {
  for (const auto& topic : wait_for) wait_for_.push_back(Resolve(topic));
}

std::string TopicWaits::Resolve(std::string_view topic) const {
  return transport::ResolveTopicName(ros_namespace_, topic);
}

bool TopicWaits::Named(std::string_view topic) const {
  return std::find(wait_for_.begin(), wait_for_.end(), Resolve(topic)) != wait_for_.end();
}

bool TopicWaits::WaitedFor(std::string_view topic) const {
  const std::string name = Resolve(topic);
  if (name == Resolve(topics::kCameraGroundTruth)) return false;
  if (name == Resolve(topics::kGroundTruth) || name == Resolve(topics::kTfStatic)) return Named(name);
  return wait_for_.empty() || Named(name);
}

std::string WaitedTopics(const Streams& s, const TopicWaits& waits) {
  using namespace topics;
  std::string text;
  for (const auto& [present, topic] :
       {std::pair{s.scans, kScanRaw}, std::pair{s.odometry, kOdomRaw}, std::pair{s.landmarks, kLandmarks},
        std::pair{s.ticks, kJointStates}, std::pair{s.truth, kGroundTruth}, std::pair{s.mounts(), kTfStatic},
        std::pair{s.images_out(), kCameraImage}, std::pair{s.compressed, kCameraImageCompressed},
        std::pair{s.info_out(), kCameraInfo}, std::pair{s.clouds, kPoints}, std::pair{s.imu, kImu},
        std::pair{s.robot_sightings, kRobotSightings}}) {
    if (present && waits.WaitedFor(topic)) text += (text.empty() ? "" : ", ") + waits.Resolve(topic);
  }
  return text;
}

datasets::DatasetFrames NamespacedFrames(datasets::DatasetFrames frames, std::string_view ros_namespace) {
  for (std::string* frame : {&frames.odom, &frames.base, &frames.laser, &frames.camera, &frames.optical}) {
    *frame = transport::NamespacedFrame(ros_namespace, *frame);
  }
  return frames;
}

Span SpanOf(const std::vector<datasets::Record>& records, double start_s, double duration_s) {
  Span span;
  if (records.empty()) return span;
  double earliest = datasets::StampOf(records.front()), latest = earliest;
  for (const auto& r : records) {
    earliest = std::min(earliest, datasets::StampOf(r));
    latest = std::max(latest, datasets::StampOf(r));
  }
  span.earliest_s = earliest;
  span.first_s = earliest + start_s;
  span.last_s = duration_s > 0 ? span.first_s + duration_s : latest;
  return span;
}

void MergeGroundTruth(datasets::Dataset& dataset) {
  if (dataset.ground_truth.empty()) return;
  std::vector<datasets::Record> merged;
  merged.reserve(dataset.records.size() + dataset.ground_truth.size());
  std::merge(dataset.records.begin(), dataset.records.end(), dataset.ground_truth.begin(), dataset.ground_truth.end(),
             std::back_inserter(merged), [](const datasets::Record& a, const datasets::Record& b) {
               return datasets::StampOf(a) < datasets::StampOf(b);
             });
  dataset.records = std::move(merged);
}

tf2_msgs::msg::dds_::TFMessage_ MountTransforms(const datasets::Dataset& log, const Streams& streams) {
  const double first_stamp_s = log.records.empty() ? 0.0 : datasets::StampOf(log.records.front());
  tf2_msgs::msg::dds_::TFMessage_ mounts;
  if (streams.recorded_mounts) {
    std::map<std::string, geometry_msgs::msg::dds_::TransformStamped_> by_child;
    for (const auto& cdr : log.static_transforms_cdr) {
      tf2_msgs::msg::dds_::TFMessage_ recorded;
      if (!transport::DeserializeCdr(cdr->data(), cdr->size(), recorded)) continue;  // checked when read
      for (const auto& t : recorded.transforms()) by_child[t.child_frame_id()] = t;
    }
    for (const auto& [child, t] : by_child) mounts.transforms().push_back(t);
  } else if (streams.scans) {
    mounts = msgs::ToTfMessage(
        msgs::ToTransform(msgs::ToTime(first_stamp_s), log.frames.base, log.frames.laser, log.laser_mount));
  }
  if (streams.frames && !streams.recorded_mounts) {
    const datasets::SimulatedCamera& c = log.simulation->camera;
    const tf2_msgs::msg::dds_::TFMessage_ camera_mount =
        camera::CameraMountTransforms(first_stamp_s, log.frames.base, log.frames.camera, log.frames.optical,
                                      c.mount.x_m, c.mount.y_m, c.height_m, c.mount.yaw_rad);
    for (const auto& t : camera_mount.transforms()) mounts.transforms().push_back(t);
  }
  return mounts;
}

}  // namespace ddslam::replay
