#pragma once
// `ddslam launch GRAPH.yaml [--set key=value]...`: runs a launch graph until Ctrl-C or until a
// required process ends, each output line prefixed with its process's name.
#include <string>

#include "launcher/graph.hpp"

namespace ddslam::cli {
int LaunchMain(int argc, char** argv);
}  // namespace ddslam::cli
