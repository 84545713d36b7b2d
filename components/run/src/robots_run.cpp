// Several robots' runs at once on one domain (see robots_run.hpp).
#include "run/robots_run.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "datasets/dataset.hpp"
#include "eval/alignment.hpp"
#include "eval/landmarks.hpp"
#include "eval/trajectory.hpp"
#include "run/graph_context.hpp"
#include "run/graph_overrides.hpp"

extern char** environ;

namespace ddslam::run {
namespace {

int PositiveNumber(const std::string& word, const std::string& text) {
  char* end = nullptr;
  const long n = std::strtol(word.c_str(), &end, 10);
  if (word.empty() || *end != '\0' || n < 1 || n > 1000) {
    throw std::invalid_argument("--robots " + text + ": '" + word + "' is not a robot number (1 or more)");
  }
  return static_cast<int>(n);
}

// The line of `text` starting with `prefix`, without it; "" when there is none.
std::string LineAfter(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  }
  return "";
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Starts `argv` with its output into `log_path`; returns its pid.
pid_t Spawn(const std::vector<std::string>& argv, const std::string& log_path) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(error));
  return pid;
}

// How a child ended and what it and the processes it waited for (its graph) used.
struct ChildResult {
  int code = 0;
  double cpu_s = 0;       // user + system, the whole process tree
  double max_rss_mb = 0;  // of the largest process of the tree
};

ChildResult WaitForChild(pid_t pid) {
  int status = 0;
  struct rusage usage {};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  ChildResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.cpu_s =
      usage.ru_utime.tv_sec + usage.ru_utime.tv_usec * 1e-6 + usage.ru_stime.tv_sec + usage.ru_stime.tv_usec * 1e-6;
  r.max_rss_mb = usage.ru_maxrss / 1024.0;  // kB
  return r;
}

std::string CpuText(const ChildResult& r, double wall_s) {
  char text[96];
  std::snprintf(text, sizeof text, "%.1f s (%.0f %% of a core), %.0f MB", r.cpu_s,
                wall_s > 0 ? 100 * r.cpu_s / wall_s : 0.0, r.max_rss_mb);
  return text;
}

// A paced run (--set replay.rate=R): every robot's replay on one clock, the robots' earliest stamp
// sent `kStartMargin` after now, so the streams interleave in stamp order across the robots.
constexpr double kStartMarginS = 15.0;

std::vector<std::string> OneClock(const RunOptions& o, const std::vector<int>& robots) {
  const std::string rate = SetValue(o.sets, "replay.rate");
  char* end = nullptr;
  const double r = std::strtod(rate.c_str(), &end);
  if (rate.empty() || *end != '\0' || !(r > 0)) return {};
  double origin_s = INFINITY;
  for (int robot : robots) {
    datasets::DatasetOptions options;
    options.robot = robot;
    options.skip_bad_lines = o.skip_bad_lines;
    const datasets::Dataset d = datasets::ReadDataset(o.dataset, datasets::DetectFormat(o.dataset), options);
    if (!d.records.empty()) origin_s = std::min(origin_s, datasets::StampOf(d.records.front()));
  }
  if (!std::isfinite(origin_s)) return {};
  const double now_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  char start[64], origin[64];
  std::snprintf(start, sizeof start, "replay.clock_start_unix_s=%.3f", now_s + kStartMarginS);
  std::snprintf(origin, sizeof origin, "replay.clock_origin_s=%.6f", origin_s);
  return {start, origin};
}

// Where a robot's map frame lies in the ground truth's frame: the SE(2) fit of its trajectory onto
// the ground truth at the same stamps (the alignment its ATE is measured after).
struct RobotTruth {
  bool have = false;
  grid::Pose2 map_frame;
};

RobotTruth MapFrameInTruth(const std::string& dir) {
  RobotTruth truth;
  try {
    const eval::Trajectory estimate = eval::ReadTum(dir + "/trajectory.tum");
    const eval::Trajectory reference = eval::ReadTum(dir + "/ground_truth.tum");
    std::vector<grid::Point2> from, to;
    for (size_t i = 0; i < estimate.size(); i += 10) {
      if (const auto at = eval::PoseAt(reference, estimate[i].stamp_s)) {
        from.push_back({estimate[i].pose.x_m, estimate[i].pose.y_m});
        to.push_back({at->x_m, at->y_m});
      }
    }
    if (from.size() < 2) return truth;
    truth.map_frame = eval::AlignPoints(from, to);
    truth.have = true;
  } catch (const std::exception&) {
  }
  return truth;
}

// The landmarks' truth of a run: MRCLAM's file, or what a single run wrote of the world's.
std::string LandmarkTruthPath(const RunOptions& o, const std::vector<int>& robots) {
  const std::string mrclam = o.dataset + "/Landmark_Groundtruth.dat";
  if (std::ifstream(mrclam)) return mrclam;
  return o.out_dir + "/" + RobotNamespace(robots.front()) + "/landmarks_truth.csv";
}

// The merged map's table rows: its landmarks against the truth, each robot's frame against the
// truth's (map -> robotN/map from DIR/merged/alignments.csv).
std::string MergedSummary(const RunOptions& o, const std::vector<int>& robots) {
  std::string text = "\n## Merged (map_merge)\n\n";
  if (o.backend == "fastslam") {
    try {
      const eval::LandmarkResult merged = eval::EvaluateLandmarks(
          eval::ReadLandmarks(o.out_dir + "/merged/landmarks.csv"), eval::ReadLandmarks(LandmarkTruthPath(o, robots)));
      char line[256];
      std::snprintf(line, sizeof line, "- merged landmark map: %zu landmarks, RMSE %.3f m after Kabsch alignment\n",
                    merged.matched, merged.rmse_m);
      text += line;
    } catch (const std::exception& e) {
      text += std::string("- merged landmark map: not scored (") + e.what() + ")\n";
    }
  }
  if (std::ifstream(o.out_dir + "/merged/map.yaml")) text += "- merged grid: `merged/map.yaml` + `merged/map.pgm`\n";
  text +=
      "\n| robot | placed by | map -> robotN/map (x, y, yaw) | against the truth | support | by sightings alone: "
      "against the truth (pairs) |\n|---|---|---|---|---|---|\n";
  const RobotTruth first = MapFrameInTruth(o.out_dir + "/" + RobotNamespace(robots.front()));
  std::istringstream rows(ReadText(o.out_dir + "/merged/alignments.csv"));
  std::string row;
  std::getline(rows, row);  // the header
  for (int robot : robots) {
    if (!std::getline(rows, row)) break;
    std::vector<std::string> f;
    std::istringstream cells(row);
    for (std::string cell; f.size() < 19 && std::getline(cells, cell, ',');) f.push_back(cell);
    if (f.size() < 19) continue;
    const RobotTruth truth = MapFrameInTruth(o.out_dir + "/" + RobotNamespace(robot));
    const auto against_truth = [&](bool placed, const std::string& x, const std::string& y, const std::string& yaw) {
      if (!placed || !first.have || !truth.have) return std::string("-");
      const grid::Pose2 expected = grid::Between(first.map_frame, truth.map_frame);
      const double d_yaw = std::remainder(std::atof(yaw.c_str()) - expected.yaw_rad, 2 * M_PI);
      char error[64];
      std::snprintf(error, sizeof error, "%.3f m, %.2f deg",
                    std::hypot(std::atof(x.c_str()) - expected.x_m, std::atof(y.c_str()) - expected.y_m),
                    std::abs(d_yaw) * 180 / M_PI);
      return std::string(error);
    };
    char line[480];
    std::snprintf(line, sizeof line, "| %d | %s | (%.3f, %.3f, %.3f) | %s | %s | %s (%s) |\n", robot,
                  f[1] == "1" ? f[11].c_str() : "apart", std::atof(f[2].c_str()), std::atof(f[3].c_str()),
                  std::atof(f[4].c_str()), against_truth(f[1] == "1", f[2], f[3], f[4]).c_str(), f[12].c_str(),
                  against_truth(f[13] == "1", f[14], f[15], f[16]).c_str(), f[17].c_str());
    text += line;
  }
  return text;
}

}  // namespace

std::vector<int> ParseRobots(const std::string& text) {
  std::set<int> robots;
  std::istringstream parts(text);
  for (std::string part; std::getline(parts, part, ',');) {
    const size_t dash = part.find('-');
    const int first = PositiveNumber(part.substr(0, dash), text);
    const int last = dash == std::string::npos ? first : PositiveNumber(part.substr(dash + 1), text);
    if (last < first) throw std::invalid_argument("--robots " + text + ": '" + part + "' counts down");
    for (int r = first; r <= last; ++r) robots.insert(r);
  }
  if (robots.empty()) throw std::invalid_argument("--robots: expected robot numbers, e.g. 1-5 or 1,3,5");
  return {robots.begin(), robots.end()};
}

std::string RobotNamespace(int robot) { return "robot" + std::to_string(robot); }

bool IsMapMergeKey(const std::string& set) { return set.rfind("map_merge.", 0) == 0; }

std::vector<std::string> MapMergeArguments(const RunOptions& o, const std::vector<int>& robots, int domain,
                                           const launcher::GraphContext& context) {
  std::string list;
  for (int robot : robots) list += (list.empty() ? "" : ",") + RobotNamespace(robot);
  std::vector<std::string> argv = {context.bin_dir + "/map_merge",
                                   "--config",
                                   context.root_dir + "/config/map_merge.yaml",
                                   "--set",
                                   "map_merge.robots=[" + list + "]",
                                   "--set",
                                   "map_merge.save_dir=" + o.out_dir + "/merged",
                                   "--set",
                                   "dds.vendor=" + VendorOfRobot(o.vendor, 1),
                                   "--set",
                                   "dds.domain_id=" + std::to_string(domain),
                                   "--set",
                                   "dds.discovery=localhost"};
  for (const std::string& set : o.sets) {
    if (IsMapMergeKey(set)) argv.insert(argv.end(), {"--set", set});
  }
  return argv;
}

std::vector<std::string> VendorList(const std::string& vendors) {
  std::vector<std::string> list;
  std::istringstream words(vendors + ",");
  for (std::string word; std::getline(words, word, ',');) list.push_back(word);
  return list;
}

std::string VendorOfRobot(const std::string& vendors, int robot) {
  const std::vector<std::string> list = VendorList(vendors);
  return list[static_cast<size_t>(robot - 1) % list.size()];
}

std::vector<std::string> RobotRunArguments(const RunOptions& o, int robot, int domain, const std::string& ddslam_path) {
  std::vector<std::string> argv = {ddslam_path,
                                   "run",
                                   o.dataset,
                                   "--robot",
                                   std::to_string(robot),
                                   "--backend",
                                   o.backend,
                                   "--vendor",
                                   VendorOfRobot(o.vendor, robot),
                                   "--out",
                                   o.out_dir + "/" + RobotNamespace(robot)};
  argv.push_back("--sightings-to-merge");  // map_merge hears each robot's sightings of the others
  for (const auto& [given, flag] : {std::pair{o.skip_bad_lines, "--skip-bad-lines"}, std::pair{o.record, "--record"},
                                    std::pair{o.withhold_odometry, "--no-odometry"},
                                    std::pair{o.withhold_imu, "--no-imu"}, std::pair{o.verbose, "--verbose"}}) {
    if (given) argv.push_back(flag);
  }
  for (const std::string& set : o.sets) {
    if (!IsMapMergeKey(set)) argv.insert(argv.end(), {"--set", set});
  }
  // Last, so they win: the robot's namespace and the one domain of all the robots.
  argv.insert(argv.end(), {"--set", "ns=" + RobotNamespace(robot), "--set", "dds.domain_id=" + std::to_string(domain)});
  return argv;
}

int RunRobots(const RunOptions& o, const std::vector<int>& robots) {
  mkdir(o.out_dir.c_str(), 0755);
  const int domain = ChooseDomain(o, std::getenv("DDSLAM_DOMAIN_ID"), static_cast<int>(getpid()));
  const launcher::GraphContext context = DefaultGraphContext();
  const std::string ddslam_path = context.bin_dir + "/ddslam";
  std::printf("ddslam run: %zu robots of %s at once, %s on %s, domain %d -> %s\n", robots.size(), o.dataset.c_str(),
              o.backend.c_str(), o.vendor.c_str(), domain, o.out_dir.c_str());
  std::fflush(stdout);
  // The maps merge live: map_merge listens to every robot from the start (latched).
  const std::string merged_dir = o.out_dir + "/merged";
  mkdir(merged_dir.c_str(), 0755);
  const auto started = std::chrono::steady_clock::now();
  const pid_t merger = Spawn(MapMergeArguments(o, robots, domain, context), merged_dir + "/map_merge.log");
  const std::vector<std::string> one_clock = OneClock(o, robots);
  std::vector<pid_t> pids;
  for (int robot : robots) {
    const std::string dir = o.out_dir + "/" + RobotNamespace(robot);
    mkdir(dir.c_str(), 0755);
    std::vector<std::string> argv = RobotRunArguments(o, robot, domain, ddslam_path);
    for (const std::string& set : one_clock) argv.insert(argv.end(), {"--set", set});
    pids.push_back(Spawn(argv, dir + "/run.log"));
  }
  std::vector<ChildResult> results;
  for (pid_t pid : pids) results.push_back(WaitForChild(pid));
  kill(merger, SIGINT);  // it merges the last grids and saves the merged maps as it stops
  const ChildResult merge = WaitForChild(merger);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::string table =
      "| robot | namespace | vendor | exit | ATE against the ground truth | landmarks | its graph's CPU, largest "
      "process |\n|---|---|---|---|---|---|---|\n";
  int first_failure = 0;
  for (size_t i = 0; i < robots.size(); ++i) {
    const int code = results[i].code;
    if (code != 0 && first_failure == 0) first_failure = code;
    const std::string ns = RobotNamespace(robots[i]);
    const std::string log = ReadText(o.out_dir + "/" + ns + "/run.log");
    table += "| " + std::to_string(robots[i]) + " | /" + ns + " | " + VendorOfRobot(o.vendor, robots[i]) + " | " +
             std::to_string(code) + " | " + LineAfter(log, "- ATE against the ground truth ") + " | " +
             LineAfter(log, "- landmarks: ") + " | " + CpuText(results[i], wall_s) + " |\n";
    std::printf("ddslam run: robot %d (/%s) exited %d (%s/%s/run.log)\n", robots[i], ns.c_str(), code,
                o.out_dir.c_str(), ns.c_str());
  }
  if (merge.code != 0 && first_failure == 0) first_failure = merge.code;
  std::printf("ddslam run: map_merge exited %d (%s/merged/map_merge.log)\n", merge.code, o.out_dir.c_str());
  char wall[160];
  std::snprintf(wall, sizeof wall, "\n- wall time %.1f s%s; map_merge: %s\n", wall_s,
                one_clock.empty() ? " (lossless)" : " (paced, every replay on one clock)",
                CpuText(merge, wall_s).c_str());
  table += wall;
  table += MergedSummary(o, robots);
  std::ofstream(o.out_dir + "/robots.md") << "# " << o.dataset << ": " << robots.size() << " robots at once ("
                                          << o.backend << ", " << o.vendor << ", domain " << domain << ")\n\n"
                                          << table;
  std::printf("%sresults in %s (robots.md, robotN/)\n", table.c_str(), o.out_dir.c_str());
  return first_failure;
}

}  // namespace ddslam::run
