#pragma once
// The one shape of every ddslam process. A process is a class NodeT with
//   NodeT(const NodeConfig&, transport::Node&);  // creates its DDS endpoints (RAII);
//                                                //   may throw InputError (exit 3)
//   void Finish();                               // after the drain: final outputs, report
// and a ProcessInfo<NodeConfig> kProcess (name, --help line, loader) in its node_config.cpp; its main
// is `return ddslam::RunNode<NodeT>(argc, argv, kProcess);`. RunNode owns the tail every process
// shares: config errors before any DDS entity exists (exit 2), the participant, stop on
// SIGINT/SIGTERM (the wait wakes at once), spin, drain what has already arrived, Finish, exit code.
#include <stdexcept>

#include "common/log.hpp"
#include "runtime/component.hpp"
#include "transport/node.hpp"

namespace ddslam {

// A process could not start from what it was given (an unreadable map file, a bad checkpoint):
// the message names the file or key; the process exits with kExitBadInput.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <typename NodeT, typename Config>
int RunNode(int argc, char** argv, const ProcessInfo<Config>& info) {
  return RunComponent<Config>(
      argc, argv, {info.name, info.summary, "", info.load_config, [](Config& config, ComponentContext& context) {
                     transport::Node node(context.transport());
                     context.OnStop([&node] { node.Stop(); });
                     NodeT process(config, node);
                     LogInfo("running on domain ", context.transport().domain_id, " (",
                             transport::ToString(context.transport().vendor), ")");
                     node.Spin();
                     // What has already arrived is handled before the end (lossless graphs).
                     while (node.SpinSome(/*include_paused=*/true) > 0) {
                     }
                     process.Finish();
                     return static_cast<int>(kExitOk);
                   }});
}

}  // namespace ddslam
