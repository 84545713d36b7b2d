#pragma once
// The exec step the launcher's children share. Everything is prepared in the parent (argv, the
// environment with the process's additions, the failure message), so that the child of a
// multi-threaded parent calls only async-signal-safe functions between fork and exec: dup2,
// execve, write, _exit.
#include <unistd.h>

#include <cstring>
#include <map>
#include <string>
#include <vector>

extern char** environ;

namespace ddslam::launcher {

class ExecPlan {
 public:
  ExecPlan(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env) : args_(argv) {
    for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
      const std::string entry = *e;
      if (env.count(entry.substr(0, entry.find('='))) == 0) env_.push_back(entry);
    }
    for (const auto& [key, value] : env) env_.push_back(key + "=" + value);
    for (auto& a : args_) argv_.push_back(a.data());
    argv_.push_back(nullptr);
    for (auto& e : env_) envp_.push_back(e.data());
    envp_.push_back(nullptr);
    failure_ = "cannot execute " + args_.front() + "\n";
  }

  // In the child: output on `output_fd`, then the executable; exit code 127 if it cannot run.
  [[noreturn]] void ExecInChild(int output_fd) const {
    dup2(output_fd, STDOUT_FILENO);
    dup2(output_fd, STDERR_FILENO);
    execve(argv_[0], argv_.data(), envp_.data());
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, failure_.data(), failure_.size());
    _exit(127);
  }

 private:
  std::vector<std::string> args_, env_;
  std::vector<char*> argv_, envp_;
  std::string failure_;
};

}  // namespace ddslam::launcher
