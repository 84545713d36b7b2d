#pragma once
// Where a graph's executables and configuration come from, and the check every process makes of its
// configuration before any starts (`ddslam launch` and `ddslam run`).
#include <string>

#include "launcher/graph.hpp"

namespace ddslam::run {

// Executables next to the running binary, configs from the graph's directory or the source tree.
launcher::GraphContext DefaultGraphContext();
// Every process of `graph` checks its configuration (launcher/config_check.hpp); prints each refusal,
// prefixed with `verb`, and returns false if any refused.
bool ConfigurationsAccepted(const launcher::LaunchGraph& graph, const std::string& verb);

}  // namespace ddslam::run
