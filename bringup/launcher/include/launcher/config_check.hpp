#pragma once
// Before a graph starts, every process checks its own configuration: its command line (config
// layers, --set overrides, environment) run with --check-config, so the process's own loader is the
// one judge and nothing is re-implemented here. Nothing starts when one refuses.
#include <string>
#include <vector>

#include "launcher/graph.hpp"

namespace ddslam::launcher {

// One "process: what it said" per process that refused its configuration; empty when all accept.
std::vector<std::string> CheckConfigurations(const LaunchGraph& graph);

}  // namespace ddslam::launcher
