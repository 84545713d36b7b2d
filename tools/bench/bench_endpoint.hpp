#pragma once
// The two sides the round-trip benchmark compares share this shape.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

namespace bench {

using namespace std::chrono;
constexpr int kBeams = 1081;

// Blocks until a sample arrives; each implementation's receive path signals it.
struct Mailbox {
  std::mutex m;
  std::condition_variable cv;
  uint64_t count = 0;
  void Post() {
    {
      std::lock_guard<std::mutex> l(m);
      ++count;
    }
    cv.notify_all();
  }
  bool WaitBeyond(uint64_t seen, milliseconds timeout) {
    std::unique_lock<std::mutex> l(m);
    return cv.wait_for(l, timeout, [&] { return count > seen; });
  }
};

// One side of the benchmark: send a scan, and be told when one arrives.
class Endpoint {
 public:
  virtual ~Endpoint() = default;
  virtual void Send(int32_t seq) = 0;
  // Takes what arrived; returns the sequence number of the last sample (or -1).
  virtual int32_t Take() = 0;
  virtual bool Matched() = 0;
  // Event counter and wait for arrivals (the raw sides post from their listeners).
  virtual uint64_t Events() {
    std::lock_guard<std::mutex> l(mailbox.m);
    return mailbox.count;
  }
  virtual bool WaitBeyond(uint64_t seen, milliseconds timeout) { return mailbox.WaitBeyond(seen, timeout); }
  Mailbox mailbox;
};

// A raw Cyclone DDS endpoint with idlc's generated C type (raw_cyclone_endpoint.cpp: its header
// has the same file name as fastddsgen's, so it lives in a translation unit of its own).
std::unique_ptr<Endpoint> MakeRawCycloneEndpoint(uint32_t domain, const std::string& out, const std::string& in);

}  // namespace bench
