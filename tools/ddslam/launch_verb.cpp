// `ddslam launch` (see launch_verb.hpp). Exit codes: the graph's (0 after Ctrl-C with clean exits,
// else the failed required process's code), 2 for a bad graph or a process that refuses its
// configuration; then nothing starts.
#include "launch_verb.hpp"

#include <signal.h>
#include <unistd.h>

#include <climits>
#include <iostream>
#include <thread>

#include "cli_args.hpp"
#include "launcher/config_check.hpp"
#include "launcher/supervisor.hpp"
#include "run/graph_context.hpp"
#include "runtime/component.hpp"

namespace ddslam::cli {

int LaunchMain(int argc, char** argv) {
  CliArgs args(argc, argv);
  std::vector<std::string> overrides;
  try {
    while (const auto s = args.Value("--set")) overrides.push_back(*s);
    if (args.Flag("--help")) {
      std::cout << "usage: ddslam launch GRAPH.yaml [--set key=value]...\n\n"
                   "Starts the processes of a launch graph (bringup/*.yaml). --set overrides a graph argument\n"
                   "(e.g. slam.backend=fastslam) or is forwarded to the processes that read the key\n"
                   "(e.g. tinyslam.map.resolution_m=0.05; dds.* goes to all). Ctrl-C stops them in reverse order.\n";
      return kExitOk;
    }
    const auto positional = args.Positional();
    if (positional.size() != 1) throw std::invalid_argument("expected one GRAPH.yaml (see ddslam launch --help)");
    // Signals go to one waiting thread, which asks the supervisor to stop; children unblock them.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    const launcher::LaunchGraph graph = launcher::LoadGraph(positional[0], overrides, run::DefaultGraphContext());
    if (!run::ConfigurationsAccepted(graph, "ddslam launch")) return kExitConfig;
    launcher::Supervisor supervisor(graph, [](const std::string& process, const std::string& line) {
      std::cout << "[" << process << "] " << line << std::endl;
    });
    std::thread([&supervisor, stop_signals] {
      int signal_number = 0;
      sigwait(&stop_signals, &signal_number);
      std::cout << "[launch] " << (signal_number == SIGINT ? "SIGINT" : "SIGTERM") << ": stopping" << std::endl;
      supervisor.RequestStop();
    }).detach();
    std::cout << "[launch] " << graph.name << ": " << graph.processes.size() << " processes" << std::endl;
    supervisor.Start();
    const int code = supervisor.Wait();
    if (!supervisor.failure().empty()) std::cerr << "ddslam launch: " << supervisor.failure() << std::endl;
    return code;
  } catch (const launcher::GraphError& e) {
    std::cerr << "ddslam launch: " << e.what() << "\n";
    return kExitConfig;
  } catch (const std::invalid_argument& e) {
    std::cerr << "ddslam launch: " << e.what() << "\n";
    return kExitConfig;
  }
}

}  // namespace ddslam::cli
