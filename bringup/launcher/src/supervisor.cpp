// Process supervision (see supervisor.hpp). One thread owns every child: it forks them (so their
// PDEATHSIG is tied to a thread that lives as long as they do), polls their pipes and a wake pipe,
// reaps them when their pipe closes and restarts or stops them.
#include "launcher/supervisor.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "exec.hpp"

namespace ddslam::launcher {

using Clock = std::chrono::steady_clock;

int ExitCodeOfStatus(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

Supervisor::Supervisor(LaunchGraph graph, OutputSink sink) : graph_(std::move(graph)), sink_(std::move(sink)) {
  if (pipe2(wake_pipe_, O_CLOEXEC | O_NONBLOCK) != 0) throw GraphError(std::string("pipe: ") + std::strerror(errno));
  for (const auto& spec : graph_.processes) {
    Child c;
    c.spec = &spec;
    children_.push_back(c);
  }
}

Supervisor::~Supervisor() {
  RequestStop();
  if (thread_.joinable()) thread_.join();
  ::close(wake_pipe_[0]);
  ::close(wake_pipe_[1]);
}

void Supervisor::Start() {
  thread_ = std::thread([this] { Loop(); });
}

void Supervisor::RequestStop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_requested_ = true;
  }
  const char byte = 1;
  [[maybe_unused]] const ssize_t n = ::write(wake_pipe_[1], &byte, 1);
}

std::optional<int> Supervisor::StopProcess(const std::string& name) {
  std::unique_lock<std::mutex> lock(mutex_);
  Child* child = nullptr;
  for (auto& c : children_) {
    if (c.spec->name == name) child = &c;
  }
  if (child == nullptr || child->pid <= 0 || stopped_) return std::nullopt;
  stop_one_.push_back(name);
  const char byte = 1;
  [[maybe_unused]] const ssize_t n = ::write(wake_pipe_[1], &byte, 1);
  stopped_one_cv_.wait(lock, [&] { return child->stopped_on_request || stopped_; });
  return child->stopped_on_request ? child->last_exit : std::nullopt;
}

int Supervisor::Wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  stopped_cv_.wait(lock, [this] { return stopped_; });
  return exit_code_;
}

bool Supervisor::WaitFor(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return stopped_cv_.wait_for(lock, timeout, [this] { return stopped_; });
}

std::string Supervisor::failure() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failure_;
}

std::optional<pid_t> Supervisor::PidOf(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& c : children_) {
    if (c.spec->name == name && c.pid > 0) return c.pid;
  }
  return std::nullopt;
}

int Supervisor::StartsOf(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& c : children_) {
    if (c.spec->name == name) return c.starts;
  }
  return 0;
}

std::optional<int> Supervisor::LastExitOf(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& c : children_) {
    if (c.spec->name == name) return c.last_exit;
  }
  return std::nullopt;
}

void Supervisor::Spawn(Child& child) {
  int out[2];
  if (pipe2(out, O_CLOEXEC) != 0) throw GraphError(std::string("pipe: ") + std::strerror(errno));
  const ExecPlan plan(CommandLine(*child.spec, child.starts > 0), child.spec->env);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    // The child: its own process group (a terminal's Ctrl-C reaches only the launcher, which stops
    // the graph in order), killed if the launcher dies, signals unblocked, output into the pipe.
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    signal(SIGPIPE, SIG_DFL);
    plan.ExecInChild(out[1]);
  }
  ::close(out[1]);
  if (pid < 0) {
    ::close(out[0]);
    throw GraphError(child.spec->name + ": fork failed: " + std::strerror(errno));
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    child.pid = pid;
    child.fd = out[0];
    child.partial.clear();
    ++child.starts;
    child.respawn_at.reset();
  }
  sink_(child.spec->name, "started (pid " + std::to_string(pid) + ")");
}

bool Supervisor::Drain(Child& child) {
  char buffer[4096];
  const ssize_t n = ::read(child.fd, buffer, sizeof buffer);
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return true;
  if (n <= 0) {
    if (!child.partial.empty()) sink_(child.spec->name, child.partial);
    child.partial.clear();
    return false;
  }
  child.partial.append(buffer, static_cast<size_t>(n));
  size_t start = 0;
  for (size_t newline; (newline = child.partial.find('\n', start)) != std::string::npos; start = newline + 1) {
    sink_(child.spec->name, child.partial.substr(start, newline - start));
  }
  child.partial.erase(0, start);
  return true;
}

void Supervisor::Reap(Child& child, bool stopping) {
  int status = 0;
  while (waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
  }
  ::close(child.fd);
  const int code = ExitCodeOfStatus(status);
  const std::string& name = child.spec->name;
  std::string note;  // told to the sink after the lock is released
  {
    std::lock_guard<std::mutex> lock(mutex_);
    child.fd = -1;
    child.pid = -1;
    child.last_exit = code;
    if (stopping) return;
    if (child.spec->respawn && child.restarts < child.spec->respawn_limit) {
      const double delay_s = child.spec->respawn_backoff_s * std::pow(2.0, child.restarts);
      ++child.restarts;
      child.respawn_at =
          Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(delay_s));
      note = "exited with code " + std::to_string(code) + "; respawn " + std::to_string(child.restarts) + " of " +
             std::to_string(child.spec->respawn_limit) + " in " + std::to_string(delay_s) + " s";
    } else if (!child.spec->required) {
      note = "exited with code " + std::to_string(code);
    } else if (failure_.empty() && !stop_requested_) {
      failure_ = "required process '" + name + "' exited with code " + std::to_string(code) +
                 (child.spec->respawn ? " after " + std::to_string(child.restarts) + " respawns" : "");
      exit_code_ = code == 0 ? 0 : (code < 128 && !child.spec->respawn ? code : 1);
      stop_requested_ = true;
      note = failure_ + ": stopping the graph";
    }
  }
  if (!note.empty()) sink_(name, note);
}

void Supervisor::Loop() {
  try {
    for (auto& child : children_) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (stop_requested_) break;
      }
      Spawn(child);
    }
  } catch (const GraphError& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    failure_ = e.what();
    exit_code_ = 1;
    stop_requested_ = true;
  }
  while (true) {
    std::vector<pollfd> fds{{wake_pipe_[0], POLLIN, 0}};
    std::vector<Child*> polled;
    int timeout_ms = -1;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stop_requested_) break;
      const auto now = Clock::now();
      for (auto& c : children_) {
        if (c.fd >= 0) {
          fds.push_back({c.fd, POLLIN, 0});
          polled.push_back(&c);
        } else if (c.respawn_at) {
          const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(*c.respawn_at - now).count();
          const int ms = static_cast<int>(std::max<long long>(0, wait));
          timeout_ms = timeout_ms < 0 ? ms : std::min(timeout_ms, ms);
        }
      }
    }
    if (::poll(fds.data(), fds.size(), timeout_ms) < 0 && errno != EINTR) break;
    if (fds[0].revents != 0) {
      char drain[64];
      while (::read(wake_pipe_[0], drain, sizeof drain) > 0) {
      }
    }
    for (size_t i = 1; i < fds.size(); ++i) {
      if (fds[i].revents != 0 && !Drain(*polled[i - 1])) Reap(*polled[i - 1], false);
    }
    std::vector<std::string> stop_now;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_now.swap(stop_one_);
    }
    for (const std::string& name : stop_now) {
      for (auto& c : children_) {
        if (c.spec->name != name) continue;
        StopChild(c);
        std::lock_guard<std::mutex> lock(mutex_);
        c.stopped_on_request = true;
        stopped_one_cv_.notify_all();
      }
    }
    const auto now = Clock::now();
    for (auto& c : children_) {
      if (c.fd < 0 && c.respawn_at && *c.respawn_at <= now) {
        try {
          Spawn(c);
        } catch (const GraphError& e) {
          sink_(c.spec->name, e.what());
        }
      }
    }
  }
  StopAll();
  std::lock_guard<std::mutex> lock(mutex_);
  stopped_ = true;
  stopped_cv_.notify_all();
  stopped_one_cv_.notify_all();
}

bool Supervisor::WaitForChildExit(Child& child, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (child.fd >= 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return false;
    pollfd fd{child.fd, POLLIN, 0};
    if (::poll(&fd, 1, static_cast<int>(left)) > 0 && !Drain(child)) Reap(child, true);
  }
  return true;
}

void Supervisor::StopChild(Child& c) {
  const auto ms = [](double s) { return std::chrono::milliseconds(static_cast<long long>(s * 1000)); };
  {
    std::lock_guard<std::mutex> lock(mutex_);
    c.respawn_at.reset();
  }
  if (c.fd < 0) return;
  sink_(c.spec->name, "stopping (SIGINT)");  // in stop order: the reverse of the start order
  ::kill(c.pid, SIGINT);
  if (WaitForChildExit(c, ms(graph_.sigint_timeout_s))) return;
  sink_(c.spec->name, "still running " + std::to_string(graph_.sigint_timeout_s) + " s after SIGINT: SIGTERM");
  ::kill(c.pid, SIGTERM);
  if (WaitForChildExit(c, ms(graph_.sigterm_timeout_s))) return;
  sink_(c.spec->name, "still running after SIGTERM: SIGKILL");
  ::kill(c.pid, SIGKILL);
  WaitForChildExit(c, std::chrono::hours(1));
}

void Supervisor::StopAll() {
  for (auto it = children_.rbegin(); it != children_.rend(); ++it) StopChild(*it);
  std::lock_guard<std::mutex> lock(mutex_);
  if (failure_.empty()) {
    for (const auto& c : children_) {
      // After a requested stop, a process that did not end cleanly (0, or by the SIGINT/SIGTERM we sent) counts.
      if (c.last_exit && *c.last_exit != 0 && *c.last_exit != 128 + SIGINT && *c.last_exit != 128 + SIGTERM) {
        exit_code_ = 1;
      }
    }
  }
}

}  // namespace ddslam::launcher
