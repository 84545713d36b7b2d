#pragma once
// `ddslam run DATASET --robots 1-5`: a multi-robot dataset's robots mapped at once, one single-robot
// run per robot, all on one DDS domain, each robot's graph in its namespace robotN (its topics under
// /robotN/, its frames robotN/...; docs/multi_robot.md). Each run writes DIR/robotN/ as a single run
// writes DIR/ (its console output in DIR/robotN/run.log); DIR/robots.md sums them up.
#include <string>
#include <vector>

#include "launcher/graph.hpp"
#include "run/run_options.hpp"

namespace ddslam::run {

// "1-5", "1,3,5", "2-3,5": the robots, ascending, each once. Throws std::invalid_argument naming
// the text when it is not such a list of numbers 1 or more.
std::vector<int> ParseRobots(const std::string& text);

// The namespace robot `robot`'s graph runs in: "robot2".
std::string RobotNamespace(int robot);

// The vendors of `--vendor`: one vendor, or a list (cyclonedds,fastdds), in order ("" gives [""]).
std::vector<std::string> VendorList(const std::string& vendors);
// The vendor robot `robot` runs on: robots 1, 2, ... take the vendors of the list in turn.
std::string VendorOfRobot(const std::string& vendors, int robot);

// The command line of robot `robot`'s own run (ddslam_path run DATASET --robot N ...) on `domain`,
// in its namespace, writing to `out_dir`/robotN: the options and --set given to the whole run.
std::vector<std::string> RobotRunArguments(const RunOptions& o, int robot, int domain, const std::string& ddslam_path);

// A `--set` for map_merge (map_merge.KEY=VALUE): given to map_merge, not to the robots' runs.
bool IsMapMergeKey(const std::string& set);

// The command line of the map_merge process of the run (root namespace, on `domain`): every robot's
// landmark map, grid and sightings in, the merged maps saved in DIR/merged; the run's map_merge sets.
std::vector<std::string> MapMergeArguments(const RunOptions& o, const std::vector<int>& robots, int domain,
                                           const launcher::GraphContext& context);

// Runs every robot's run at once and waits for them; returns 0 when all succeeded, else the first
// failing run's exit code.
int RunRobots(const RunOptions& o, const std::vector<int>& robots);

}  // namespace ddslam::run
