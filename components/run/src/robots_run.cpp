// Several robots' runs at once on one domain (see robots_run.hpp).
#include "run/robots_run.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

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

int ExitCodeOf(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// The map_merge process of a landmark run: every robot's map into /landmark_map, saved in DIR/merged.
std::vector<std::string> MapMergeArguments(const RunOptions& o, const std::vector<int>& robots, int domain,
                                           const launcher::GraphContext& context) {
  std::string list;
  for (int robot : robots) list += (list.empty() ? "" : ",") + RobotNamespace(robot);
  return {context.bin_dir + "/map_merge",    "--config", context.root_dir + "/config/map_merge.yaml",   "--set",
          "map_merge.robots=[" + list + "]", "--set",    "map_merge.save_dir=" + o.out_dir + "/merged", "--set",
          "dds.vendor=" + o.vendor,          "--set",    "dds.domain_id=" + std::to_string(domain),     "--set",
          "dds.discovery=localhost"};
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

// The merged map's table rows: its landmarks against the truth, each robot's frame against the
// truth's (map -> robotN/map from DIR/merged/alignments.csv).
std::string MergedSummary(const RunOptions& o, const std::vector<int>& robots) {
  std::string text = "\n## Merged (map_merge)\n\n";
  const std::string truth_path = o.dataset + "/Landmark_Groundtruth.dat";
  try {
    const eval::LandmarkResult merged = eval::EvaluateLandmarks(
        eval::ReadLandmarks(o.out_dir + "/merged/landmarks.csv"), eval::ReadLandmarks(truth_path));
    char line[256];
    std::snprintf(line, sizeof line, "- merged landmark map: %zu landmarks, RMSE %.3f m after Kabsch alignment\n",
                  merged.matched, merged.rmse_m);
    text += line;
  } catch (const std::exception& e) {
    text += std::string("- merged landmark map: not scored (") + e.what() + ")\n";
  }
  text +=
      "\n| robot | aligned | map -> robotN/map (x, y, yaw) | against the truth | shared, inliers "
      "|\n|---|---|---|---|---|\n";
  const RobotTruth first = MapFrameInTruth(o.out_dir + "/" + RobotNamespace(robots.front()));
  std::istringstream rows(ReadText(o.out_dir + "/merged/alignments.csv"));
  std::string row;
  std::getline(rows, row);  // the header
  for (int robot : robots) {
    if (!std::getline(rows, row)) break;
    std::vector<std::string> f;
    std::istringstream cells(row);
    for (std::string cell; f.size() < 11 && std::getline(cells, cell, ',');) f.push_back(cell);
    if (f.size() < 11) continue;
    const grid::Pose2 estimated{std::atof(f[2].c_str()), std::atof(f[3].c_str()), std::atof(f[4].c_str())};
    const RobotTruth truth = MapFrameInTruth(o.out_dir + "/" + RobotNamespace(robot));
    char line[320];
    std::string error = "-";
    if (f[1] == "1" && first.have && truth.have) {
      const grid::Pose2 expected = grid::Between(first.map_frame, truth.map_frame);
      const double d_yaw = std::remainder(estimated.yaw_rad - expected.yaw_rad, 2 * M_PI);
      std::snprintf(line, sizeof line, "%.3f m, %.2f deg",
                    std::hypot(estimated.x_m - expected.x_m, estimated.y_m - expected.y_m),
                    std::abs(d_yaw) * 180 / M_PI);
      error = line;
    }
    std::snprintf(line, sizeof line, "| %d | %s | (%.3f, %.3f, %.3f) | %s | %s, %s |\n", robot,
                  f[1] == "1" ? "yes" : "no", estimated.x_m, estimated.y_m, estimated.yaw_rad, error.c_str(),
                  f[8].c_str(), f[9].c_str());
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

std::vector<std::string> RobotRunArguments(const RunOptions& o, int robot, int domain, const std::string& ddslam_path) {
  std::vector<std::string> argv = {ddslam_path,
                                   "run",
                                   o.dataset,
                                   "--robot",
                                   std::to_string(robot),
                                   "--backend",
                                   o.backend,
                                   "--vendor",
                                   o.vendor,
                                   "--out",
                                   o.out_dir + "/" + RobotNamespace(robot)};
  for (const auto& [given, flag] : {std::pair{o.skip_bad_lines, "--skip-bad-lines"}, std::pair{o.record, "--record"},
                                    std::pair{o.withhold_odometry, "--no-odometry"},
                                    std::pair{o.withhold_imu, "--no-imu"}, std::pair{o.verbose, "--verbose"}}) {
    if (given) argv.push_back(flag);
  }
  for (const std::string& set : o.sets) argv.insert(argv.end(), {"--set", set});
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
  // Landmark maps merge live: map_merge listens to every robot from the start (latched, lossless).
  const bool merge = o.backend == "fastslam";
  pid_t merger = -1;
  if (merge) {
    const std::string dir = o.out_dir + "/merged";
    mkdir(dir.c_str(), 0755);
    merger = Spawn(MapMergeArguments(o, robots, domain, context), dir + "/map_merge.log");
  }
  std::vector<pid_t> pids;
  for (int robot : robots) {
    const std::string dir = o.out_dir + "/" + RobotNamespace(robot);
    mkdir(dir.c_str(), 0755);
    pids.push_back(Spawn(RobotRunArguments(o, robot, domain, ddslam_path), dir + "/run.log"));
  }
  std::string table =
      "| robot | namespace | exit | ATE against the ground truth | landmarks |\n|---|---|---|---|---|\n";
  int first_failure = 0;
  for (size_t i = 0; i < robots.size(); ++i) {
    const int code = ExitCodeOf(pids[i]);
    if (code != 0 && first_failure == 0) first_failure = code;
    const std::string ns = RobotNamespace(robots[i]);
    const std::string log = ReadText(o.out_dir + "/" + ns + "/run.log");
    table += "| " + std::to_string(robots[i]) + " | /" + ns + " | " + std::to_string(code) + " | " +
             LineAfter(log, "- ATE against the ground truth ") + " | " + LineAfter(log, "- landmarks: ") + " |\n";
    std::printf("ddslam run: robot %d (/%s) exited %d (%s/%s/run.log)\n", robots[i], ns.c_str(), code,
                o.out_dir.c_str(), ns.c_str());
  }
  if (merge) {
    kill(merger, SIGINT);  // it saves the merged map as it stops
    const int code = ExitCodeOf(merger);
    if (code != 0 && first_failure == 0) first_failure = code;
    std::printf("ddslam run: map_merge exited %d (%s/merged/map_merge.log)\n", code, o.out_dir.c_str());
    table += MergedSummary(o, robots);
  }
  std::ofstream(o.out_dir + "/robots.md") << "# " << o.dataset << ": " << robots.size() << " robots at once ("
                                          << o.backend << ", " << o.vendor << ", domain " << domain << ")\n\n"
                                          << table;
  std::printf("%sresults in %s (robots.md, robotN/)\n", table.c_str(), o.out_dir.c_str());
  return first_failure;
}

}  // namespace ddslam::run
