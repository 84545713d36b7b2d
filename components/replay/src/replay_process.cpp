// The replay process in the one component skeleton (see replay.hpp).
#include "common/key_loader.hpp"
#include "replay/replay.hpp"
#include "runtime/component.hpp"

namespace ddslam::replay {

int ReplayProcessMain(int argc, char** argv, const std::string& name, const std::string& usage) {
  return RunComponent<ReplayConfig>(
      argc, argv,
      {name, usage, "", [](const ConfigTree& tree) { return LoadKeys(ReplayKeys(), tree, "replay"); },
       [name](ReplayConfig& config, ComponentContext& context) {
         transport::Node node(context.transport());
         context.OnStop([&node] { node.Stop(); });
         return ReplayDataset(config, node, name);
       }});
}

}  // namespace ddslam::replay
