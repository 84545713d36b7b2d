// `ddslam replay DATASET`: publishes a dataset as a robot's drivers would, with the original stamps,
// paced by the stamps (--rate) or as fast as the slowest lossless subscriber takes (--lossless).
// CARMEN logs: /scan_raw LaserScan and /odom_raw Odometry (pose). CoreSLAM logs: /scan_raw and
// /joint_states JointState (the wheel encoder counts; the odometry process's wheel_ticks input).
// MRCLAM (a directory, --robot N): /odom_raw Odometry carrying the wheel velocities in its twist
// (the odometry process's velocity input) and /landmarks LandmarkObservationArray (the dataset's
// sightings are already detections). Simulated worlds: /scan_raw, /odom_raw (pose), /landmarks.
// Datasets with ground truth (MRCLAM, simulated) also send /ground_truth PoseStamped (frame
// `world`, best effort, never waited for: a tool's view, not an input of the graph).
#include "replay_verb.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <thread>
#include <tuple>

#include "common/component.hpp"
#include "common/msg_conversions.hpp"
#include "common/topics.hpp"
#include "datasets/dataset.hpp"
#include "ddslam_msgs.h"
#include "geometry_msgs.h"
#include "nav_msgs.h"
#include "sensor_msgs.h"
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
  int robot = 1;             // MRCLAM: which robot; single-robot formats accept only 1
  bool sort_stamps = false;  // publish in stamp order (stable) instead of file order
  // Topics whose subscribers must be there before sending (--wait-for a,b; empty: every topic sent).
  std::vector<std::string> wait_for;
};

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

sensor_msgs::msg::dds_::LaserScan_ ToMessage(const datasets::LaserRecord& r) {
  sensor_msgs::msg::dds_::LaserScan_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id("laser");
  m.angle_min(static_cast<float>(r.angle_min_rad));
  m.angle_increment(static_cast<float>(r.angle_increment_rad));
  m.angle_max(static_cast<float>(r.angle_min_rad + r.angle_increment_rad * static_cast<double>(r.ranges_m.size() - 1)));
  m.range_min(static_cast<float>(r.range_min_m));
  m.range_max(static_cast<float>(r.range_max_m));
  m.ranges(r.ranges_m);
  return m;
}

nav_msgs::msg::dds_::Odometry_ ToMessage(const datasets::OdometryRecord& r, bool velocities_only) {
  nav_msgs::msg::dds_::Odometry_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id("odom");
  m.child_frame_id("base_link");
  m.pose().pose(msgs::ToPose(velocities_only ? grid::Pose2{} : r.pose));
  m.twist().twist().linear().x(r.linear_mps);
  m.twist().twist().angular().z(r.angular_radps);
  return m;
}

ddslam_msgs::msg::dds_::LandmarkObservationArray_ ToMessage(const datasets::LandmarkRecord& r) {
  ddslam_msgs::msg::dds_::LandmarkObservationArray_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id("base_link");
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

sensor_msgs::msg::dds_::JointState_ ToMessage(const datasets::WheelTicksRecord& r) {
  sensor_msgs::msg::dds_::JointState_ m;
  m.header().stamp(msgs::ToTime(r.stamp_s));
  m.header().frame_id("base_link");
  m.name({"wheel_left_joint", "wheel_right_joint"});
  m.position({static_cast<double>(r.left_ticks), static_cast<double>(r.right_ticks)});  // raw counts
  return m;
}

// Reads the dataset in the given or detected format; throws DatasetError.
datasets::Dataset Load(const ReplayOptions& o, const std::string& path) {
  const datasets::Format format = o.format != "auto" ? datasets::ParseFormat(o.format) : datasets::DetectFormat(path);
  datasets::DatasetOptions options;
  options.robot = o.robot;
  options.skip_bad_lines = o.skip_bad_lines;
  datasets::Dataset dataset = datasets::ReadDataset(path, format, options);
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

// "[=====>    ]  123.4 / 2650.0 s  x 12.3" on stderr, at most 10 times a second.
class ProgressBar {
 public:
  ProgressBar(bool enabled, double total_s) : enabled_(enabled && isatty(STDERR_FILENO)), total_s_(total_s) {}
  void Update(double done_s) {
    if (!enabled_) return;
    const auto now = steady_clock::now();
    if (now - last_ < milliseconds(100)) return;
    last_ = now;
    const double elapsed = duration<double>(now - start_).count();
    const int width = 30;
    const int filled = total_s_ > 0 ? static_cast<int>(width * std::min(1.0, done_s / total_s_)) : width;
    std::fprintf(stderr, "\r[%s%s] %8.1f / %.1f s  x %.1f ", std::string(static_cast<size_t>(filled), '=').c_str(),
                 std::string(static_cast<size_t>(width - filled), ' ').c_str(), done_s, total_s_,
                 elapsed > 0 ? done_s / elapsed : 0.0);
  }
  void Finish() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  double total_s_;
  steady_clock::time_point start_ = steady_clock::now();
  steady_clock::time_point last_{};
};

int Replay(const ReplayOptions& o, const std::string& path, transport::Node& node) {
  datasets::Dataset log;
  try {
    log = Load(o, path);
  } catch (const datasets::DatasetError& e) {
    std::cerr << "ddslam replay: " << e.what() << "\n";
    return kExitBadInput;
  }
  for (const auto& reason : log.skipped_reasons) std::cerr << "ddslam replay: skipped " << reason << "\n";
  if (o.sort_stamps) {
    std::stable_sort(log.records.begin(), log.records.end(), [](const datasets::Record& a, const datasets::Record& b) {
      return datasets::StampOf(a) < datasets::StampOf(b);
    });
  }
  if (log.records.empty()) {
    std::cerr << "ddslam replay: " << path << ": no laser, odometry or landmark records\n";
    return kExitBadInput;
  }
  bool has_scans = false, has_odometry = false, has_landmarks = false, has_ticks = false, has_truth = false;
  for (const auto& r : log.records) {
    has_scans = has_scans || std::holds_alternative<datasets::LaserRecord>(r);
    has_odometry = has_odometry || std::holds_alternative<datasets::OdometryRecord>(r);
    has_landmarks = has_landmarks || std::holds_alternative<datasets::LandmarkRecord>(r);
    has_ticks = has_ticks || std::holds_alternative<datasets::WheelTicksRecord>(r);
    has_truth = has_truth || std::holds_alternative<datasets::GroundTruthRecord>(r);
  }
  const auto profile = o.lossless ? transport::QosProfile::kLossless : transport::QosProfile::kSensor;
  using namespace topics;
  auto scans = PublisherIf<sensor_msgs::msg::dds_::LaserScan_>(has_scans, node, kScanRaw, profile);
  auto odom = PublisherIf<nav_msgs::msg::dds_::Odometry_>(has_odometry, node, kOdomRaw, profile);
  auto landmarks =
      PublisherIf<ddslam_msgs::msg::dds_::LandmarkObservationArray_>(has_landmarks, node, kLandmarks, profile);
  auto ticks = PublisherIf<sensor_msgs::msg::dds_::JointState_>(has_ticks, node, kJointStates, profile);
  // Ground truth is a tool's view: waited for only when --wait-for names it, and then sent as the
  // data is (lossless with --lossless); otherwise best effort while someone listens.
  const auto named = [&o](std::string_view topic) {
    return std::find(o.wait_for.begin(), o.wait_for.end(), topic) != o.wait_for.end();
  };
  const auto waited_for = [&o, &named](std::string_view topic) {
    return topic == kGroundTruth ? named(topic) : o.wait_for.empty() || named(topic);
  };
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
    return matched(scans) && matched(odom) && matched(landmarks) && matched(ticks) && matched(truth);
  };
  std::string topics;
  for (const auto& [present, topic] :
       {std::pair{has_scans, kScanRaw}, std::pair{has_odometry, kOdomRaw}, std::pair{has_landmarks, kLandmarks},
        std::pair{has_ticks, kJointStates}, std::pair{has_truth, kGroundTruth}}) {
    if (present && waited_for(topic)) topics += (topics.empty() ? "" : ", ") + std::string(topic);
  }
  if (wanted > 0 && !node.SpinUntil(subscribed, duration_cast<nanoseconds>(duration<double>(o.wait_s)))) {
    std::cerr << "ddslam replay: no subscriber for " << topics << " within " << o.wait_s << " s\n";
    return kExitFailure;
  }

  // The span by the smallest and largest stamps: a file out of stamp order still replays whole.
  double earliest = datasets::StampOf(log.records.front()), latest = earliest;
  for (const auto& r : log.records) {
    earliest = std::min(earliest, datasets::StampOf(r));
    latest = std::max(latest, datasets::StampOf(r));
  }
  const double first = earliest + o.start_s;
  const double last = o.duration_s > 0 ? first + o.duration_s : latest;
  ProgressBar progress(!o.quiet, last - first);
  const auto wall_start = steady_clock::now();
  size_t sent_scans = 0, sent_odom = 0, sent_landmarks = 0, sent_ticks = 0, sent_truth = 0, failed = 0;
  size_t unheard = 0;  // samples of topics not waited for, held back while nobody subscribed
  double previous = -1e300;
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
    const auto send = [&](auto& publisher, const auto& message, size_t& count) {
      if (!waited_for(publisher->topic()) && publisher->MatchedCount() == 0) {
        ++unheard;
        return true;
      }
      const bool sent = publisher->Publish(message);
      count += sent;
      return sent;
    };
    bool ok = true;
    if (const auto* laser = std::get_if<datasets::LaserRecord>(&record)) {
      ok = send(scans, ToMessage(*laser), sent_scans);
    } else if (const auto* pose = std::get_if<datasets::OdometryRecord>(&record)) {
      ok = send(odom, ToMessage(*pose, log.velocities_only), sent_odom);
    } else if (const auto* sighting = std::get_if<datasets::LandmarkRecord>(&record)) {
      ok = send(landmarks, ToMessage(*sighting), sent_landmarks);
    } else if (const auto* wheels = std::get_if<datasets::WheelTicksRecord>(&record)) {
      ok = send(ticks, ToMessage(*wheels), sent_ticks);
    } else if (const auto* reference = std::get_if<datasets::GroundTruthRecord>(&record)) {
      ok = send(truth, ToMessage(*reference), sent_truth);
    }
    failed += !ok;
    progress.Update(stamp - first);
  }
  progress.Finish();
  // Every sample must reach the subscribers before this process (and its history) goes away.
  if (o.lossless && !(acknowledged(scans) && acknowledged(odom) && acknowledged(landmarks) && acknowledged(ticks) &&
                      (!waited_for(kGroundTruth) || acknowledged(truth)))) {
    std::cerr << "ddslam replay: subscribers did not acknowledge every sample within 60 s\n";
    ++failed;
  }
  std::string sent;
  for (const auto& [present, topic, count] :
       {std::tuple{has_scans, kScanRaw, sent_scans}, std::tuple{has_odometry, kOdomRaw, sent_odom},
        std::tuple{has_landmarks, kLandmarks, sent_landmarks}, std::tuple{has_ticks, kJointStates, sent_ticks},
        std::tuple{has_truth, kGroundTruth, sent_truth}}) {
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
  std::vector<char*> rest = {argv[0]};
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--rate") {
        const std::string rate = value();
        if (rate == "lossless")
          options.lossless = true;  // so a launch graph can choose by one argument
        else
          options.rate = std::stod(rate);
      } else if (a == "--lossless")
        options.lossless = true;
      else if (a == "--start")
        options.start_s = std::stod(value());
      else if (a == "--duration")
        options.duration_s = std::stod(value());
      else if (a == "--quiet")
        options.quiet = true;
      else if (a == "--skip-bad-lines")
        options.skip_bad_lines = true;
      else if (a == "--wait-subscribers")
        options.wait_subscribers = std::stoll(value());
      else if (a == "--wait-s")
        options.wait_s = std::stod(value());
      else if (a == "--format")
        options.format = value();
      else if (a == "--robot")
        options.robot = std::stoi(value());
      else if (a == "--sort-stamps")
        options.sort_stamps = true;
      else if (a == "--wait-for")
        options.wait_for = TopicList(value());
      else
        rest.push_back(argv[i]);
    }
    if (!(options.rate > 0) || !std::isfinite(options.rate)) throw std::invalid_argument("--rate must be > 0");
  } catch (const std::exception& e) {
    std::cerr << "ddslam replay: bad option: " << e.what() << "\n";
    return kExitConfig;
  }
  return RunComponent<ReplayOptions>(
      static_cast<int>(rest.size()), rest.data(),
      {"ddslam replay",
       "Publishes a dataset as a robot's drivers would (/scan_raw, /odom_raw, /joint_states, /landmarks) with its "
       "original "
       "stamps. Flags: --rate R (1 = real time; 'lossless' = --lossless), --lossless, --start S, --duration D, "
       "--quiet, --skip-bad-lines, --sort-stamps, --wait-subscribers N, --wait-for all|TOPIC,TOPIC (which topics' "
       "subscribers to wait for; default all), --format carmen|coreslam|mrclam|simulation (default: detected), "
       "--robot N.",
       "DATASET", [&](const ConfigTree&) { return options; },
       [](ReplayOptions& o, ComponentContext& context) {
         transport::Node node(context.transport());
         context.OnStop([&node] { node.Stop(); });
         return Replay(o, context.arguments().front(), node);
       }});
}

}  // namespace ddslam::cli
