// Graph context and configuration checks (see graph_context.hpp).
#include "run/graph_context.hpp"

#include <unistd.h>

#include <climits>
#include <iostream>

#include "launcher/config_check.hpp"

namespace ddslam::run {

launcher::GraphContext DefaultGraphContext() {
  launcher::GraphContext context;
  char self[PATH_MAX] = {};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  const std::string exe = n > 0 ? std::string(self, static_cast<size_t>(n)) : std::string(".");
  context.bin_dir = exe.substr(0, exe.find_last_of('/'));
  context.root_dir = DDSLAM_SOURCE_ROOT;
  return context;
}

bool ConfigurationsAccepted(const launcher::LaunchGraph& graph, const std::string& verb) {
  const std::vector<std::string> refusals = launcher::CheckConfigurations(graph);
  for (const std::string& refusal : refusals) std::cerr << verb << ": " << refusal << "\n";
  if (!refusals.empty()) std::cerr << verb << ": nothing was started\n";
  return refusals.empty();
}

}  // namespace ddslam::run
