// `ddslam run` (see run_verb.hpp). Exit codes: 0 done, 1 a process or the save failed,
// 2 bad usage or graph, 3 an unreadable dataset.
#include "run_verb.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>

#include "cli_args.hpp"
#include "common/component.hpp"
#include "common/msg_conversions.hpp"
#include "datasets/carmen.hpp"
#include "eval/relations.hpp"
#include "grid/map_image.hpp"
#include "launch_verb.hpp"
#include "launcher/supervisor.hpp"
#include "map_save_client.hpp"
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
  int robot = -1;
  std::vector<std::string> sets;
  bool verbose = false;
  double idle_timeout_s = 30;  // after the replay ends: give up waiting for unprocessed scans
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

// The Kuemmerle relations next to a CARMEN log (LOG.relations or LOG.relations.gz, LOG without its
// .clf/.log/.gz endings), copied uncompressed into the output directory; "" if there are none.
std::string FindRelations(const std::string& dataset, const std::string& out_dir) {
  std::string stem = dataset;
  for (const char* ending : {".gz", ".clf", ".log"}) {
    const std::string e = ending;
    if (stem.size() > e.size() && stem.compare(stem.size() - e.size(), e.size(), e) == 0)
      stem.resize(stem.size() - e.size());
  }
  for (const std::string& candidate : {stem + ".relations", stem + ".relations.gz"}) {
    if (access(candidate.c_str(), R_OK) != 0) continue;
    datasets::LineReader in(candidate);
    const std::string copy = out_dir + "/reference.relations";
    std::ofstream out(copy);
    for (std::string line; in.Next(line);) out << line << '\n';
    return copy;
  }
  return "";
}

// Progress on a terminal: one line rewritten in place.
void ShowProgress(size_t done, size_t total, double wall_s, double data_s, bool tty) {
  if (!tty) return;
  const int width = 30;
  const double f = total == 0 ? 1.0 : std::min(1.0, static_cast<double>(done) / static_cast<double>(total));
  std::string bar(static_cast<size_t>(f * width), '#');
  bar.resize(width, '-');
  std::fprintf(stderr, "\r[%s] %3.0f%% %zu/%zu scans  %.1f s  x%.0f real time ", bar.c_str(), 100 * f, done, total,
               wall_s, wall_s > 0 ? data_s / wall_s : 0.0);
  std::fflush(stderr);
}

int Run(const RunOptions& o) {
  // The dataset: scans to expect and the span of data time.
  const datasets::CarmenLog log = datasets::ReadCarmen(o.dataset);
  size_t scans = 0;
  double first_s = 0, last_s = 0;
  for (const auto& record : log.records) {
    if (const auto* laser = std::get_if<datasets::LaserRecord>(&record)) {
      if (scans++ == 0) first_s = laser->stamp_s;
      last_s = laser->stamp_s;
    }
  }
  if (scans == 0) throw datasets::DatasetError(o.dataset + ": no laser scans");
  MakeDirectories(o.out_dir);
  const std::string relations_path = FindRelations(o.dataset, o.out_dir);

  // Our own DDS participant: poses and status of every scan, on a domain of this run's own.
  const char* domain_env = std::getenv("DDSLAM_DOMAIN_ID");
  const int domain = domain_env != nullptr ? std::atoi(domain_env) : 101 + static_cast<int>(getpid() % 120);
  transport::TransportConfig transport;
  transport.vendor = o.vendor == "fastdds" ? transport::Vendor::kFastDds : transport::Vendor::kCycloneDds;
  transport.domain_id = domain;
  transport.discovery = transport::Discovery::kLocalhost;
  for (const char* topic : {"/pose", "/slam/status"}) transport.topic_qos[topic] = transport::QosProfile::kLossless;
  transport::Node node(transport);
  RunRecord record;
  record.dataset = o.dataset;
  record.backend = o.backend;
  record.vendor = o.vendor;
  record.scans_in_dataset = scans;
  record.data_span_s = last_s - first_s;
  size_t events = 0;
  node.Subscribe<geometry_msgs::msg::dds_::PoseWithCovarianceStamped_>(
      transport::topics::kPose, transport::QosProfile::kLossless,
      [&](const geometry_msgs::msg::dds_::PoseWithCovarianceStamped_& p, const transport::MessageInfo&) {
        record.trajectory.push_back({msgs::ToSeconds(p.header().stamp()), msgs::ToPose2(p.pose().pose())});
      });
  node.Subscribe<ddslam_msgs::msg::dds_::SlamStatus_>(
      transport::topics::kSlamStatus, transport::QosProfile::kLossless,
      [&](const ddslam_msgs::msg::dds_::SlamStatus_& s, const transport::MessageInfo&) {
        if (s.update_time_s() > 0) record.update_times_s.push_back(s.update_time_s());
        record.processed = s.processed_count();
        record.skipped = s.skipped_count();
        record.rejected = s.rejected_count();
        events = static_cast<size_t>(s.processed_count()) + s.skipped_count() + s.rejected_count();
      });

  // The replay graph, lossless end to end.
  std::vector<std::string> overrides{"dataset=" + o.dataset,
                                     "slam.backend=" + o.backend,
                                     "replay.rate=lossless",
                                     "vendor=" + o.vendor,
                                     "domain_id=" + std::to_string(domain),
                                     "dds.discovery=localhost",
                                     "map_server.save_on_shutdown=false"};
  for (const char* topic : {"/scan_raw", "/odom_raw", "/scan", "/odom", "/pose", "/slam/status"}) {
    overrides.push_back(std::string("dds.topic_qos.") + topic + "=lossless");
  }
  if (o.backend == "tinyslam") overrides.push_back("tinyslam.process_every_scan=true");
  overrides.insert(overrides.end(), o.sets.begin(), o.sets.end());
  const launcher::GraphContext context = DefaultGraphContext();
  const launcher::LaunchGraph graph =
      launcher::LoadGraph(context.root_dir + "/bringup/replay.yaml", overrides, context);
  record.parameters = overrides;

  std::ofstream process_log(o.out_dir + "/processes.log");
  std::mutex log_mutex;
  launcher::Supervisor supervisor(graph, [&](const std::string& process, const std::string& line) {
    std::lock_guard<std::mutex> lock(log_mutex);
    process_log << "[" << process << "] " << line << '\n';
    if (o.verbose) std::cerr << "[" << process << "] " << line << '\n';
  });
  const bool tty = isatty(STDERR_FILENO) != 0;
  std::printf("ddslam run: %s, %zu scans (%.0f s of data), %s on %s, domain %d -> %s\n", o.dataset.c_str(), scans,
              record.data_span_s, o.backend.c_str(), o.vendor.c_str(), domain, o.out_dir.c_str());
  std::fflush(stdout);
  const auto start = steady_clock::now();
  supervisor.Start();

  // Wait until every scan sent was processed, skipped or rejected (or the graph failed).
  size_t last_events = 0;
  auto last_progress = steady_clock::now();
  bool finished = false;
  while (!finished) {
    node.SpinUntil([&] { return events != last_events; }, milliseconds(200));
    const double wall_s = duration<double>(steady_clock::now() - start).count();
    ShowProgress(events, scans, wall_s, record.trajectory.empty() ? 0.0 : record.trajectory.back().stamp_s - first_s,
                 tty);
    if (events != last_events) {
      last_events = events;
      last_progress = steady_clock::now();
    }
    if (supervisor.WaitFor(milliseconds(0))) {
      if (tty) std::fprintf(stderr, "\n");
      std::cerr << "ddslam run: the graph stopped: " << supervisor.failure() << " (see " << o.out_dir
                << "/processes.log)\n";
      return kExitFailure;
    }
    const auto replay_exit = supervisor.LastExitOf("replay");
    if (replay_exit && *replay_exit != 0) {
      if (tty) std::fprintf(stderr, "\n");
      std::cerr << "ddslam run: the replay failed with code " << *replay_exit << " (see " << o.out_dir
                << "/processes.log)\n";
      supervisor.RequestStop();
      supervisor.Wait();
      return kExitFailure;
    }
    if (replay_exit && events >= scans) finished = true;
    if (replay_exit && duration<double>(steady_clock::now() - last_progress).count() > o.idle_timeout_s) {
      std::cerr << "\nddslam run: " << scans - events << " scans were not processed " << o.idle_timeout_s
                << " s after the replay ended; finishing with what there is\n";
      finished = true;
    }
  }
  record.wall_s = duration<double>(steady_clock::now() - start).count();
  if (tty) std::fprintf(stderr, "\n");

  // The backend's final map reaches the map server before the backend exits; then save it.
  supervisor.StopProcess("slam");
  std::string why;
  const auto saved = RequestMapSave(node, o.out_dir + "/map", "", seconds(30), why);
  supervisor.RequestStop();
  const int graph_code = supervisor.Wait();
  if (!saved || !saved->success()) {
    std::cerr << "ddslam run: saving the map failed: " << (saved ? saved->message() : why) << "\n";
    return kExitFailure;
  }
  record.map_yaml = saved->yaml_path();
  const int code = WriteRunResults(record, relations_path, o.out_dir);
  return code != 0 ? code : (graph_code == 0 ? kExitOk : kExitFailure);
}

void Usage() {
  std::cout << "usage: ddslam run DATASET [--backend tinyslam|fastslam] [--out DIR] [--vendor cyclonedds|fastdds]\n"
               "                  [--robot N] [--set key=value]... [--verbose]\n\n"
               "Replays DATASET losslessly through the real process graph (bringup/replay.yaml), waits until every\n"
               "scan is processed, saves the map and writes DIR/map.yaml, map.pgm, map.png, trajectory.tum,\n"
               "metrics.json, report.md and processes.log (default DIR: ddslam_run). --set goes to the graph.\n";
}

}  // namespace

int RunMain(int argc, char** argv) {
  CliArgs args(argc, argv);
  RunOptions o;
  try {
    if (args.Flag("--help")) {
      Usage();
      return 0;
    }
    o.backend = args.Value("--backend").value_or(o.backend);
    o.out_dir = Absolute(args.Value("--out").value_or("ddslam_run"));
    o.vendor = args.Value("--vendor").value_or(o.vendor);
    o.robot = static_cast<int>(args.Number("--robot", -1));
    o.verbose = args.Flag("--verbose");
    while (const auto s = args.Value("--set")) o.sets.push_back(*s);
    const auto positional = args.Positional();
    if (positional.size() != 1) throw std::invalid_argument("expected one DATASET (see ddslam run --help)");
    o.dataset = Absolute(positional[0]);
    if (o.backend != "tinyslam" && o.backend != "fastslam")
      throw std::invalid_argument("--backend: tinyslam or fastslam");
    if (o.vendor != "cyclonedds" && o.vendor != "fastdds")
      throw std::invalid_argument("--vendor: cyclonedds or fastdds");
    if (o.robot >= 0)
      throw std::invalid_argument("--robot applies to multi-robot datasets (MRCLAM), not to CARMEN logs");
    return Run(o);
  } catch (const launcher::GraphError& e) {
    std::cerr << "ddslam run: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "ddslam run: " << e.what() << "\n";
    return 2;
  } catch (const datasets::DatasetError& e) {
    std::cerr << "ddslam run: " << e.what() << "\n";
    return 3;
  } catch (const std::runtime_error& e) {
    std::cerr << "ddslam run: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace ddslam::cli
