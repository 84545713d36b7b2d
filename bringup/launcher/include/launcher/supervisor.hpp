#pragma once
// Runs the processes of a launch graph: starts them in order, passes each output line to a sink
// with the process's name, restarts a crashed process that may respawn (backoff, limit), and stops
// everything in reverse start order (SIGINT, then SIGTERM, then SIGKILL after the graph's timeouts)
// when asked to or when a required process ends. Children die with the supervisor (PDEATHSIG).
#include <sys/types.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "launcher/graph.hpp"

namespace ddslam::launcher {

class Supervisor {
 public:
  using OutputSink = std::function<void(const std::string& process, const std::string& line)>;

  Supervisor(LaunchGraph graph, OutputSink sink);
  ~Supervisor();  // stops whatever still runs
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  // Starts every process in order and supervises them on a thread of its own.
  void Start();
  // Asks for the ordered shutdown (thread-safe; also from a signal thread).
  void RequestStop();
  // Stops one process now (SIGINT, SIGTERM, SIGKILL as for the graph), without respawn and without
  // stopping the graph; returns its exit code (nullopt if it was not running or the graph stopped).
  std::optional<int> StopProcess(const std::string& name);
  // Blocks until everything has stopped; returns the graph's exit code: 0 after a requested stop
  // with clean exits, else the failed required process's code (1 if it was a signal or the respawn
  // limit).
  int Wait();
  // Waits until the supervisor has stopped or `timeout` passes; true if stopped.
  bool WaitFor(std::chrono::milliseconds timeout);

  // Why the graph stopped on its own ("" while running or after a requested stop).
  std::string failure() const;
  // Current pid of a process (nullopt when it is not running), its start count and last exit code.
  std::optional<pid_t> PidOf(const std::string& name) const;
  int StartsOf(const std::string& name) const;
  std::optional<int> LastExitOf(const std::string& name) const;

 private:
  struct Child {
    const ProcessSpec* spec = nullptr;
    pid_t pid = -1;
    int fd = -1;          // its stdout + stderr
    std::string partial;  // an output line not yet terminated
    int starts = 0;
    int restarts = 0;
    std::optional<int> last_exit;
    std::optional<std::chrono::steady_clock::time_point> respawn_at;
    bool stopped_on_request = false;  // by StopProcess: neither respawned nor a graph failure
  };

  void Loop();
  void Spawn(Child& child);
  // Reads what is available on the child's pipe; returns false at end of file.
  bool Drain(Child& child);
  // Reaps an exited child (after its pipe closed) and decides: respawn, fail the graph, or nothing.
  void Reap(Child& child, bool stopping);
  void StopAll();
  void StopChild(Child& child);
  bool WaitForChildExit(Child& child, std::chrono::milliseconds timeout);

  LaunchGraph graph_;
  OutputSink sink_;
  std::vector<Child> children_;  // in start order
  int wake_pipe_[2] = {-1, -1};
  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable stopped_cv_;
  bool stop_requested_ = false;
  bool stopped_ = false;
  std::vector<std::string> stop_one_;  // StopProcess requests for the loop
  std::condition_variable stopped_one_cv_;
  int exit_code_ = 0;
  std::string failure_;
};

// A process's exit status as a code: its exit code, or 128 + the signal that ended it.
int ExitCodeOfStatus(int status);

}  // namespace ddslam::launcher
