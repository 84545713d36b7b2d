// `ddslam replay DATASET`: publishes a dataset as a robot's drivers would, with the original stamps,
// paced by the stamps (--rate) or as fast as the slowest lossless subscriber takes (--lossless).
// CARMEN logs: /scan_raw LaserScan and /odom_raw Odometry (pose). CoreSLAM logs: /scan_raw and
// /joint_states JointState (the wheel encoder counts; the odometry process's wheel_ticks input).
// MRCLAM (a directory, --robot N): /odom_raw Odometry carrying the wheel velocities in its twist
// (the odometry process's velocity input) and /landmarks LandmarkObservationArray (the dataset's
// sightings are already detections). Simulated worlds: /scan_raw, /odom_raw (pose), /landmarks.
// Simulated worlds with a camera: /camera/image_raw frames rendered as they are sent,
// /camera/camera_info with each, the camera mount on /tf_static, and each frame's ground truth
// (markers in view, true range and bearing) on /camera/ground_truth (best effort, never waited for).
// Image folders and video files: /camera/image_raw (or /compressed with --compressed) and
// /camera/camera_info (--calibration FILE; uncalibrated otherwise), stamped by the files' clock
// (--fps for folders, or --stamps FILE).
// Datasets with ground truth (MRCLAM, simulated) also send /ground_truth PoseStamped (frame
// `world`, best effort, never waited for: a tool's view, not an input of the graph).
// What the dataset knows of its robot goes out with it: the laser mount on /tf_static (latched,
// base -> laser in the dataset's frame names), and velocity-only odometry marked as such (pose
// covariance[0] = -1, "not provided"), so the odometry process's `input: auto` integrates it.
#include "replay_verb.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <map>
#include <thread>
#include <tuple>

#include "camera/calibration_file.hpp"
#include "camera/image_source.hpp"
#include "cli_args.hpp"
#include "cli_node.hpp"
#include "common/component.hpp"
#include "common/msg_conversions.hpp"
#include "common/topics.hpp"
#include "dataset_loader.hpp"
#include "datasets/camera_renderer.hpp"
#include "datasets/dataset.hpp"
#include "ddslam_msgs.h"
#include "geometry_msgs.h"
#include "image_messages.hpp"
#include "nav_msgs.h"
#include "progress_bar.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "transport/cdr.hpp"
#include "transport/node.hpp"

namespace ddslam::cli {
namespace {

using namespace std::chrono;

// Options of one replay (flags parsed here; dds.* through the usual layers).
struct ReplayOptions {
  double rate = 1.0;
  bool lossless = false;
  double start_s = 0;
  double duration_s = 0;  // 0: to the end
  bool quiet = false;
  bool skip_bad_lines = false;
  int64_t wait_subscribers = -1;  // -1: 1 when lossless, 0 otherwise
  double wait_s = 30;
  std::string format = "auto";
  int robot = 1;  // MRCLAM: which robot; single-robot formats accept only 1
  // CARMEN and CoreSLAM logs are read into stamp order (datasets/stamp_order.hpp); this publishes them
  // as logged instead, out-of-order stamps and all (to try a live graph's order rules).
  bool file_order = false;
  // Topics whose subscribers must be there before sending (--wait-for a,b; empty: every topic sent).
  std::vector<std::string> wait_for;
  double synthetic_scan_period_s = 0.1;    // CARMEN logs whose stamps are degenerate replay on this clock
  std::optional<grid::Pose2> laser_mount;  // CARMEN and CoreSLAM logs: in place of the format's
  // Image folders and videos.
  std::string calibration;  // a calibration file for their camera_info
  bool compressed = false;  // jpeg on /camera/image_raw/compressed instead of raw frames
  double image_fps = 10;    // folders without a stamps file
  std::string stamps_file;
  // rosbag2 recordings: the topics to take (empty: chosen by type).
  std::string scan_topic;
  std::string odom_topic;
  std::string image_topic;
};

// The simulated camera's optical frame and its parent (the mount), as the camera process names them.
constexpr const char* kCameraFrame = "camera_link";
constexpr const char* kOpticalFrame = "camera_optical_frame";
// How long a real-time replay stays after its last sample (see the end of Replay).
constexpr milliseconds kBestEffortLinger{1000};

// "all" -> {}; "/scan_raw,/odom_raw" -> the topics.
std::vector<std::string> TopicList(const std::string& text) {
  std::vector<std::string> out;
  if (text == "all") return out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    if (comma > start) out.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  if (out.empty()) throw std::invalid_argument("--wait-for: expected 'all' or topic names separated by commas");
  return out;
}

nav_msgs::msg::dds_::Odometry_ ToMessage(const datasets::OdometryRecord& r, const datasets::Dataset& d) {
  const bool velocities_only = d.odometry == datasets::OdometryKind::kVelocity;
  nav_msgs::msg::dds_::Odometry_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id(d.frames.odom);
  m.child_frame_id(d.frames.base);
  m.pose().pose(msgs::ToPose(velocities_only ? grid::Pose2{} : r.pose));
  if (velocities_only) m.pose().covariance()[0] = -1.0;  // the pose is not provided
  m.twist().twist().linear().x(r.linear_mps);
  m.twist().twist().angular().z(r.angular_radps);
  return m;
}

ddslam_msgs::msg::dds_::LandmarkObservationArray_ ToMessage(const datasets::LandmarkRecord& r,
                                                            const datasets::Dataset& d) {
  ddslam_msgs::msg::dds_::LandmarkObservationArray_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id(d.frames.base);
  for (const auto& s : r.sightings) {
    ddslam_msgs::msg::dds_::LandmarkObservation_ o;
    o.marker_id(s.id);
    o.range_m(s.range_m);
    o.bearing_rad(s.bearing_rad);  // covariance left 0: unspecified, the backend's own applies
    m.observations().push_back(o);
  }
  return m;
}

geometry_msgs::msg::dds_::PoseStamped_ ToMessage(const datasets::GroundTruthRecord& r) {
  geometry_msgs::msg::dds_::PoseStamped_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id("world");
  m.pose(msgs::ToPose(r.pose));
  return m;
}

sensor_msgs::msg::dds_::JointState_ ToMessage(const datasets::WheelTicksRecord& r, const datasets::Dataset& d) {
  sensor_msgs::msg::dds_::JointState_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id(d.frames.base);
  m.name({"wheel_left_joint", "wheel_right_joint"});
  m.position({static_cast<double>(r.left_ticks), static_cast<double>(r.right_ticks)});  // raw counts
  return m;
}

// Reads the dataset in the given or detected format; throws DatasetError.
datasets::Dataset Load(const ReplayOptions& o, const std::string& path) {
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
  datasets::Dataset dataset = LoadDataset(path, request);
  if (!dataset.notes.empty()) std::cerr << "ddslam replay: " << dataset.notes << "\n";
  if (!dataset.ground_truth.empty()) {  // into the stream by stamp (these formats are in stamp order)
    std::vector<datasets::Record> merged;
    merged.reserve(dataset.records.size() + dataset.ground_truth.size());
    std::merge(dataset.records.begin(), dataset.records.end(), dataset.ground_truth.begin(), dataset.ground_truth.end(),
               std::back_inserter(merged), [](const datasets::Record& a, const datasets::Record& b) {
                 return datasets::StampOf(a) < datasets::StampOf(b);
               });
    dataset.records = std::move(merged);
  }
  return dataset;
}

// A publisher for one record kind, created only when the dataset has such records.
template <typename Message>
std::unique_ptr<transport::Publisher<Message>> PublisherIf(bool needed, transport::Node& node, std::string_view topic,
                                                           transport::QosProfile profile) {
  return needed ? node.CreatePublisher<Message>(topic, profile) : nullptr;
}

// An image folder or a video as a dataset: its frames with their camera_info, paced by their stamps
// (or lossless), every subscriber of the image topic waited for as for any dataset.
int ReplayImages(const ReplayOptions& o, const std::string& path, transport::Node& node) {
  camera::SourceSettings settings;
  settings.fps = o.image_fps;
  settings.stamps_file = o.stamps_file;
  std::unique_ptr<camera::ImageSource> source;
  camera::CameraCalibration calibration;
  try {
    source = camera::OpenImageSource(path, settings);
    if (!o.calibration.empty()) calibration = camera::LoadCalibrationFile(o.calibration);
  } catch (const std::runtime_error& e) {
    std::cerr << "ddslam replay: " << e.what() << "\n";
    return kExitBadInput;
  }
  const auto profile = o.lossless ? transport::QosProfile::kLossless : transport::QosProfile::kSensor;
  const std::string_view image_topic = o.compressed ? topics::kCameraImageCompressed : topics::kCameraImage;
  auto raw = PublisherIf<sensor_msgs::msg::dds_::Image_>(!o.compressed, node, image_topic, profile);
  auto jpeg = PublisherIf<sensor_msgs::msg::dds_::CompressedImage_>(o.compressed, node, image_topic, profile);
  auto info = node.CreatePublisher<sensor_msgs::msg::dds_::CameraInfo_>(topics::kCameraInfo, profile);
  const size_t wanted = static_cast<size_t>(o.wait_subscribers >= 0 ? o.wait_subscribers : (o.lossless ? 1 : 0));
  const auto matched = [&] { return (raw ? raw->MatchedCount() : jpeg->MatchedCount()) >= wanted; };
  if (wanted > 0 && !node.SpinUntil(matched, duration_cast<nanoseconds>(duration<double>(o.wait_s)))) {
    std::cerr << "ddslam replay: no subscriber for " << image_topic << " within " << o.wait_s << " s\n";
    return kExitFailure;
  }
  std::cerr << "ddslam replay: " << source->Describe() << (o.calibration.empty() ? ", uncalibrated" : "") << "\n";
  const auto wall_start = steady_clock::now();
  double first_s = -1;
  size_t sent = 0, failed = 0;
  bool size_warned = false;
  while (!node.stopped()) {
    std::optional<camera::Frame> frame = source->Next();
    if (!frame) break;
    if (first_s < 0) first_s = frame->stamp_s;
    if (frame->stamp_s - first_s < o.start_s) continue;
    if (o.duration_s > 0 && frame->stamp_s - first_s > o.start_s + o.duration_s) break;
    if (!o.lossless) {
      std::this_thread::sleep_until(wall_start + duration_cast<steady_clock::duration>(duration<double>(
                                                     (frame->stamp_s - first_s - o.start_s) / o.rate)));
    }
    const camera::CameraCalibration frame_info = camera::CalibrationForFrame(
        o.calibration.empty() ? nullptr : &calibration, frame->image.cols, frame->image.rows);
    if (!size_warned && !o.calibration.empty()) {
      const std::string warning = camera::CheckFrameSize(calibration, frame->image.cols, frame->image.rows);
      if (!warning.empty()) std::cerr << "ddslam replay: " << o.calibration << ": " << warning << "\n";
      size_warned = true;
    }
    bool ok = info->Publish(camera::ToCameraInfoMsg(frame_info, frame->stamp_s, kOpticalFrame));
    ok = ok && (raw ? raw->Publish(camera::ToImageMsg(frame->image, frame->stamp_s, kOpticalFrame))
                    : jpeg->Publish(camera::ToCompressedMsg(frame->image, frame->stamp_s, kOpticalFrame, 90)));
    sent += ok;
    failed += !ok;
  }
  if (o.lossless && !((raw ? raw->WaitForAcknowledgments(seconds(60)) : jpeg->WaitForAcknowledgments(seconds(60))) &&
                      info->WaitForAcknowledgments(seconds(60)))) {
    std::cerr << "ddslam replay: subscribers did not acknowledge every frame within 60 s\n";
    ++failed;
  }
  std::cout << "sent " << image_topic << " " << sent << ", " << topics::kCameraInfo << " " << sent << "; failed "
            << failed << std::endl;
  return failed == 0 ? kExitOk : kExitFailure;
}

int Replay(const ReplayOptions& o, const std::string& path, transport::Node& node) {
  if (camera::IsImageFolder(path) || camera::IsVideoFile(path)) return ReplayImages(o, path, node);
  datasets::Dataset log;
  try {
    log = Load(o, path);
  } catch (const datasets::DatasetError& e) {
    std::cerr << "ddslam replay: " << e.what() << "\n";
    return kExitBadInput;
  }
  for (const auto& reason : log.skipped_reasons) std::cerr << "ddslam replay: skipped " << reason << "\n";
  if (log.records.empty()) {
    std::cerr << "ddslam replay: " << path << ": no laser, odometry or landmark records\n";
    return kExitBadInput;
  }
  bool has_scans = false, has_odometry = false, has_landmarks = false, has_ticks = false, has_truth = false,
       has_frames = false, has_images = false, has_compressed = false, has_info = false;
  using Kind = datasets::ForwardedRecord::Kind;
  for (const auto& r : log.records) {
    if (const auto* f = std::get_if<datasets::ForwardedRecord>(&r)) {  // a recording's own bytes
      has_scans = has_scans || f->kind == Kind::kScan;
      has_odometry = has_odometry || f->kind == Kind::kOdometry;
      has_images = has_images || f->kind == Kind::kImage;
      has_compressed = has_compressed || f->kind == Kind::kCompressedImage;
      has_info = has_info || f->kind == Kind::kCameraInfo;
    }
    has_scans = has_scans || std::holds_alternative<datasets::LaserRecord>(r);
    has_odometry = has_odometry || std::holds_alternative<datasets::OdometryRecord>(r);
    has_landmarks = has_landmarks || std::holds_alternative<datasets::LandmarkRecord>(r);
    has_ticks = has_ticks || std::holds_alternative<datasets::WheelTicksRecord>(r);
    has_truth = has_truth || std::holds_alternative<datasets::GroundTruthRecord>(r);
    has_frames = has_frames || std::holds_alternative<datasets::CameraFrameRecord>(r);
  }
  std::optional<datasets::CameraRenderer> renderer;
  if (has_frames) {
    try {
      renderer.emplace(*log.simulation);
    } catch (const datasets::DatasetError& e) {
      std::cerr << "ddslam replay: " << path << ": " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  const auto profile = o.lossless ? transport::QosProfile::kLossless : transport::QosProfile::kSensor;
  using namespace topics;
  auto scans = PublisherIf<sensor_msgs::msg::dds_::LaserScan_>(has_scans, node, kScanRaw, profile);
  auto odom = PublisherIf<nav_msgs::msg::dds_::Odometry_>(has_odometry, node, kOdomRaw, profile);
  auto landmarks =
      PublisherIf<ddslam_msgs::msg::dds_::LandmarkObservationArray_>(has_landmarks, node, kLandmarks, profile);
  auto ticks = PublisherIf<sensor_msgs::msg::dds_::JointState_>(has_ticks, node, kJointStates, profile);
  auto frames = PublisherIf<sensor_msgs::msg::dds_::Image_>(has_frames || has_images, node, kCameraImage, profile);
  auto compressed_frames =
      PublisherIf<sensor_msgs::msg::dds_::CompressedImage_>(has_compressed, node, kCameraImageCompressed, profile);
  auto frame_info =
      PublisherIf<sensor_msgs::msg::dds_::CameraInfo_>(has_frames || has_info, node, kCameraInfo, profile);
  // Ground truth is a tool's view: waited for only when --wait-for names it, and then sent as the
  // data is (lossless with --lossless); otherwise best effort while someone listens.
  const auto named = [&o](std::string_view topic) {
    return std::find(o.wait_for.begin(), o.wait_for.end(), topic) != o.wait_for.end();
  };
  // Ground truth and the laser mount are waited for only when named.
  const auto waited_for = [&o, &named](std::string_view topic) {
    if (topic == kCameraGroundTruth) return false;
    return topic == kGroundTruth || topic == kTfStatic ? named(topic) : o.wait_for.empty() || named(topic);
  };
  // The laser and camera mounts, latched: the consumers look them up by their data's frame.
  const bool recorded_mounts = !log.static_transforms_cdr.empty();
  auto mount = PublisherIf<tf2_msgs::msg::dds_::TFMessage_>(has_scans || has_frames || recorded_mounts, node, kTfStatic,
                                                            transport::QosProfile::kLatched);
  auto frame_truth = PublisherIf<ddslam_msgs::msg::dds_::LandmarkObservationArray_>(
      has_frames, node, kCameraGroundTruth, transport::QosProfile::kSensor);
  auto truth = PublisherIf<geometry_msgs::msg::dds_::PoseStamped_>(
      has_truth, node, kGroundTruth, waited_for(kGroundTruth) ? profile : transport::QosProfile::kSensor);
  const size_t wanted = static_cast<size_t>(o.wait_subscribers >= 0 ? o.wait_subscribers : (o.lossless ? 1 : 0));
  const auto matched = [wanted, &waited_for](const auto& publisher) {
    return !publisher || !waited_for(publisher->topic()) || publisher->MatchedCount() >= wanted;
  };
  const auto acknowledged = [](const auto& publisher) {
    return !publisher || publisher->WaitForAcknowledgments(seconds(60));
  };
  const auto subscribed = [&] {
    return matched(scans) && matched(odom) && matched(landmarks) && matched(ticks) && matched(truth) &&
           matched(mount) && matched(frames) && matched(compressed_frames) && matched(frame_info);
  };
  std::string topics;
  for (const auto& [present, topic] :
       {std::pair{has_scans, kScanRaw}, std::pair{has_odometry, kOdomRaw}, std::pair{has_landmarks, kLandmarks},
        std::pair{has_ticks, kJointStates}, std::pair{has_truth, kGroundTruth},
        std::pair{has_scans || has_frames || recorded_mounts, kTfStatic},
        std::pair{has_frames || has_images, kCameraImage}, std::pair{has_compressed, kCameraImageCompressed},
        std::pair{has_frames || has_info, kCameraInfo}}) {
    if (present && waited_for(topic)) topics += (topics.empty() ? "" : ", ") + std::string(topic);
  }
  if (wanted > 0 && !node.SpinUntil(subscribed, duration_cast<nanoseconds>(duration<double>(o.wait_s)))) {
    std::cerr << "ddslam replay: no subscriber for " << topics << " within " << o.wait_s << " s\n";
    return kExitFailure;
  }
  if (mount) {
    const double first_stamp_s = datasets::StampOf(log.records.front());
    tf2_msgs::msg::dds_::TFMessage_ mounts;
    if (recorded_mounts) {
      // A recording's static transforms, merged into one latched message (a later one of the same
      // child replaces an earlier), as its several /tf_static publishers left them.
      std::map<std::string, geometry_msgs::msg::dds_::TransformStamped_> by_child;
      for (const auto& cdr : log.static_transforms_cdr) {
        tf2_msgs::msg::dds_::TFMessage_ recorded;
        if (!transport::DeserializeCdr(cdr->data(), cdr->size(), recorded)) continue;  // checked when read
        for (const auto& t : recorded.transforms()) by_child[t.child_frame_id()] = t;
      }
      for (const auto& [child, t] : by_child) mounts.transforms().push_back(t);
    } else if (has_scans) {
      mounts = msgs::ToTfMessage(
          msgs::ToTransform(msgs::ToTime(first_stamp_s), log.frames.base, log.frames.laser, log.laser_mount));
    }
    if (has_frames && !recorded_mounts) {
      const datasets::SimulatedCamera& c = log.simulation->camera;
      const tf2_msgs::msg::dds_::TFMessage_ camera_mount =
          camera::CameraMountTransforms(first_stamp_s, log.frames.base, kCameraFrame, kOpticalFrame, c.mount.x_m,
                                        c.mount.y_m, c.height_m, c.mount.yaw_rad);
      for (const auto& t : camera_mount.transforms()) mounts.transforms().push_back(t);
    }
    mount->Publish(mounts);
    // Lossless and waited for: the mount is with its readers before the first scan.
    if (o.lossless && waited_for(kTfStatic) && !acknowledged(mount)) {
      std::cerr << "ddslam replay: " << kTfStatic << " was not acknowledged within 60 s\n";
      return kExitFailure;
    }
  }

  // The span by the smallest and largest stamps: a file out of stamp order still replays whole.
  double earliest = datasets::StampOf(log.records.front()), latest = earliest;
  for (const auto& r : log.records) {
    earliest = std::min(earliest, datasets::StampOf(r));
    latest = std::max(latest, datasets::StampOf(r));
  }
  const double first = earliest + o.start_s;
  const double last = o.duration_s > 0 ? first + o.duration_s : latest;
  ProgressBar progress(!o.quiet);
  char progress_text[96];
  const auto wall_start = steady_clock::now();
  size_t sent_scans = 0, sent_odom = 0, sent_landmarks = 0, sent_ticks = 0, sent_truth = 0, sent_frames = 0, failed = 0;
  const camera::CameraCalibration calibration = renderer ? renderer->Calibration() : camera::CameraCalibration{};
  size_t unheard = 0;          // samples of topics not waited for, held back while nobody subscribed
  double previous = earliest;  // the newest stamp sent so far
  size_t out_of_order = 0;
  for (const auto& record : log.records) {
    if (node.stopped()) break;
    const double stamp = datasets::StampOf(record);
    if (stamp < first || stamp > last) continue;
    if (stamp < previous) ++out_of_order;
    previous = std::max(previous, stamp);
    if (!o.lossless && o.rate > 0) {  // pacing by the data's own stamps
      std::this_thread::sleep_until(wall_start +
                                    duration_cast<steady_clock::duration>(duration<double>((stamp - first) / o.rate)));
    }
    // A topic nobody waits for is sent only while it has a subscriber (a lossless write with none
    // would block); ground truth goes out best effort.
    const auto heard = [&](const auto& publisher) {
      return waited_for(publisher->topic()) || publisher->MatchedCount() > 0;
    };
    const auto send = [&](auto& publisher, const auto& message, size_t& count) {
      if (!heard(publisher)) {
        ++unheard;
        return true;
      }
      const bool sent = publisher->Publish(message);
      count += sent;
      return sent;
    };
    bool ok = true;
    // A recording's message: its own bytes, on the topic of its kind.
    const auto forward = [&](auto& publisher, const datasets::ForwardedRecord& f, size_t& count) {
      if (!heard(publisher)) {
        ++unheard;
        return true;
      }
      const bool sent = publisher->PublishCdr(f.cdr->data(), f.cdr->size());
      count += sent;
      return sent;
    };
    size_t info_sent = 0;
    if (const auto* f = std::get_if<datasets::ForwardedRecord>(&record)) {
      switch (f->kind) {
        case Kind::kScan: ok = forward(scans, *f, sent_scans); break;
        case Kind::kOdometry: ok = forward(odom, *f, sent_odom); break;
        case Kind::kImage: ok = forward(frames, *f, sent_frames); break;
        case Kind::kCompressedImage: ok = forward(compressed_frames, *f, sent_frames); break;
        case Kind::kCameraInfo: ok = forward(frame_info, *f, info_sent); break;
      }
    } else if (const auto* laser = std::get_if<datasets::LaserRecord>(&record)) {
      ok = send(scans, msgs::ToLaserScanMsg(*laser, log.frames.laser), sent_scans);
    } else if (const auto* pose = std::get_if<datasets::OdometryRecord>(&record)) {
      ok = send(odom, ToMessage(*pose, log), sent_odom);
    } else if (const auto* sighting = std::get_if<datasets::LandmarkRecord>(&record)) {
      ok = send(landmarks, ToMessage(*sighting, log), sent_landmarks);
    } else if (const auto* wheels = std::get_if<datasets::WheelTicksRecord>(&record)) {
      ok = send(ticks, ToMessage(*wheels, log), sent_ticks);
    } else if (const auto* reference = std::get_if<datasets::GroundTruthRecord>(&record)) {
      ok = send(truth, ToMessage(*reference), sent_truth);
    } else if (const auto* frame = std::get_if<datasets::CameraFrameRecord>(&record)) {
      // The camera_info first, then the frame (aruco holds frames until it has a calibration);
      // a frame nobody receives is not rendered.
      size_t info_count = 0, truth_count = 0;
      if (heard(frames)) {
        ok = send(frame_info, camera::ToCameraInfoMsg(calibration, frame->stamp_s, kOpticalFrame), info_count) &&
             send(frames, camera::ToImageMsg(renderer->Render(*frame), frame->stamp_s, kOpticalFrame), sent_frames);
      } else {
        ++unheard;
      }
      if (heard(frame_truth))
        send(frame_truth, ToMessage(datasets::LandmarkRecord{frame->stamp_s, frame->visible}, log), truth_count);
    }
    failed += !ok;
    const double done_s = stamp - first, elapsed_s = progress.elapsed_s();
    std::snprintf(progress_text, sizeof progress_text, "%.1f / %.1f s  x %.1f", done_s, last - first,
                  elapsed_s > 0 ? done_s / elapsed_s : 0.0);
    progress.Update(last > first ? done_s / (last - first) : 1.0, progress_text);
  }
  progress.Finish();
  // Best effort has no acknowledgment to wait for, and a reader drops the samples of a writer whose
  // participant it has heard leave: the vendors receive discovery and data on separate threads, so
  // leaving at once can lose the last samples still queued at a reader (seen: the last /odom_raw of
  // a real-time replay, 1 run in 15). A real-time replay stays a moment before it leaves.
  if (!o.lossless) node.SpinUntil([] { return false; }, kBestEffortLinger);
  // Every sample must reach the subscribers before this process (and its history) goes away.
  if (o.lossless && !(acknowledged(scans) && acknowledged(odom) && acknowledged(landmarks) && acknowledged(ticks) &&
                      acknowledged(frames) && acknowledged(compressed_frames) && acknowledged(frame_info) &&
                      (!waited_for(kGroundTruth) || acknowledged(truth)))) {
    std::cerr << "ddslam replay: subscribers did not acknowledge every sample within 60 s\n";
    ++failed;
  }
  std::string sent;
  for (const auto& [present, topic, count] :
       {std::tuple{has_scans, kScanRaw, sent_scans}, std::tuple{has_odometry, kOdomRaw, sent_odom},
        std::tuple{has_landmarks, kLandmarks, sent_landmarks}, std::tuple{has_ticks, kJointStates, sent_ticks},
        std::tuple{has_truth, kGroundTruth, sent_truth},
        std::tuple{has_frames || has_images, kCameraImage, sent_frames},
        std::tuple{has_compressed, kCameraImageCompressed, sent_frames}}) {
    if (present) sent += (sent.empty() ? " " : ", ") + std::string(topic) + " " + std::to_string(count);
  }
  std::cout << "sent" << sent << "; failed " << failed
            << (unheard > 0 ? "; not sent (no subscriber) " + std::to_string(unheard) : std::string())
            << "; skipped lines " << log.skipped_lines << "; out-of-order stamps " << out_of_order << std::endl;
  return failed == 0 ? kExitOk : kExitFailure;
}

}  // namespace

int ReplayMain(int argc, char** argv) {
  ReplayOptions options;
  CliArgs args(argc, argv);
  try {
    if (const auto rate = args.Value("--rate")) {
      if (*rate == "lossless") {
        options.lossless = true;  // so a launch graph can choose by one argument
      } else {
        options.rate = CliArgs::ParseNumber("--rate", *rate);
      }
    }
    options.lossless = args.Flag("--lossless") || options.lossless;
    options.start_s = args.Number("--start", options.start_s);
    options.duration_s = args.Number("--duration", options.duration_s);
    options.quiet = args.Flag("--quiet");
    options.skip_bad_lines = args.Flag("--skip-bad-lines");
    if (const auto policy = args.Value("--bad-lines")) {  // the launch graph's spelling: stop | skip
      if (*policy != "stop" && *policy != "skip") throw std::invalid_argument("--bad-lines: stop or skip");
      options.skip_bad_lines = options.skip_bad_lines || *policy == "skip";
    }
    options.wait_subscribers = args.Integer("--wait-subscribers", options.wait_subscribers, -1, 1000);
    options.wait_s = args.Number("--wait-s", options.wait_s);
    options.format = args.Value("--format").value_or(options.format);
    options.robot = static_cast<int>(args.Integer("--robot", options.robot, 1, 1000));
    options.file_order = args.Flag("--file-order");
    args.Flag("--sort-stamps");  // the default since logs are read in stamp order; still accepted
    if (const auto topics = args.Value("--wait-for")) options.wait_for = TopicList(*topics);
    options.synthetic_scan_period_s = args.Number("--synthetic-scan-period", options.synthetic_scan_period_s);
    options.laser_mount = args.Pose("--laser-mount", "dataset");
    options.calibration = args.Value("--calibration").value_or("");
    options.compressed = args.Flag("--compressed");
    options.image_fps = args.Number("--fps", options.image_fps);
    options.stamps_file = args.Value("--stamps").value_or("");
    options.scan_topic = args.Value("--scan-topic").value_or("");
    options.odom_topic = args.Value("--odom-topic").value_or("");
    options.image_topic = args.Value("--image-topic").value_or("");
    if (options.image_topic == "auto") options.image_topic.clear();
    if (options.scan_topic == "auto") options.scan_topic.clear();
    if (options.odom_topic == "auto") options.odom_topic.clear();
    if (!(options.image_fps > 0) || !std::isfinite(options.image_fps)) throw std::invalid_argument("--fps must be > 0");
    if (!(options.rate > 0) || !std::isfinite(options.rate)) throw std::invalid_argument("--rate must be > 0");
    if (!(options.synthetic_scan_period_s > 0)) throw std::invalid_argument("--synthetic-scan-period must be > 0");
    if (!(options.wait_s >= 0)) throw std::invalid_argument("--wait-s must be >= 0");
  } catch (const std::invalid_argument& e) {
    std::cerr << "ddslam replay: bad option: " << e.what() << "\n";
    return kExitConfig;
  }
  std::vector<char*> rest = args.Rest();
  return RunComponent<ReplayOptions>(
      static_cast<int>(rest.size()), rest.data(),
      {"ddslam replay",
       "Publishes a dataset as a robot's drivers would (/scan_raw, /odom_raw, /joint_states, /landmarks) with its "
       "original "
       "stamps. Flags: --rate R (1 = real time; 'lossless' = --lossless), --lossless, --start S, --duration D, "
       "--quiet, --skip-bad-lines (or --bad-lines stop|skip), --file-order (CARMEN and CoreSLAM logs are sent in "
       "stamp order, sorted when read; this sends them as logged), --synthetic-scan-period S (logs "
       "with degenerate stamps; default 0.1), --laser-mount X,Y,YAW (CARMEN and CoreSLAM logs: where the laser sits "
       "on base_link, published on /tf_static in place of the format's; see ddslam eval mount), --wait-subscribers N, "
       "--wait-for all|TOPIC,TOPIC (which topics' "
       "subscribers to wait for; default all), --format carmen|coreslam|mrclam|simulation|rosbag2 (default: "
       "detected), --robot N. rosbag2 recordings (a bag directory, .mcap or .db3): --scan-topic T, --odom-topic T, "
       "--image-topic T (default: chosen by type; odometry from /tf when there is no Odometry topic). Image folders "
       "and videos "
       "(/camera/image_raw + /camera/camera_info): --calibration FILE, "
       "--compressed (jpeg on /camera/image_raw/compressed), --fps R (folders; default 10), --stamps FILE.",
       "DATASET", [&](const ConfigTree&) { return options; },
       [](ReplayOptions& o, ComponentContext& context) {
         CliNode cli(context);
         transport::Node& node = cli.node();
         return Replay(o, context.arguments().front(), node);
       }});
}

}  // namespace ddslam::cli
