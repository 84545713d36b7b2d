#pragma once
// The one shape of every ddslam process. A process is a class NodeT with
//   NodeT(const NodeConfig&, transport::Node&);  // creates its DDS endpoints (RAII);
//                                                //   may throw InputError (exit 3)
//   void Finish();                               // after the drain: final outputs, report
// and a ProcessInfo<NodeConfig> kProcess (name, --help line, loader) in its node_config.cpp; its main
// is `return ddslam::RunNode<NodeT>(argc, argv, kProcess);`. RunNode owns the tail every process
// shares: config errors before any DDS entity exists (exit 2), the participant, stop on
// SIGINT/SIGTERM (the wait wakes at once), spin, drain what has already arrived, Finish, exit code.
// In a namespace (dds.namespace) the node resolves the process's relative topics in it, and RunNode
// prefixes the frame keys (their kinds: TopicKind, FrameKind) before the process is constructed.
#include <stdexcept>

#include "common/log.hpp"
#include "keys/key_set.hpp"
#include "runtime/component.hpp"
#include "transport/node.hpp"

namespace ddslam {

// A process could not start from what it was given (an unreadable map file, a bad checkpoint):
// the message names the file or key; the process exits with kExitBadInput.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Resolves the config's topic keys in the node's namespace and prefixes its frame keys; "" stays
// (an optional key not set). Log lines and endpoints then carry the names the graph uses.
template <typename Config>
void ResolveNames(const keys::KeySet<Config>& keys, Config& config, const transport::Node& node) {
  for (std::string* topic : keys.TextsOfKind(config, TopicKind().type)) {
    if (!topic->empty()) *topic = node.Resolve(*topic);
  }
  for (std::string* frame : keys.TextsOfKind(config, FrameKind().type)) {
    if (!frame->empty()) *frame = node.Frame(*frame);
  }
}

template <typename NodeT, typename Config>
int RunNode(int argc, char** argv, const ProcessInfo<Config>& info) {
  return RunComponent<Config>(
      argc, argv, {info.name, info.summary, "", info.load_config, [&info](Config& config, ComponentContext& context) {
                     transport::Node node(context.transport());
                     context.OnStop([&node] { node.Stop(); });
                     if (info.keys != nullptr) ResolveNames(info.keys(), config, node);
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
