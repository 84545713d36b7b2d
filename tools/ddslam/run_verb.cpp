// `ddslam run` (see run_verb.hpp). Exit codes: 0 done, 1 a process or the save failed,
// 2 bad usage or graph, 3 an unreadable dataset.
#include "run_verb.hpp"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "cli_args.hpp"
#include "common/component.hpp"
#include "common/msg_conversions.hpp"
#include "common/topics.hpp"
#include "dataset_loader.hpp"
#include "datasets/carmen.hpp"
#include "datasets/dataset.hpp"
#include "datasets/dead_reckoning.hpp"
#include "ddslam_msgs.h"
#include "eval/landmarks.hpp"
#include "eval/relations.hpp"
#include "grid/map_image.hpp"
#include "launch_verb.hpp"
#include "launcher/supervisor.hpp"
#include "map_save_client.hpp"
#include "nav_msgs.h"
#include "progress_bar.hpp"
#include "recorder.hpp"
#include "run_report.hpp"

namespace ddslam::cli {
namespace {

using namespace std::chrono;

// What `ddslam run` was asked to do.
struct RunOptions {
  std::string dataset;
  std::string backend = "tinyslam";
  std::string out_dir;
  std::string vendor = "cyclonedds";
  std::optional<int> domain;  // from --set dds.domain_id (or the graph's domain_id); else chosen
  int robot = -1;
  std::vector<std::string> sets;
  bool verbose = false;
  bool skip_bad_lines = false;
  std::optional<grid::Pose2> laser_mount;  // --laser-mount: CARMEN / CoreSLAM logs
  bool record = false;                     // DIR/run.mcap: every topic of the run
  std::string scan_topic;                  // rosbag2 recordings: the topics to take (empty: by type)
  std::string odom_topic;
  std::string image_topic;
};

std::string Absolute(const std::string& path) {
  if (!path.empty() && path.front() == '/') return path;
  char cwd[4096];
  return std::string(getcwd(cwd, sizeof cwd) != nullptr ? cwd : ".") + "/" + path;
}

void MakeDirectories(const std::string& dir) {
  for (size_t at = 1; at != std::string::npos; at = dir.find('/', at + 1)) {
    mkdir(dir.substr(0, at).c_str(), 0755);
  }
  mkdir(dir.c_str(), 0755);
  struct stat info {};
  if (stat(dir.c_str(), &info) != 0 || !S_ISDIR(info.st_mode))
    throw std::runtime_error(dir + ": cannot create the output directory");
}

bool EndsWith(const std::string& s, const std::string& ending) {
  return s.size() > ending.size() && s.compare(s.size() - ending.size(), ending.size(), ending) == 0;
}

// The one *.relations(.gz) file in `dir`; "" if there is none, or several (and `why` names them).
std::string OnlyRelationsFileIn(const std::string& dir, std::string& why) {
  std::vector<std::string> found;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* entry = readdir(d)) {
      const std::string name = entry->d_name;
      if (EndsWith(name, ".relations") || EndsWith(name, ".relations.gz")) found.push_back(dir + "/" + name);
    }
    closedir(d);
  }
  if (found.size() == 1) return found.front();
  if (found.size() > 1) {
    std::sort(found.begin(), found.end());
    why = "the log has no relations of its own name and " + std::to_string(found.size()) + " others lie beside it (" +
          found.front() + ", ...): none taken";
  }
  return "";
}

// The Kuemmerle relations next to a CARMEN log: LOG.relations or LOG.relations.gz (LOG without its
// .clf/.log/.gz endings), else the one *.relations(.gz) in the log's directory (the full Intel log,
// intel-full.clf.gz, comes with intel.relations). "" if there is none; several others: "" and `why`
// names them.
std::string FindRelations(const std::string& dataset, std::string& why) {
  std::string stem = dataset;
  for (const std::string ending : {".gz", ".clf", ".log"}) {
    if (EndsWith(stem, ending)) stem.resize(stem.size() - ending.size());
  }
  std::string found;
  for (const std::string& candidate : {stem + ".relations", stem + ".relations.gz"}) {
    if (found.empty() && access(candidate.c_str(), R_OK) == 0) found = candidate;
  }
  if (found.empty()) {
    const size_t slash = dataset.rfind('/');
    found = OnlyRelationsFileIn(slash == std::string::npos ? "." : dataset.substr(0, slash), why);
  }
  return found;
}

// The relations copied uncompressed into the output directory; returns the copy's path.
std::string CopyRelations(const std::string& found, const std::string& out_dir) {
  datasets::LineReader in(found);
  const std::string copy = out_dir + "/reference.relations";
  std::ofstream out(copy);
  for (std::string line; in.Next(line);) out << line << '\n';
  return copy;
}

// What the dataset holds, read once before anything starts.
struct DatasetSummary {
  datasets::Format format = datasets::Format::kCarmen;
  std::string format_name;  // "rosbag2" or the datasets format
  size_t events = 0;        // messages the backend will account for
  std::string event_name = "scans";
  bool grid_for_fastslam = false;  // scans and landmarks: fastslam maps with its per-particle grid
  bool synthetic_clock = false;    // replayed on the synthetic clock: no speed can be judged from stamps
  bool reordered = false;          // the reader sorted the log by stamp (datasets/stamp_order.hpp)
  double first_s = 0, last_s = 0;
  std::string notes;  // what the reader dropped or changed
  eval::Trajectory ground_truth;
  eval::Trajectory dead_reckoning;  // the dataset's odometry alone (datasets/dead_reckoning.hpp)
  eval::LandmarkPositions landmarks;
  std::vector<ScanReturns> scans;  // kept when there is no reference (relations, ground truth), for scan consistency
};

// tinyslam accounts for every scan; fastslam for every odometry and sighting message, and every
// scan when its grid is on.
// `keep_scans`: the scans' returns for scan consistency (a dataset without relations).
DatasetSummary Summarise(const RunOptions& o, bool keep_scans) {
  DatasetSummary d;
  DatasetRequest request;
  request.options.robot = o.robot < 0 ? 1 : o.robot;
  request.options.skip_bad_lines = o.skip_bad_lines;
  request.options.laser_mount = o.laser_mount;
  request.bag.scan_topic = o.scan_topic;
  request.bag.odom_topic = o.odom_topic;
  request.bag.image_topic = o.image_topic;
  d.format_name = DatasetFormatName(o.dataset);
  const datasets::Dataset data = LoadDataset(o.dataset, request);
  d.format = data.format;
  for (const auto& g : data.ground_truth) d.ground_truth.push_back({g.stamp_s, g.pose});
  for (const auto& g : datasets::DeadReckoning(data)) d.dead_reckoning.push_back({g.stamp_s, g.pose});
  if (keep_scans && data.ground_truth.empty()) d.scans = ReturnsOfScans(data);
  for (const auto& [id, p] : data.landmarks) d.landmarks[id] = p;
  d.notes = data.notes;
  d.synthetic_clock = data.synthetic_clock;
  d.reordered = data.stamp_order.moved() > 0;
  size_t scans = 0, odometry = 0, sightings = 0;
  for (const auto& r : data.records) {
    scans += std::holds_alternative<datasets::LaserRecord>(r) ? 1 : 0;
    odometry +=
        std::holds_alternative<datasets::OdometryRecord>(r) || std::holds_alternative<datasets::WheelTicksRecord>(r);
    // A camera frame becomes one /landmarks message (aruco sends one per frame, empty or not).
    sightings +=
        std::holds_alternative<datasets::LandmarkRecord>(r) || std::holds_alternative<datasets::CameraFrameRecord>(r);
    if (const auto* f = std::get_if<datasets::ForwardedRecord>(&r)) {  // a recording's messages
      using Kind = datasets::ForwardedRecord::Kind;
      scans += f->kind == Kind::kScan;
      odometry += f->kind == Kind::kOdometry;
      sightings += f->kind == Kind::kImage || f->kind == Kind::kCompressedImage;
    }
  }
  if (o.backend == "fastslam") {
    d.grid_for_fastslam = scans > 0 && sightings > 0;
    d.events = odometry + sightings + (d.grid_for_fastslam ? scans : 0);
    d.event_name = d.grid_for_fastslam ? "odometry, sighting and scan messages" : "odometry + sighting messages";
  } else {
    d.events = scans;
  }
  if (d.events == 0 || data.records.empty()) {
    throw datasets::DatasetError(o.dataset + ": nothing for " + o.backend + " in it (" + std::to_string(scans) +
                                 " scans, " + std::to_string(sightings) + " sighting sets)");
  }
  d.first_s = datasets::StampOf(data.records.front());
  d.last_s = datasets::StampOf(data.records.back());
  return d;
}

int Run(const RunOptions& o) {
  std::string relations_note;
  const std::string relations_found =
      DatasetFormatName(o.dataset) == "carmen" ? FindRelations(o.dataset, relations_note) : "";
  const DatasetSummary dataset = Summarise(o, relations_found.empty());
  const size_t expected = dataset.events;
  MakeDirectories(o.out_dir);
  const std::string relations_path = relations_found.empty() ? "" : CopyRelations(relations_found, o.out_dir);
  if (!relations_note.empty()) std::printf("ddslam run: %s\n", relations_note.c_str());

  // Our own DDS participant, on a domain of this run's own: poses, status, maps.
  const char* domain_env = std::getenv("DDSLAM_DOMAIN_ID");
  const int domain =
      o.domain ? *o.domain : (domain_env != nullptr ? std::atoi(domain_env) : 101 + static_cast<int>(getpid() % 120));
  transport::TransportConfig transport;
  transport.vendor = o.vendor == "fastdds" ? transport::Vendor::kFastDds : transport::Vendor::kCycloneDds;
  transport.domain_id = domain;
  transport.discovery = transport::Discovery::kLocalhost;
  for (const char* topic : {"/pose", "/slam/status"}) transport.topic_qos[topic] = transport::QosProfile::kLossless;
  // The replay graph, lossless end to end.
  std::vector<std::string> overrides{
      "dataset=" + o.dataset,    "slam.backend=" + o.backend,
      "replay.rate=lossless",    "replay.robot=" + std::to_string(o.robot < 0 ? 1 : o.robot),
      "vendor=" + o.vendor,      "domain_id=" + std::to_string(domain),
      "dds.discovery=localhost", "map_server.save_on_shutdown=false"};
  for (const char* topic :
       {"/scan_raw", "/odom_raw", "/joint_states", "/scan", "/odom", "/landmarks", "/pose", "/slam/status",
        "/camera/image_raw", "/camera/image_raw/compressed", "/camera/camera_info"}) {
    overrides.push_back(std::string("dds.topic_qos.") + topic + "=lossless");
  }
  if (dataset.grid_for_fastslam) overrides.push_back("fastslam.grid.enabled=true");
  // On a synthetic clock a robot moving 1 m between scans 0.1 s apart looks like an odometry
  // restart to the backends' speed check, which then drops the odometry and the scans waiting for it.
  // Sorted by stamp, a pose logged late stands among later ones: a jump the speed check would take
  // for a restarted source (and act on as the two topics' messages happen to interleave), where a log
  // at rest has no source to restart.
  if (dataset.synthetic_clock || dataset.reordered) {
    overrides.push_back(o.backend == "tinyslam" ? "tinyslam.odom_max_speed_mps=0" : "fastslam.odom_max_speed_mps=0");
  }
  // The replay waits for the subscribers of what the backend takes (tinyslam never reads /landmarks),
  // the laser mount included.
  overrides.push_back(o.backend == "tinyslam"
                          ? "replay.wait_for=/scan_raw,/odom_raw,/joint_states,/tf_static"
                          : "replay.wait_for=/scan_raw,/odom_raw,/joint_states,/landmarks,/tf_static,"
                            "/camera/image_raw,/camera/image_raw/compressed,/camera/camera_info");
  if (o.skip_bad_lines) overrides.push_back("replay.bad_lines=skip");
  if (o.laser_mount) {
    char mount[96];
    std::snprintf(mount, sizeof mount, "replay.laser_mount=%.9g,%.9g,%.9g", o.laser_mount->x_m, o.laser_mount->y_m,
                  o.laser_mount->yaw_rad);
    overrides.push_back(mount);
  }
  if (!o.scan_topic.empty()) overrides.push_back("replay.scan_topic=" + o.scan_topic);
  if (!o.odom_topic.empty()) overrides.push_back("replay.odom_topic=" + o.odom_topic);
  if (!o.image_topic.empty()) overrides.push_back("replay.image_topic=" + o.image_topic);
  // Recording: the replay also waits for the recorder on each input topic, so nothing is sent before it listens.
  if (o.record) overrides.push_back("replay.wait_subscribers=2");
  overrides.push_back(o.backend == "tinyslam" ? "tinyslam.process_every_scan=true"
                                              : "fastslam.process_every_message=true");
  overrides.insert(overrides.end(), o.sets.begin(), o.sets.end());
  const launcher::GraphContext context = DefaultGraphContext();
  const launcher::LaunchGraph graph =
      launcher::LoadGraph(context.root_dir + "/bringup/replay.yaml", overrides, context);
  if (!ConfigurationsAccepted(graph, "ddslam run")) return kExitConfig;
  // Our own participant only once every process accepted its configuration (nothing was started
  // otherwise), and after the checks' forks.
  transport::Node node(transport);
  std::unique_ptr<rosbag::Recorder> recorder;
  if (o.record) {
    rosbag::RecorderOptions recording;
    recording.all = true;
    recorder = std::make_unique<rosbag::Recorder>(o.out_dir + "/run.mcap", recording, node);
    // The inputs before the graph starts (the replay waits for them); the rest as discovery finds it.
    const std::pair<std::string_view, const char*> inputs[] = {
        {topics::kScanRaw, "sensor_msgs::msg::dds_::LaserScan_"},
        {topics::kOdomRaw, "nav_msgs::msg::dds_::Odometry_"},
        {topics::kJointStates, "sensor_msgs::msg::dds_::JointState_"},
        {topics::kLandmarks, "ddslam_msgs::msg::dds_::LandmarkObservationArray_"},
        {topics::kCameraImage, "sensor_msgs::msg::dds_::Image_"},
        {topics::kCameraImageCompressed, "sensor_msgs::msg::dds_::CompressedImage_"},
        {topics::kCameraInfo, "sensor_msgs::msg::dds_::CameraInfo_"}};
    for (const auto& [topic, type] : inputs) recorder->Add(std::string(topic), type, transport::QosProfile::kLossless);
    recorder->Add(std::string(topics::kTfStatic), "tf2_msgs::msg::dds_::TFMessage_", transport::QosProfile::kLatched);
  }
  RunRecord record;
  record.parameters = overrides;
  record.dataset = o.dataset;
  record.backend = o.backend;
  record.vendor = o.vendor;
  record.event_name = dataset.event_name;
  record.events_in_dataset = expected;
  record.data_span_s = dataset.last_s - dataset.first_s;
  record.ground_truth = dataset.ground_truth;
  record.dead_reckoning = dataset.dead_reckoning;
  record.landmark_truth = dataset.landmarks;
  record.scans = dataset.scans;
  if (dataset.format_name == "carmen") record.relations_mount = o.laser_mount;
  size_t events = 0;
  size_t waiting = 0;  // received by the backend, not yet accounted for
  // Inputs the front ends dropped (counted there, never reaching the backend): scans for tinyslam and
  // fastslam's grid; odometry messages, and camera frames aruco dropped (no /landmarks for them), for
  // fastslam.
  size_t scans_dropped = 0, odometry_dropped = 0, frames_dropped = 0;
  const auto dropped_upstream = [&] {
    return o.backend == "tinyslam"
               ? scans_dropped
               : odometry_dropped + frames_dropped + (dataset.grid_for_fastslam ? scans_dropped : 0);
  };
  node.Subscribe<ddslam_msgs::msg::dds_::DetectorStatus_>(
      topics::kArucoStatus, transport::QosProfile::kState,
      [&frames_dropped](const ddslam_msgs::msg::dds_::DetectorStatus_& s, const transport::MessageInfo&) {
        frames_dropped = std::max(frames_dropped, static_cast<size_t>(s.frames_dropped()));
      });
  for (const auto& [topic, count] :
       {std::pair{topics::kLidarIngestStatus, &scans_dropped}, std::pair{topics::kOdometryStatus, &odometry_dropped}}) {
    size_t* dropped = count;
    node.Subscribe<ddslam_msgs::msg::dds_::FrontEndStatus_>(
        std::string(topic), transport::QosProfile::kState,
        [dropped](const ddslam_msgs::msg::dds_::FrontEndStatus_& s, const transport::MessageInfo&) {
          *dropped = std::max(*dropped, static_cast<size_t>(s.dropped_count()));
        });
  }
  bool have_map = false;
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>(
      topics::kPose, transport::QosProfile::kLossless,
      [&](const geometry_msgs::msg::dds_::PoseWithCovarianceStamped_& p, const transport::MessageInfo&) {
        record.trajectory.push_back({msgs::ToSeconds(p.header().stamp()), msgs::ToPose2(p.pose().pose())});
      });
  node.Subscribe<ddslam_msgs::msg::dds_::SlamStatus_>(
      topics::kSlamStatus, transport::QosProfile::kLossless,
      [&](const ddslam_msgs::msg::dds_::SlamStatus_& s, const transport::MessageInfo&) {
        if (s.update_time_s() > 0) record.update_times_s.push_back(s.update_time_s());
        record.processed = s.processed_count();
        record.skipped = s.skipped_count();
        record.rejected = s.rejected_count();
        events = static_cast<size_t>(s.processed_count()) + s.skipped_count() + s.rejected_count();
        waiting = s.waiting_count();
      });
  // The backend's whole trajectory, which it publishes last: it also holds poses that a backend
  // computes while stopping (fastslam's merge tail) and does not send one by one.
  eval::Trajectory final_path;
  node.Subscribe<nav_msgs::msg::dds_::Path_>(
      topics::kTrajectory, transport::QosProfile::kState, [&](const nav_msgs::msg::dds_::Path_& m, const auto&) {
        final_path.clear();
        for (const auto& p : m.poses()) {
          final_path.push_back({msgs::ToSeconds(p.header().stamp()), msgs::ToPose2(p.pose())});
        }
      });
  node.Subscribe<nav_msgs::msg::dds_::OccupancyGrid_>(topics::kMap, transport::QosProfile::kLatched,
                                                      [&](const auto&, const auto&) { have_map = true; });
  node.Subscribe<ddslam_msgs::msg::dds_::LandmarkMap_>(topics::kLandmarkMap, transport::QosProfile::kLatched,
                                                       [&](const auto& m, const auto&) {
                                                         record.landmarks.clear();
                                                         for (const auto& l : m.landmarks())
                                                           record.landmarks[l.id()] = {l.x_m(), l.y_m()};
                                                       });

  std::ofstream process_log(o.out_dir + "/processes.log");
  std::mutex log_mutex;
  launcher::Supervisor supervisor(graph, [&](const std::string& process, const std::string& line) {
    std::lock_guard<std::mutex> lock(log_mutex);
    process_log << "[" << process << "] " << line << '\n';
    if (o.verbose) std::cerr << "[" << process << "] " << line << '\n';
  });
  ProgressBar progress(true);
  std::printf("ddslam run: %s, %zu %s (%.0f s of data), %s on %s, domain %d -> %s\n", o.dataset.c_str(), expected,
              dataset.event_name.c_str(), record.data_span_s, o.backend.c_str(), o.vendor.c_str(), domain,
              o.out_dir.c_str());
  if (!dataset.notes.empty()) std::printf("ddslam run: %s\n", dataset.notes.c_str());
  std::fflush(stdout);
  const auto start = steady_clock::now();
  supervisor.Start();

  // The replay ends when the front ends have received every sample (lossless); meanwhile, progress.
  size_t last_events = 0;
  while (!supervisor.LastExitOf("replay")) {
    node.SpinUntil([&] { return events != last_events || supervisor.LastExitOf("replay").has_value(); },
                   milliseconds(200));
    last_events = events;
    const double wall_s = duration<double>(steady_clock::now() - start).count();
    const double data_s = record.trajectory.empty() ? 0.0 : record.trajectory.back().stamp_s - dataset.first_s;
    char text[96];
    std::snprintf(text, sizeof text, "%zu/%zu  %.1f s  x%.0f real time", events, expected, wall_s,
                  wall_s > 0 ? data_s / wall_s : 0.0);
    progress.Update(expected == 0 ? 1.0 : static_cast<double>(events) / static_cast<double>(expected), text);
    if (supervisor.WaitFor(milliseconds(0))) {
      progress.Finish();
      std::cerr << "ddslam run: the graph stopped: " << supervisor.failure() << " (see " << o.out_dir
                << "/processes.log)\n";
      return kExitFailure;
    }
  }
  if (const int replay_code = *supervisor.LastExitOf("replay"); replay_code != 0) {
    progress.Finish();
    std::cerr << "ddslam run: the replay failed with code " << replay_code << " (see " << o.out_dir
              << "/processes.log)\n";
    supervisor.RequestStop();
    supervisor.Wait();
    return kExitFailure;
  }
  // Then the graph drains in order: each front end, stopped, forwards what it has received and
  // waits until the backend acknowledged it. A backend slower than the replay (loop closure on a
  // long log) still holds much of the data: a Cyclone DDS reader is unbounded (transport.md), so
  // the replay did not wait for it. The backend is stopped once it has received everything (its
  // status counts every scan accounted for or waiting), as long as it keeps making progress.
  // Stopped, it processes what it still holds (fastslam's stamp merge, scans waiting for
  // odometry), publishes its final results and waits until its subscribers acknowledged them. The
  // counts, poses and maps here are then final.
  // This node keeps taking samples meanwhile: a lossless reader that stops taking blocks its writers.
  const auto stop_in_background = [&](std::vector<std::string> processes) {
    std::atomic<bool> stopped{false};
    std::thread stopper([&] {
      for (const std::string& process : processes) supervisor.StopProcess(process);
      stopped = true;
      node.wake()->Notify();
    });
    node.SpinUntil([&] { return stopped.load(); }, minutes(10));
    stopper.join();
  };
  stop_in_background({"lidar_ingest", "odometry", "aruco"});
  constexpr auto kBackendStall = seconds(60);
  // Progress: a scan taken (waiting grows) or accounted for (events grow, waiting may shrink).
  for (auto seen = std::make_pair(events, waiting);
       events + waiting + dropped_upstream() < expected && !supervisor.WaitFor(milliseconds(0));) {
    const bool progressed = node.SpinUntil([&] { return std::make_pair(events, waiting) != seen; }, kBackendStall);
    if (!progressed) {
      std::cerr << "ddslam run: the backend made no progress for " << kBackendStall.count() << " s with "
                << expected - events << " " << dataset.event_name << " not accounted for; stopping it\n";
      break;
    }
    seen = std::make_pair(events, waiting);
    const double wall_s = duration<double>(steady_clock::now() - start).count();
    char text[96];
    std::snprintf(text, sizeof text, "%zu/%zu  %.1f s  (the backend catching up)", events, expected, wall_s);
    progress.Update(expected == 0 ? 1.0 : static_cast<double>(events) / static_cast<double>(expected), text);
  }
  stop_in_background({"slam"});
  node.SpinUntil([&] { return events + dropped_upstream() >= expected; }, seconds(10));
  record.dropped_upstream = dropped_upstream();
  record.wall_s = duration<double>(steady_clock::now() - start).count();
  // The final path is the backend's last word: it also holds what loop closure corrected after the
  // poses went out.
  if (!final_path.empty() && final_path.size() >= record.trajectory.size()) record.trajectory = final_path;
  progress.Finish();
  if (events + record.dropped_upstream < expected) {
    std::cerr << "ddslam run: " << expected - events - record.dropped_upstream << " of " << expected << " "
              << dataset.event_name << " were not accounted for by the backend\n";
  }
  std::optional<ddslam_msgs::msg::dds_::SaveMapResponse_> saved;
  std::string why;
  if (have_map) saved = RequestMapSave(node, o.out_dir + "/map", "", seconds(30), why);
  supervisor.RequestStop();
  const int graph_code = supervisor.Wait();
  if (have_map && (!saved || !saved->success())) {
    std::cerr << "ddslam run: saving the map failed: " << (saved ? saved->message() : why) << "\n";
    return kExitFailure;
  }
  if (saved) record.map_yaml = saved->yaml_path();
  if (recorder) {
    node.SpinSome();
    recorder->Close();
    std::printf("ddslam run: recorded %llu messages on %zu topics to %s/run.mcap\n",
                static_cast<unsigned long long>(recorder->recorded()), recorder->topic_count(), o.out_dir.c_str());
  }
  const int code = WriteRunResults(record, relations_path, o.out_dir);
  return code != 0 ? code : (graph_code == 0 ? kExitOk : kExitFailure);
}

void Usage() {
  std::cout
      << "usage: ddslam run DATASET [--backend tinyslam|fastslam] [--out DIR] [--vendor cyclonedds|fastdds]\n"
         "                  [--robot N] [--set key=value]... [--skip-bad-lines] [--verbose] [--record]\n"
         "                  [--scan-topic T] [--odom-topic T] [--image-topic T] [--laser-mount X,Y,YAW]\n\n"
         "Replays DATASET (a CARMEN or CoreSLAM log, an MRCLAM directory with --robot N, or a simulated\n"
         "world such as config/sim/room.yaml, a rosbag2 recording: a bag directory, .mcap or .db3) losslessly "
         "through the real process graph (bringup/replay.yaml),\n"
         "drains it in order, saves the map (backends with a grid) and writes DIR/map.yaml, map.pgm, map.png,\n"
         "trajectory.tum, ground_truth.tum (simulated worlds), landmarks.csv (landmark backends), metrics.json, "
         "report.md and processes.log\n"
         "(default DIR: ddslam_run). --set goes to the graph; every process checks its configuration before\n"
         "any starts. --skip-bad-lines skips (and counts) malformed dataset lines, a line cut off at the end\n"
         "of the file included. --record writes every topic of the run to DIR/run.mcap. Bags: --scan-topic,\n"
         "--odom-topic and --image-topic choose the topics (default: by type; odometry from /tf without an "
         "Odometry topic). --laser-mount gives a CARMEN or CoreSLAM log the laser's place on base_link (metres,\n"
         "metres, radians; see ddslam eval mount); a CARMEN log's relations are then scored on the laser's poses.\n";
}

}  // namespace

int RunMain(int argc, char** argv) {
  CliArgs args(argc, argv);
  RunOptions o;
  try {
    if (args.Flag("--help")) {
      Usage();
      return kExitOk;
    }
    o.backend = args.Value("--backend").value_or(o.backend);
    o.out_dir = Absolute(args.Value("--out").value_or("ddslam_run"));
    o.vendor = args.Value("--vendor").value_or(o.vendor);
    o.robot = static_cast<int>(args.Number("--robot", -1));
    o.verbose = args.Flag("--verbose");
    o.skip_bad_lines = args.Flag("--skip-bad-lines");
    o.laser_mount = args.Pose("--laser-mount");
    o.record = args.Flag("--record");
    o.scan_topic = args.Value("--scan-topic").value_or("");
    o.odom_topic = args.Value("--odom-topic").value_or("");
    o.image_topic = args.Value("--image-topic").value_or("");
    while (const auto s = args.Value("--set")) o.sets.push_back(*s);
    // The run's own participant follows a vendor or domain set for the graph (the last one wins), so
    // it hears what the processes publish.
    for (const std::string& set : o.sets) {
      const std::string key = set.substr(0, set.find('=')), value = set.substr(std::min(set.size(), key.size() + 1));
      if (key == "dds.vendor" || key == "vendor") o.vendor = value;
      if (key == "dds.domain_id" || key == "domain_id") {
        char* end = nullptr;
        const long id = std::strtol(value.c_str(), &end, 10);
        if (value.empty() || *end != '\0' || id < 0 || id > 230)
          throw std::invalid_argument("--set " + set + ": a DDS domain id is an integer 0..230");
        o.domain = static_cast<int>(id);
      }
    }
    const auto positional = args.Positional();
    if (positional.size() != 1) throw std::invalid_argument("expected one DATASET (see ddslam run --help)");
    o.dataset = Absolute(positional[0]);
    if (o.backend != "tinyslam" && o.backend != "fastslam")
      throw std::invalid_argument("--backend: tinyslam or fastslam");
    if (o.vendor != "cyclonedds" && o.vendor != "fastdds")
      throw std::invalid_argument("--vendor: cyclonedds or fastdds");
    if (o.robot == 0 || o.robot < -1) throw std::invalid_argument("--robot: 1 or more");
    return Run(o);
  } catch (const launcher::GraphError& e) {
    std::cerr << "ddslam run: " << e.what() << "\n";
    return kExitConfig;
  } catch (const std::invalid_argument& e) {
    std::cerr << "ddslam run: " << e.what() << "\n";
    return kExitConfig;
  } catch (const datasets::DatasetError& e) {
    std::cerr << "ddslam run: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::runtime_error& e) {
    std::cerr << "ddslam run: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace ddslam::cli
