#pragma once
// A condition that middleware threads raise (data arrived, a peer matched) and one thread waits on.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace ddslam::transport {

// Generation-counted wake-up: Notify() from any thread; waiters see every notification that
// happened after they read Generation(), so no event is lost between a check and a wait.
class WakeSignal {
 public:
  void Notify() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++generation_;
    }
    cv_.notify_all();
  }

  uint64_t Generation() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return generation_;
  }

  // Waits until the generation differs from `seen` or `deadline` passes; returns the generation.
  template <typename Clock, typename Duration>
  uint64_t WaitUntil(uint64_t seen, const std::chrono::time_point<Clock, Duration>& deadline) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_until(lock, deadline, [&] { return generation_ != seen; });
    return generation_;
  }

  // Waits until `ready()` holds (checked after every notification) or the timeout; returns ready().
  template <typename Predicate>
  bool WaitFor(std::chrono::nanoseconds timeout, Predicate ready) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    uint64_t seen = Generation();
    while (!ready()) {
      if (std::chrono::steady_clock::now() >= deadline) return ready();
      seen = WaitUntil(seen, deadline);
    }
    return true;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  uint64_t generation_ = 0;
};

}  // namespace ddslam::transport
