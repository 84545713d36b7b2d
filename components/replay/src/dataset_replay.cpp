// Datasets and recordings to topics (see replay.hpp).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>
#include <tuple>

#include "camera/image_files.hpp"
#include "camera_frames.hpp"
#include "common/progress_bar.hpp"
#include "common/topics.hpp"
#include "replay/dataset_source.hpp"
#include "replay/record_messages.hpp"
#include "replay/replay.hpp"
#include "replay/replay_plan.hpp"
#include "runtime/component.hpp"
#include "runtime/msg_conversions.hpp"

namespace ddslam::replay {
namespace {

using namespace std::chrono;
using Kind = datasets::ForwardedRecord::Kind;

// How long a real-time replay stays after its last sample (see Replayer::Finish).
constexpr milliseconds kBestEffortLinger{1000};
constexpr seconds kAcknowledgeWithin{60};

// A publisher for one record kind, created only when the dataset has such records.
template <typename Message>
std::unique_ptr<transport::Publisher<Message>> PublisherIf(bool needed, transport::Node& node, std::string_view topic,
                                                           transport::QosProfile profile) {
  return needed ? node.CreatePublisher<Message>(topic, profile) : nullptr;
}

// Reads the dataset in the given or detected format, ground truth merged in; throws DatasetError.
datasets::Dataset Load(const ReplayConfig& o, const std::string& log_name) {
  DatasetRequest request;
  request.format = o.format;
  request.options.robot = o.robot;
  request.options.skip_bad_lines = o.skip_bad_lines;
  request.options.synthetic_scan_period_s = o.synthetic_scan_period_s;
  request.options.laser_mount = o.laser_mount;
  request.options.keep_file_order = o.file_order;
  request.bag.scan_topic = o.scan_topic;
  request.bag.odom_topic = o.odom_topic;
  request.bag.image_topic = o.image_topic;
  request.withhold_odometry = o.withhold_odometry;
  request.withhold_imu = o.withhold_imu;
  datasets::Dataset dataset = LoadDataset(o.dataset, request);
  if (!dataset.notes.empty()) std::cerr << log_name << ": " << dataset.notes << "\n";
  MergeGroundTruth(dataset);
  return dataset;
}

// What was sent of each stream, and what was not.
struct Counts {
  size_t scans = 0, odom = 0, landmarks = 0, ticks = 0, truth = 0, frames = 0, clouds = 0, imu = 0, failed = 0;
  size_t robot_sightings = 0;
  size_t unheard = 0;  // samples of topics not waited for, held back while nobody subscribed
  size_t out_of_order = 0;
};

// One dataset's publishers and the sending of its records.
class Replayer {
 public:
  Replayer(const ReplayConfig& config, const datasets::Dataset& log, transport::Node& node, std::string log_name);

  // False (and says so) when the waited-for topics have too few subscribers within wait_s.
  bool WaitForSubscribers();
  // The mounts, latched; false when a lossless, waited-for mount was not acknowledged.
  bool PublishMounts();
  void SendAll();
  // Lingers (real time) or waits for every acknowledgment (lossless); prints the summary.
  int Finish();

 private:
  template <typename Publisher>
  bool Heard(const Publisher& publisher) const {
    return waits_.WaitedFor(publisher->topic()) || publisher->MatchedCount() > 0;
  }
  // Publishes unless nobody waits for the topic and nobody listens (a lossless write would block).
  template <typename Publisher, typename Message>
  bool Send(Publisher& publisher, const Message& message, size_t& count) {
    if (!Heard(publisher)) {
      ++counts_.unheard;
      return true;
    }
    const bool sent = publisher->Publish(message);
    count += sent;
    return sent;
  }
  template <typename Publisher>
  bool Forward(Publisher& publisher, const datasets::ForwardedRecord& f, size_t& count) {
    if (!Heard(publisher)) {
      ++counts_.unheard;
      return true;
    }
    const bool sent = publisher->PublishCdr(f.cdr->data(), f.cdr->size());
    count += sent;
    return sent;
  }
  bool SendRecord(const datasets::Record& record);
  bool SendForwarded(const datasets::ForwardedRecord& f);
  bool SendFrame(const datasets::CameraFrameRecord& frame);
  bool Subscribed() const;
  bool AllAcknowledged() const;
  std::string Summary() const;

  const ReplayConfig& config_;
  const datasets::Dataset& log_;
  transport::Node& node_;
  const std::string log_name_;
  const Streams streams_;
  const TopicWaits waits_;
  std::optional<RenderedCamera> camera_;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::LaserScan_>> scans_;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::PointCloud2_>> clouds_;
  std::unique_ptr<transport::Publisher<nav_msgs::msg::dds_::Odometry_>> odom_;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::Imu_>> imu_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::LandmarkObservationArray_>> landmarks_;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::JointState_>> ticks_;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::Image_>> frames_;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::CompressedImage_>> compressed_frames_;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::CameraInfo_>> frame_info_;
  std::unique_ptr<transport::Publisher<tf2_msgs::msg::dds_::TFMessage_>> mount_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::LandmarkObservationArray_>> frame_truth_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::LandmarkObservationArray_>> robot_sightings_;
  std::unique_ptr<transport::Publisher<geometry_msgs::msg::dds_::PoseStamped_>> truth_;
  Counts counts_;
};

Replayer::Replayer(const ReplayConfig& config, const datasets::Dataset& log, transport::Node& node,
                   std::string log_name)
    : config_(config),
      log_(log),
      node_(node),
      log_name_(std::move(log_name)),
      streams_(StreamsOf(log)),
      waits_(config.WaitForTopics(), node.config().ros_namespace) {
  if (streams_.frames) camera_.emplace(*log.simulation);  // throws DatasetError if it cannot be rendered
  const auto profile = config.lossless ? transport::QosProfile::kLossless : transport::QosProfile::kSensor;
  using namespace topics;
  const Streams& s = streams_;
  scans_ = PublisherIf<sensor_msgs::msg::dds_::LaserScan_>(s.scans, node, kScanRaw, profile);
  odom_ = PublisherIf<nav_msgs::msg::dds_::Odometry_>(s.odometry, node, kOdomRaw, profile);
  clouds_ = PublisherIf<sensor_msgs::msg::dds_::PointCloud2_>(s.clouds, node, kPoints, profile);
  imu_ = PublisherIf<sensor_msgs::msg::dds_::Imu_>(s.imu, node, kImu, profile);
  landmarks_ = PublisherIf<ddslam_msgs::msg::dds_::LandmarkObservationArray_>(s.landmarks, node, kLandmarks, profile);
  ticks_ = PublisherIf<sensor_msgs::msg::dds_::JointState_>(s.ticks, node, kJointStates, profile);
  // Few and wanted whole by map_merge, which may start after the replay: lossless (transient local)
  // at any pace.
  robot_sightings_ = PublisherIf<ddslam_msgs::msg::dds_::LandmarkObservationArray_>(
      s.robot_sightings, node, kRobotSightings, transport::QosProfile::kLossless);
  frames_ = PublisherIf<sensor_msgs::msg::dds_::Image_>(s.images_out(), node, kCameraImage, profile);
  compressed_frames_ =
      PublisherIf<sensor_msgs::msg::dds_::CompressedImage_>(s.compressed, node, kCameraImageCompressed, profile);
  frame_info_ = PublisherIf<sensor_msgs::msg::dds_::CameraInfo_>(s.info_out(), node, kCameraInfo, profile);
  // The laser and camera mounts, latched: the consumers look them up by their data's frame.
  mount_ = PublisherIf<tf2_msgs::msg::dds_::TFMessage_>(s.mounts(), node, kTfStatic, transport::QosProfile::kLatched);
  frame_truth_ = PublisherIf<ddslam_msgs::msg::dds_::LandmarkObservationArray_>(s.frames, node, kCameraGroundTruth,
                                                                                transport::QosProfile::kSensor);
  // Ground truth is a tool's view: sent as the data is only when wait_for names it; else best effort.
  truth_ = PublisherIf<geometry_msgs::msg::dds_::PoseStamped_>(
      s.truth, node, kGroundTruth, waits_.WaitedFor(kGroundTruth) ? profile : transport::QosProfile::kSensor);
}

bool Replayer::Subscribed() const {
  const size_t wanted = config_.SubscribersWanted();
  const auto matched = [&](const auto& publisher) {
    return !publisher || !waits_.WaitedFor(publisher->topic()) || publisher->MatchedCount() >= wanted;
  };
  return matched(scans_) && matched(clouds_) && matched(imu_) && matched(odom_) && matched(landmarks_) &&
         matched(ticks_) && matched(robot_sightings_) && matched(truth_) && matched(mount_) && matched(frames_) &&
         matched(compressed_frames_) && matched(frame_info_);
}

bool Replayer::WaitForSubscribers() {
  if (config_.SubscribersWanted() == 0) return true;
  if (node_.SpinUntil([this] { return Subscribed(); }, duration_cast<nanoseconds>(duration<double>(config_.wait_s)))) {
    return true;
  }
  std::cerr << log_name_ << ": no subscriber for " << WaitedTopics(streams_, waits_) << " within " << config_.wait_s
            << " s\n";
  return false;
}

bool Replayer::PublishMounts() {
  if (!mount_) return true;
  mount_->Publish(MountTransforms(log_, streams_));
  // Lossless and waited for: the mount is with its readers before the first scan.
  if (config_.lossless && waits_.WaitedFor(topics::kTfStatic) && !mount_->WaitForAcknowledgments(kAcknowledgeWithin)) {
    std::cerr << log_name_ << ": " << mount_->topic() << " was not acknowledged within 60 s\n";
    return false;
  }
  return true;
}

bool Replayer::SendForwarded(const datasets::ForwardedRecord& f) {
  size_t info_sent = 0;
  switch (f.kind) {
    case Kind::kScan: return Forward(scans_, f, counts_.scans);
    case Kind::kOdometry: return Forward(odom_, f, counts_.odom);
    case Kind::kImage: return Forward(frames_, f, counts_.frames);
    case Kind::kCompressedImage: return Forward(compressed_frames_, f, counts_.frames);
    case Kind::kCameraInfo: return Forward(frame_info_, f, info_sent);
    case Kind::kImu: return Forward(imu_, f, counts_.imu);
    case Kind::kCloud: return Forward(clouds_, f, counts_.clouds);
  }
  return true;
}

// The camera_info first, then the frame (aruco holds frames until it has a calibration); a frame
// nobody receives is not rendered.
bool Replayer::SendFrame(const datasets::CameraFrameRecord& frame) {
  size_t info_count = 0, truth_count = 0;
  bool ok = true;
  if (Heard(frames_)) {
    ok = Send(frame_info_, camera_->Info(frame.stamp_s, log_.frames.optical), info_count) &&
         Send(frames_, camera_->Image(frame, log_.frames.optical), counts_.frames);
  } else {
    ++counts_.unheard;
  }
  if (Heard(frame_truth_)) {
    Send(frame_truth_, ToMessage(datasets::LandmarkRecord{frame.stamp_s, frame.visible}, log_), truth_count);
  }
  return ok;
}

bool Replayer::SendRecord(const datasets::Record& record) {
  if (const auto* f = std::get_if<datasets::ForwardedRecord>(&record)) return SendForwarded(*f);
  if (const auto* laser = std::get_if<datasets::LaserRecord>(&record)) {
    return Send(scans_, msgs::ToLaserScanMsg(*laser, log_.frames.laser), counts_.scans);
  }
  if (const auto* pose = std::get_if<datasets::OdometryRecord>(&record)) {
    return Send(odom_, ToMessage(*pose, log_), counts_.odom);
  }
  if (const auto* sighting = std::get_if<datasets::LandmarkRecord>(&record)) {
    return Send(landmarks_, ToMessage(*sighting, log_), counts_.landmarks);
  }
  if (const auto* seen = std::get_if<datasets::RobotSightingRecord>(&record)) {
    return Send(robot_sightings_, ToMessage(datasets::LandmarkRecord{seen->stamp_s, seen->sightings}, log_),
                counts_.robot_sightings);
  }
  if (const auto* wheels = std::get_if<datasets::WheelTicksRecord>(&record)) {
    return Send(ticks_, ToMessage(*wheels, log_), counts_.ticks);
  }
  if (const auto* reference = std::get_if<datasets::GroundTruthRecord>(&record)) {
    return Send(truth_, ToMessage(*reference), counts_.truth);
  }
  if (const auto* frame = std::get_if<datasets::CameraFrameRecord>(&record)) return SendFrame(*frame);
  if (const auto* cloud = std::get_if<datasets::CloudRecord>(&record)) {
    return Send(clouds_, ToMessage(*cloud, log_), counts_.clouds);
  }
  if (const auto* imu = std::get_if<datasets::ImuRecord>(&record))
    return Send(imu_, ToMessage(*imu, log_), counts_.imu);
  return true;
}

void Replayer::SendAll() {
  const Span span = SpanOf(log_.records, config_.start_s, config_.duration_s);
  ProgressBar progress(!config_.quiet);
  char progress_text[96];
  const auto wall_start = steady_clock::now();
  double previous = span.earliest_s;  // the newest stamp sent so far
  for (const auto& record : log_.records) {
    if (node_.stopped()) break;
    const double stamp = datasets::StampOf(record);
    if (stamp < span.first_s || stamp > span.last_s) continue;
    if (stamp < previous) ++counts_.out_of_order;
    previous = std::max(previous, stamp);
    if (!config_.lossless && config_.rate > 0) {  // pacing by the data's own stamps
      const duration<double> at(config_.PacedSendTime_s(stamp, span.first_s));
      if (config_.OnSharedClock()) {  // one clock for several replays
        std::this_thread::sleep_until(system_clock::time_point(duration_cast<system_clock::duration>(at)));
      } else {
        std::this_thread::sleep_until(wall_start + duration_cast<steady_clock::duration>(at));
      }
    }
    counts_.failed += !SendRecord(record);
    const double done_s = stamp - span.first_s, elapsed_s = progress.elapsed_s(), total_s = span.last_s - span.first_s;
    std::snprintf(progress_text, sizeof progress_text, "%.1f / %.1f s  x %.1f", done_s, total_s,
                  elapsed_s > 0 ? done_s / elapsed_s : 0.0);
    progress.Update(total_s > 0 ? done_s / total_s : 1.0, progress_text);
  }
  progress.Finish();
}

bool Replayer::AllAcknowledged() const {
  const auto acknowledged = [](const auto& publisher) {
    return !publisher || publisher->WaitForAcknowledgments(kAcknowledgeWithin);
  };
  return acknowledged(scans_) && acknowledged(clouds_) && acknowledged(imu_) && acknowledged(odom_) &&
         acknowledged(landmarks_) && acknowledged(ticks_) && acknowledged(robot_sightings_) && acknowledged(frames_) &&
         acknowledged(compressed_frames_) && acknowledged(frame_info_) &&
         (!waits_.WaitedFor(topics::kGroundTruth) || acknowledged(truth_));
}

std::string Replayer::Summary() const {
  using namespace topics;
  const Streams& s = streams_;
  std::string sent;
  for (const auto& [present, topic, count] :
       {std::tuple{s.scans, kScanRaw, counts_.scans}, std::tuple{s.clouds, kPoints, counts_.clouds},
        std::tuple{s.odometry, kOdomRaw, counts_.odom}, std::tuple{s.imu, kImu, counts_.imu},
        std::tuple{s.landmarks, kLandmarks, counts_.landmarks}, std::tuple{s.ticks, kJointStates, counts_.ticks},
        std::tuple{s.robot_sightings, kRobotSightings, counts_.robot_sightings},
        std::tuple{s.truth, kGroundTruth, counts_.truth}, std::tuple{s.images_out(), kCameraImage, counts_.frames},
        std::tuple{s.compressed, kCameraImageCompressed, counts_.frames}}) {
    if (present) sent += (sent.empty() ? " " : ", ") + node_.Resolve(topic) + " " + std::to_string(count);
  }
  return "sent" + sent + "; failed " + std::to_string(counts_.failed) +
         (counts_.unheard > 0 ? "; not sent (no subscriber) " + std::to_string(counts_.unheard) : std::string()) +
         "; skipped lines " + std::to_string(log_.skipped_lines) + "; out-of-order stamps " +
         std::to_string(counts_.out_of_order);
}

int Replayer::Finish() {
  // Best effort has no acknowledgment to wait for, and a reader drops the samples of a writer whose
  // participant it has heard leave: the vendors receive discovery and data on separate threads, so
  // leaving at once can lose the last samples still queued at a reader (seen: the last /odom_raw of
  // a real-time replay, 1 run in 15). A real-time replay stays a moment before it leaves.
  if (!config_.lossless) node_.SpinUntil([] { return false; }, kBestEffortLinger);
  // Every sample must reach the subscribers before this process (and its history) goes away.
  if (config_.lossless && !AllAcknowledged()) {
    std::cerr << log_name_ << ": subscribers did not acknowledge every sample within 60 s\n";
    ++counts_.failed;
  }
  std::cout << Summary() << std::endl;
  return counts_.failed == 0 ? kExitOk : kExitFailure;
}

}  // namespace

int ReplayDataset(const ReplayConfig& config, transport::Node& node, const std::string& log_name) {
  const std::string& path = config.dataset;
  if (camera::IsImageFolder(path) || camera::IsVideoFile(path)) return ReplayImages(config, node, log_name);
  datasets::Dataset log;
  try {
    log = Load(config, log_name);
  } catch (const datasets::DatasetError& e) {
    std::cerr << log_name << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  for (const auto& reason : log.skipped_reasons) std::cerr << log_name << ": skipped " << reason << "\n";
  log.frames = NamespacedFrames(log.frames, node.config().ros_namespace);
  if (log.records.empty()) {
    std::cerr << log_name << ": " << path << ": no laser, odometry or landmark records\n";
    return kExitBadInput;
  }
  std::optional<Replayer> replayer;
  try {
    replayer.emplace(config, log, node, log_name);
  } catch (const datasets::DatasetError& e) {
    std::cerr << log_name << ": " << path << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!replayer->WaitForSubscribers() || !replayer->PublishMounts()) return kExitFailure;
  replayer->SendAll();
  return replayer->Finish();
}

}  // namespace ddslam::replay
