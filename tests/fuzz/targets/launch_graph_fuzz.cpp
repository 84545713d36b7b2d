// Fuzz target: the launch graph reader (`ddslam launch GRAPH.yaml --set ...`). The input's first part
// is the graph file, the lines of the second are `key=value` overrides. The reader must either give a
// graph or throw GraphError naming the file, line and key, before anything would start.
#include <sys/stat.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "launcher/graph.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ddslam;
  const auto parts = fuzz::SplitParts(data, size, 2);
  const std::string graph_path = fuzz::WriteScratch("graph.yaml", parts[0]);
  std::vector<std::string> overrides;
  std::istringstream lines(parts[1]);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) overrides.push_back(line);
  }
  // The graph's executables are looked up in a directory of empty stand-ins for the project's processes
  // (nothing is started); config layers are read relative to the source tree, as from a checkout.
  static const launcher::GraphContext context = [] {
    const std::string bin = fuzz::ScratchDir() + "/bin";
    mkdir(bin.c_str(), 0755);
    for (const char* name :
         {"ddslam", "lidar_ingest", "odometry", "tinyslam", "fastslam", "map_server", "aruco", "camera", "bridge"}) {
      chmod(fuzz::WriteScratch(std::string("bin/") + name, "").c_str(), 0755);
    }
    const char* source = std::getenv("DDSLAM_SOURCE_DIR");
    return launcher::GraphContext{bin, source != nullptr ? source : "."};
  }();
  try {
    const launcher::LaunchGraph graph = launcher::LoadGraph(graph_path, overrides, context);
    for (const auto& process : graph.processes) (void)launcher::CommandLine(process);
  } catch (const launcher::GraphError& e) {
    fuzz::Rejected(e);
  }
  return 0;
}
