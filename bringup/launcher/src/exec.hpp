#pragma once
// The exec step the launcher's children share: the child's output on `output_fd`, the extra
// environment set, then the executable; on failure a message on the output and exit code 127.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace ddslam::launcher {

[[noreturn]] inline void ExecWithOutput(const std::vector<std::string>& argv_strings,
                                        const std::map<std::string, std::string>& env, int output_fd) {
  std::vector<char*> argv;
  for (const auto& a : argv_strings) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  dup2(output_fd, STDOUT_FILENO);
  dup2(output_fd, STDERR_FILENO);
  for (const auto& [key, value] : env) setenv(key.c_str(), value.c_str(), 1);
  execv(argv[0], argv.data());
  const std::string message = std::string("cannot execute ") + argv[0] + ": " + std::strerror(errno) + "\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, message.data(), message.size());
  _exit(127);
}

}  // namespace ddslam::launcher
