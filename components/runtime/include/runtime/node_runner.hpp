#pragma once
// The one shape of every ddslam process. A process is a class NodeT with
//   using Config = ...;                                  // its node_config.hpp struct
//   static constexpr const char* kName, *kSummary;       // executable name (log tag), --help line
//   static Config LoadConfig(const ConfigTree&);         // reads + validates; throws ConfigError
//   NodeT(const Config&, transport::Node&);              // creates its DDS endpoints (RAII);
//                                                        //   may throw InputError (exit 3)
//   void Finish();                                       // after the drain: final outputs, report
// and its main is `return ddslam::RunNode<NodeT>(argc, argv);`. RunNode owns the tail every process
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

template <typename NodeT>
int RunNode(int argc, char** argv) {
  using Config = typename NodeT::Config;
  return RunComponent<Config>(
      argc, argv,
      {NodeT::kName, NodeT::kSummary, "", &NodeT::LoadConfig, [](Config& config, ComponentContext& context) {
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
