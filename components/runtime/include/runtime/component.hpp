#pragma once
// The one process skeleton every ddslam executable uses:
//   parse arguments -> load config layers -> load + validate the component's Config (exit 2 on
//   any error, before any DDS entity exists) -> run until SIGINT/SIGTERM -> stop -> exit code.
// Signals are blocked in every thread and received by one thread with sigwait, so no code runs in
// a signal handler; a stop request wakes whatever the component waits on at once.
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "grid/geometry.hpp"
#include "keys/key_set.hpp"
#include "transport/transport_config.hpp"

namespace ddslam {

// Exit codes shared by all processes.
enum ExitCode : int { kExitOk = 0, kExitFailure = 1, kExitConfig = 2, kExitBadInput = 3 };

// Reads the `dds:` section (vendor, domain_id, discovery, topic_qos, security). The enclave defaults
// to /ddslam/<executable>, the first word of `process_name` (the CLI's verbs: /ddslam/ddslam); with security enabled, a
// missing keystore file is a ConfigError naming it.
transport::TransportConfig LoadTransportConfig(const ConfigTree& tree, const std::string& process_name = "ddslam");

// The environment as configuration layers, lowest first: ROS 2's ROS_DOMAIN_ID and ROS_LOCALHOST_ONLY
// (1: localhost, 0: lan) or ROS_AUTOMATIC_DISCOVERY_RANGE (LOCALHOST: localhost; SUBNET,
// SYSTEM_DEFAULT: lan; OFF is refused), then ddslam's own DDSLAM_DDS_VENDOR, DDSLAM_DOMAIN_ID,
// DDSLAM_DDS_DISCOVERY, DDSLAM_NAMESPACE, which win over them; SROS2's ROS_SECURITY_ENABLE, ROS_SECURITY_KEYSTORE and
// ROS_SECURITY_ENCLAVE_OVERRIDE set dds.security (ROS_SECURITY_STRATEGY may only be Enforce);
// config files are below, --set above. A value a
// variable cannot have is a ConfigError naming the variable. `getenv` returns nullptr for unset.
using EnvLookup = std::function<const char*(const char*)>;
void ApplyEnvironment(ConfigTree& tree, const EnvLookup& getenv);

// Text kinds of node keys: a valid ROS topic name, relative (resolved in the process's namespace)
// or absolute; a tf frame id (not empty, no leading '/').
keys::TextKind TopicKind();
keys::TextKind FrameKind();
// A frame id or "" (an optional frame: none set); of kind frame, like FrameKind.
keys::TextKind OptionalFrameKind();

// The `dds:` section's declarations (dds.vendor, dds.domain_id, ...; docs/configuration.md).
const keys::KeySet<transport::TransportConfig>& TransportKeys();

// What a running component gets from the skeleton.
class ComponentContext {
 public:
  const std::string& name() const { return name_; }
  const transport::TransportConfig& transport() const { return transport_; }
  // Positional arguments left after the options (for tools that take them).
  const std::vector<std::string>& arguments() const { return arguments_; }
  // Registers a callback that the signal thread calls on SIGINT/SIGTERM (e.g. Node::Stop).
  void OnStop(std::function<void()> callback);
  bool stop_requested() const;
  void RequestStop();

 private:
  friend struct ComponentRunner;
  std::string name_;
  transport::TransportConfig transport_;
  std::vector<std::string> arguments_;
  mutable std::mutex mutex_;
  std::vector<std::function<void()>> on_stop_;
  bool stop_requested_ = false;
};

// Description of one executable for the skeleton.
template <typename Config>
struct ComponentSpec {
  std::string name;             // e.g. "tinyslam"; also the log tag
  std::string summary;          // one line for --help
  std::string usage_arguments;  // e.g. "DATASET" for tools with positional arguments; empty for nodes
  // Reads the component's sections into its Config and validates it (throws ConfigError).
  std::function<Config(const ConfigTree&)> load;
  // Runs the component; returns the exit code.
  std::function<int(Config&, ComponentContext&)> run;
};

// The non-template part: argument parsing, layers, signals, error mapping.
struct ComponentRunner {
  using Loader = std::function<void(const ConfigTree&)>;
  using Runner = std::function<int(ComponentContext&)>;
  static int Run(int argc, char** argv, const std::string& name, const std::string& summary,
                 const std::string& usage_arguments, const Loader& load, const Runner& run);
};

template <typename Config>
int RunComponent(int argc, char** argv, const ComponentSpec<Config>& spec) {
  Config config{};
  return ComponentRunner::Run(
      argc, argv, spec.name, spec.summary, spec.usage_arguments,
      [&](const ConfigTree& tree) { config = spec.load(tree); },
      [&](ComponentContext& context) { return spec.run(config, context); });
}

}  // namespace ddslam
