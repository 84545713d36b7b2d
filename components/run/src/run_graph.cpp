// A run of the replay graph (see run_graph.hpp).
#include "run/run_graph.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

#include "common/progress_bar.hpp"
#include "common/topics.hpp"
#include "datasets/relations_file.hpp"
#include "launcher/supervisor.hpp"
#include "recorder.hpp"
#include "replay/dataset_source.hpp"
#include "run/dataset_summary.hpp"
#include "run/graph_context.hpp"
#include "run/graph_overrides.hpp"
#include "run/map_save_client.hpp"
#include "run/run_collector.hpp"
#include "run/run_report.hpp"
#include "runtime/component.hpp"

namespace ddslam::run {
namespace {

using namespace std::chrono;

void MakeDirectories(const std::string& dir) {
  for (size_t at = 1; at != std::string::npos; at = dir.find('/', at + 1)) {
    mkdir(dir.substr(0, at).c_str(), 0755);
  }
  mkdir(dir.c_str(), 0755);
  struct stat info {};
  if (stat(dir.c_str(), &info) != 0 || !S_ISDIR(info.st_mode))
    throw std::runtime_error(dir + ": cannot create the output directory");
}

// The run's own participant, in the graph's namespace (`--set ns=robot2`): poses and status
// lossless, so none is lost to a slow spin.
transport::TransportConfig RunTransport(const RunOptions& o, int domain) {
  transport::TransportConfig transport;
  transport.vendor = o.vendor == "fastdds" ? transport::Vendor::kFastDds : transport::Vendor::kCycloneDds;
  transport.domain_id = static_cast<uint32_t>(domain);
  transport.discovery = transport::Discovery::kLocalhost;
  transport.ros_namespace = transport::NormalizeNamespace(SetValue(o.sets, "ns"));
  for (const char* topic : {"pose", "slam/status"}) transport.topic_qos[topic] = transport::QosProfile::kLossless;
  return transport;
}

// Every topic of the run into DIR/run.mcap: the inputs before the graph starts (the replay waits for
// them), the rest as discovery finds it.
std::unique_ptr<rosbag::Recorder> StartRecorder(const RunOptions& o, transport::Node& node) {
  if (!o.record) return nullptr;
  rosbag::RecorderOptions recording;
  recording.all = true;
  auto recorder = std::make_unique<rosbag::Recorder>(o.out_dir + "/run.mcap", recording, node);
  const std::pair<std::string_view, const char*> inputs[] = {
      {topics::kScanRaw, "sensor_msgs::msg::dds_::LaserScan_"},
      {topics::kOdomRaw, "nav_msgs::msg::dds_::Odometry_"},
      {topics::kJointStates, "sensor_msgs::msg::dds_::JointState_"},
      {topics::kLandmarks, "ddslam_msgs::msg::dds_::LandmarkObservationArray_"},
      {topics::kCameraImage, "sensor_msgs::msg::dds_::Image_"},
      {topics::kCameraImageCompressed, "sensor_msgs::msg::dds_::CompressedImage_"},
      {topics::kCameraInfo, "sensor_msgs::msg::dds_::CameraInfo_"}};
  for (const auto& [topic, type] : inputs) recorder->Add(node.Resolve(topic), type, transport::QosProfile::kLossless);
  recorder->Add(node.Resolve(topics::kTfStatic), "tf2_msgs::msg::dds_::TFMessage_", transport::QosProfile::kLatched);
  return recorder;
}

// The record's inputs: what was run on what, and the dataset's references.
RunRecord FirstRecord(const RunOptions& o, const DatasetSummary& d, const std::vector<std::string>& overrides) {
  RunRecord record;
  record.parameters = overrides;
  record.dataset = o.dataset;
  record.backend = o.backend;
  record.vendor = o.vendor;
  record.event_name = d.event_name;
  record.events_in_dataset = d.events;
  record.data_span_s = d.last_s - d.first_s;
  record.ground_truth = d.ground_truth;
  record.dead_reckoning = d.dead_reckoning;
  record.landmark_truth = d.landmarks;
  record.scans = d.scans;
  if (d.format_name == "carmen") record.relations_mount = o.laser_mount;
  return record;
}

// One run in progress: the graph, the run's node and what it hears.
class GraphRun {
 public:
  GraphRun(const RunOptions& o, const DatasetSummary& d, const launcher::LaunchGraph& graph, transport::Node& node,
           RunRecord& record);
  // Starts the graph; returns once the replay has sent everything (0) or an exit code on failure.
  int Replay();
  // Stops the front ends, waits for the backend to account for everything (or to stall), stops it.
  void Drain();
  // Saves the served map and stops the graph; false (said on stderr) when the save failed, else
  // `graph_code` is the graph's exit code.
  bool SaveMapAndStop(int& graph_code);

 private:
  void ShowProgress(const char* what);
  void StopInBackground(const std::vector<std::string>& processes);

  const RunOptions& o_;
  const DatasetSummary& dataset_;
  transport::Node& node_;
  RunRecord& record_;
  RunCollector collector_;
  std::ofstream process_log_;
  std::mutex log_mutex_;
  launcher::Supervisor supervisor_;
  ProgressBar progress_{true};
  steady_clock::time_point start_;
};

GraphRun::GraphRun(const RunOptions& o, const DatasetSummary& d, const launcher::LaunchGraph& graph,
                   transport::Node& node, RunRecord& record)
    : o_(o),
      dataset_(d),
      node_(node),
      record_(record),
      collector_(node, record, o.backend == "tinyslam", d.grid_for_fastslam),
      process_log_(o.out_dir + "/processes.log"),
      supervisor_(graph, [this](const std::string& process, const std::string& line) {
        std::lock_guard<std::mutex> lock(log_mutex_);
        process_log_ << "[" << process << "] " << line << '\n';
        if (o_.verbose) std::cerr << "[" << process << "] " << line << '\n';
      }) {}

void GraphRun::ShowProgress(const char* what) {
  const size_t events = collector_.events(), expected = dataset_.events;
  const double wall_s = duration<double>(steady_clock::now() - start_).count();
  const double data_s = record_.trajectory.empty() ? 0.0 : record_.trajectory.back().stamp_s - dataset_.first_s;
  char text[96];
  if (what == nullptr) {
    std::snprintf(text, sizeof text, "%zu/%zu  %.1f s  x%.0f real time", events, expected, wall_s,
                  wall_s > 0 ? data_s / wall_s : 0.0);
  } else {
    std::snprintf(text, sizeof text, "%zu/%zu  %.1f s  (%s)", events, expected, wall_s, what);
  }
  progress_.Update(expected == 0 ? 1.0 : static_cast<double>(events) / static_cast<double>(expected), text);
}

int GraphRun::Replay() {
  start_ = steady_clock::now();
  supervisor_.Start();
  // The replay ends when the front ends have received every sample (lossless); meanwhile, progress.
  size_t last_events = 0;
  while (!supervisor_.LastExitOf("replay")) {
    node_.SpinUntil([&] { return collector_.events() != last_events || supervisor_.LastExitOf("replay").has_value(); },
                    milliseconds(200));
    last_events = collector_.events();
    ShowProgress(nullptr);
    if (supervisor_.WaitFor(milliseconds(0))) {
      progress_.Finish();
      std::cerr << "ddslam run: the graph stopped: " << supervisor_.failure() << " (see " << o_.out_dir
                << "/processes.log)\n";
      return kExitFailure;
    }
  }
  if (const int replay_code = *supervisor_.LastExitOf("replay"); replay_code != 0) {
    progress_.Finish();
    std::cerr << "ddslam run: the replay failed with code " << replay_code << " (see " << o_.out_dir
              << "/processes.log)\n";
    supervisor_.RequestStop();
    supervisor_.Wait();
    return kExitFailure;
  }
  return kExitOk;
}

// This node keeps taking samples meanwhile: a lossless reader that stops taking blocks its writers.
void GraphRun::StopInBackground(const std::vector<std::string>& processes) {
  std::atomic<bool> stopped{false};
  std::thread stopper([&] {
    for (const std::string& process : processes) supervisor_.StopProcess(process);
    stopped = true;
    node_.wake()->Notify();
  });
  node_.SpinUntil([&] { return stopped.load(); }, minutes(10));
  stopper.join();
}

// The graph drains in order: each front end, stopped, forwards what it has received and waits until
// the backend acknowledged it. A backend slower than the replay (loop closure on a long log) still
// holds much of the data: a Cyclone DDS reader is unbounded (transport.md), so the replay did not
// wait for it. The backend is stopped once it has received everything (its status counts every scan
// accounted for or waiting), as long as it keeps making progress. Stopped, it processes what it still
// holds, publishes its final results and waits until its subscribers acknowledged them. The counts,
// poses and maps here are then final.
void GraphRun::Drain() {
  StopInBackground({"lidar_ingest", "odometry", "aruco"});
  constexpr auto kBackendStall = seconds(60);
  const size_t expected = dataset_.events;
  const auto progress_mark = [this] { return std::make_pair(collector_.events(), collector_.waiting()); };
  // Progress: a scan taken (waiting grows) or accounted for (events grow, waiting may shrink).
  for (auto seen = progress_mark();
       collector_.events() + collector_.waiting() + collector_.DroppedUpstream() < expected &&
       !supervisor_.WaitFor(milliseconds(0));) {
    if (!node_.SpinUntil([&] { return progress_mark() != seen; }, kBackendStall)) {
      std::cerr << "ddslam run: the backend made no progress for " << kBackendStall.count() << " s with "
                << expected - collector_.events() << " " << dataset_.event_name << " not accounted for; stopping it\n";
      break;
    }
    seen = progress_mark();
    ShowProgress("the backend catching up");
  }
  StopInBackground({"slam"});
  node_.SpinUntil([&] { return collector_.events() + collector_.DroppedUpstream() >= expected; }, seconds(10));
  record_.dropped_upstream = collector_.DroppedUpstream();
  record_.wall_s = duration<double>(steady_clock::now() - start_).count();
  // The final path is the backend's last word: it also holds what loop closure corrected after the
  // poses went out.
  if (!collector_.final_path().empty() && collector_.final_path().size() >= record_.trajectory.size()) {
    record_.trajectory = collector_.final_path();
  }
  progress_.Finish();
  if (collector_.events() + record_.dropped_upstream < expected) {
    std::cerr << "ddslam run: " << expected - collector_.events() - record_.dropped_upstream << " of " << expected
              << " " << dataset_.event_name << " were not accounted for by the backend\n";
  }
}

bool GraphRun::SaveMapAndStop(int& graph_code) {
  std::optional<ddslam_msgs::msg::dds_::SaveMapResponse_> saved;
  std::string why;
  if (collector_.have_map()) saved = RequestMapSave(node_, o_.out_dir + "/map", "", seconds(30), why);
  supervisor_.RequestStop();
  graph_code = supervisor_.Wait();
  if (collector_.have_map() && (!saved || !saved->success())) {
    std::cerr << "ddslam run: saving the map failed: " << (saved ? saved->message() : why) << "\n";
    return false;
  }
  if (saved) record_.map_yaml = saved->yaml_path();
  return true;
}

}  // namespace

int Run(const RunOptions& o) {
  std::string relations_note;
  const std::string relations_found =
      replay::DatasetFormatName(o.dataset) == "carmen" ? datasets::FindRelations(o.dataset, relations_note) : "";
  const DatasetSummary dataset = Summarise(o, relations_found.empty());
  MakeDirectories(o.out_dir);
  const std::string relations_path = relations_found.empty() ? "" : CopyRelations(relations_found, o.out_dir);
  if (!relations_note.empty()) std::printf("ddslam run: %s\n", relations_note.c_str());
  const int domain = ChooseDomain(o, std::getenv("DDSLAM_DOMAIN_ID"), static_cast<int>(getpid()));
  const std::vector<std::string> overrides = GraphOverrides(o, dataset, domain);
  const launcher::GraphContext context = DefaultGraphContext();
  const launcher::LaunchGraph graph =
      launcher::LoadGraph(context.root_dir + "/bringup/replay.yaml", overrides, context);
  if (!ConfigurationsAccepted(graph, "ddslam run")) return kExitConfig;
  // Our own participant only once every process accepted its configuration (nothing was started
  // otherwise), and after the checks' forks.
  transport::Node node(RunTransport(o, domain));
  std::unique_ptr<rosbag::Recorder> recorder = StartRecorder(o, node);
  RunRecord record = FirstRecord(o, dataset, overrides);
  GraphRun run(o, dataset, graph, node, record);
  const std::string& ros_namespace = node.config().ros_namespace;
  std::printf("ddslam run: %s, %zu %s (%.0f s of data), %s on %s, domain %d%s -> %s\n", o.dataset.c_str(),
              dataset.events, dataset.event_name.c_str(), record.data_span_s, o.backend.c_str(), o.vendor.c_str(),
              domain, ros_namespace.empty() ? "" : (", namespace " + ros_namespace).c_str(), o.out_dir.c_str());
  if (!dataset.notes.empty()) std::printf("ddslam run: %s\n", dataset.notes.c_str());
  const auto overridden = [&overrides](const char* set) {
    return std::find(overrides.begin(), overrides.end(), set) != overrides.end();
  };
  if (overridden("tinyslam.motion.source=imu")) {
    std::printf(
        "ddslam run: no odometry: tinyslam turns its prediction by the IMU's gyro (tinyslam.motion.source=imu)\n");
  } else if (!dataset.has_odometry) {
    std::printf("ddslam run: no odometry: tinyslam maps from the scans alone (tinyslam.motion.source=scans)\n");
  } else if (overridden("odometry.imu.use=rate")) {
    std::printf(
        "ddslam run: the IMU's gyro gives /odom its heading (odometry.imu.use=rate; --no-imu: the wheels alone)\n");
  }
  std::fflush(stdout);
  if (const int failed = run.Replay(); failed != kExitOk) return failed;
  run.Drain();
  int graph_code = 0;
  if (!run.SaveMapAndStop(graph_code)) return kExitFailure;
  if (recorder) {
    node.SpinSome();
    recorder->Close();
    std::printf("ddslam run: recorded %llu messages on %zu topics to %s/run.mcap\n",
                static_cast<unsigned long long>(recorder->recorded()), recorder->topic_count(), o.out_dir.c_str());
  }
  const int code = WriteRunResults(record, relations_path, o.out_dir);
  return code != 0 ? code : (graph_code == 0 ? kExitOk : kExitFailure);
}

}  // namespace ddslam::run
