// `ddslam run` (see run_verb.hpp): the flags into RunOptions, the run itself in components/run.
// Exit codes: 0 done, 1 a process or the save failed, 2 bad usage or graph, 3 an unreadable dataset.
#include "run_verb.hpp"

#include <unistd.h>

#include <iostream>
#include <optional>

#include "cli_args.hpp"
#include "datasets/dataset.hpp"
#include "launcher/graph.hpp"
#include "run/robots_run.hpp"
#include "run/run_graph.hpp"
#include "runtime/component.hpp"

namespace ddslam::cli {
namespace {

std::string Absolute(const std::string& path) {
  if (!path.empty() && path.front() == '/') return path;
  char cwd[4096];
  return std::string(getcwd(cwd, sizeof cwd) != nullptr ? cwd : ".") + "/" + path;
}

void Usage() {
  std::cout
      << "usage: ddslam run DATASET [--backend tinyslam|fastslam] [--out DIR] [--vendor cyclonedds|fastdds]\n"
         "                  [--robot N | --robots 1-5] [--set key=value]... [--skip-bad-lines] [--verbose] [--record]\n"
         "                  [--scan-topic T] [--odom-topic T] [--image-topic T] [--laser-mount X,Y,YAW]\n"
         "                  [--no-odometry] [--no-imu]\n\n"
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
         "metres, radians; see ddslam eval mount); a CARMEN log's relations are then scored on the laser's poses.\n"
         "--no-odometry withholds the data's odometry: tinyslam maps from the scans alone, as it does on data\n"
         "with none (tinyslam.motion.source=scans). Data with an IMU (a world's imu:, a bag's sensor_msgs/Imu)\n"
         "gives the heading from its gyro: the odometry process fuses it with the wheels (odometry.imu.use=rate),\n"
         "or, with no odometry, tinyslam turns each prediction by it (tinyslam.motion.source=imu); --no-imu\n"
         "withholds it. --robots 1-5 (or 1,3,5) maps several robots of a multi-robot dataset (MRCLAM, or a\n"
         "simulated world's robots: list) at once: one run per robot, all on one domain, robot N's graph in\n"
         "namespace robotN, its results in DIR/robotN/, and map_merge merging their maps into DIR/merged/, a\n"
         "table of them in DIR/robots.md (docs/multi_robot.md); a --set map_merge.KEY=VALUE goes to map_merge.\n"
         "With --robots, --vendor cyclonedds,fastdds gives the robots the vendors in turn (map_merge the first),\n"
         "and a paced run (--set replay.rate=1) puts every robot's replay on one clock, in stamp order across\n"
         "the robots. --sightings-to-merge (each robot's run gets it from --robots): the replay waits for\n"
         "map_merge to subscribe to the robot's sightings of the others (robot_sightings) before it sends.\n";
}

// The flags and --set values into RunOptions; throws std::invalid_argument naming a bad one.
run::RunOptions ReadOptions(CliArgs& args) {
  run::RunOptions o;
  o.backend = args.Value("--backend").value_or(o.backend);
  o.out_dir = Absolute(args.Value("--out").value_or("ddslam_run"));
  o.vendor = args.Value("--vendor").value_or(o.vendor);
  o.robot = static_cast<int>(args.Number("--robot", -1));
  o.verbose = args.Flag("--verbose");
  o.skip_bad_lines = args.Flag("--skip-bad-lines");
  o.laser_mount = args.Pose("--laser-mount");
  o.record = args.Flag("--record");
  o.withhold_odometry = args.Flag("--no-odometry");
  o.withhold_imu = args.Flag("--no-imu");
  o.sightings_to_merge = args.Flag("--sightings-to-merge");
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
  return o;
}

// The backend, vendors and robot choice together; throws std::invalid_argument naming the flag.
void CheckOptions(const run::RunOptions& o, bool several_robots) {
  if (o.backend != "tinyslam" && o.backend != "fastslam")
    throw std::invalid_argument("--backend: tinyslam or fastslam");
  const std::vector<std::string> vendors = run::VendorList(o.vendor);
  for (const std::string& vendor : vendors) {
    if (vendor != "cyclonedds" && vendor != "fastdds")
      throw std::invalid_argument("--vendor: cyclonedds or fastdds (with --robots, a list: cyclonedds,fastdds)");
  }
  if (vendors.size() > 1 && !several_robots) throw std::invalid_argument("--vendor: a list of vendors needs --robots");
  if (o.robot == 0 || o.robot < -1) throw std::invalid_argument("--robot: 1 or more");
  if (several_robots && o.robot != -1) throw std::invalid_argument("--robot and --robots: give one of them");
}

}  // namespace

int RunMain(int argc, char** argv) {
  CliArgs args(argc, argv);
  try {
    if (args.Flag("--help")) {
      Usage();
      return kExitOk;
    }
    const std::optional<std::string> robots = args.Value("--robots");
    run::RunOptions o = ReadOptions(args);
    const auto positional = args.Positional();
    if (positional.size() != 1) throw std::invalid_argument("expected one DATASET (see ddslam run --help)");
    o.dataset = Absolute(positional[0]);
    CheckOptions(o, robots.has_value());
    return robots ? run::RunRobots(o, run::ParseRobots(*robots)) : run::Run(o);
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
