#pragma once
// Runs a real executable as a child process for integration tests: captures its stdout+stderr
// line by line, waits for a line or for its exit with a timeout, and kills it if still running
// when the test ends. No sleeps: every wait is on the pipe or on waitpid.
#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace ddslam::testing {

class ChildProcess {
 public:
  // Starts `argv[0]` (a path) with `argv`, plus extra environment variables.
  ChildProcess(std::vector<std::string> argv, const std::map<std::string, std::string>& env = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Reads output until a line containing `text` arrives; returns that line, or "" on timeout/EOF.
  std::string WaitForLine(const std::string& text, std::chrono::milliseconds timeout);
  // Waits for exit (reading output meanwhile); returns the exit code, 128+signal, or -1 on timeout.
  int WaitForExit(std::chrono::milliseconds timeout);
  void Signal(int signal_number);
  int pid() const { return pid_; }
  // Everything the child printed so far.
  const std::string& output() const { return output_; }

 private:
  bool ReadSome(std::chrono::milliseconds timeout);

  int pid_ = -1;
  int fd_ = -1;
  bool exited_ = false;
  int exit_code_ = -1;
  std::string output_;
  size_t scanned_ = 0;
};

// build/bin/<name>, from the DDSLAM_BIN_DIR environment variable ctest sets.
std::string BinPath(const std::string& name);
// A path in the source tree, from DDSLAM_SOURCE_DIR.
std::string SourcePath(const std::string& relative);

}  // namespace ddslam::testing
