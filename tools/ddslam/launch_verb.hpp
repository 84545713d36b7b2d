#pragma once
// `ddslam launch GRAPH.yaml [--set key=value]...`: runs a launch graph until Ctrl-C or until a
// required process ends, each output line prefixed with its process's name.
#include <string>

#include "launcher/graph.hpp"

namespace ddslam::cli {
int LaunchMain(int argc, char** argv);
// Executables next to this ddslam binary, configs from the graph's directory or the source tree.
launcher::GraphContext DefaultGraphContext();
// Every process of `graph` checks its configuration (launcher/config_check.hpp); prints each refusal,
// prefixed with `verb`, and returns false if any refused.
bool ConfigurationsAccepted(const launcher::LaunchGraph& graph, const std::string& verb);
}  // namespace ddslam::cli
