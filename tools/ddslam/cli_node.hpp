#pragma once
// A CLI verb's DDS presence: its node, stopped by Ctrl-C, and a notice on stderr, given once, when no
// other participant has shown up within a few seconds: which domain, discovery and vendor the verb
// is on, so that a graph on other settings is not mistaken for a silent one.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "runtime/component.hpp"
#include "transport/node.hpp"

namespace ddslam::cli {

// How long a verb waits for another participant before it says where it is looking.
constexpr std::chrono::seconds kAloneNoticeAfter{3};

// The notice text: names the verb, the domain, the discovery and the vendor, and how to change them.
std::string AloneNotice(const std::string& verb, const transport::TransportConfig& config, double waited_s);

// Writes AloneNotice to stderr once, `after` the start, if discovery has shown no other participant by
// then; a watcher thread that the destructor stops.
class AloneWatch {
 public:
  AloneWatch(transport::Node& node, std::string verb, std::chrono::seconds after);
  ~AloneWatch();
  AloneWatch(const AloneWatch&) = delete;
  AloneWatch& operator=(const AloneWatch&) = delete;

  // Checks now (for verbs whose work ends before `after`, such as `topic list`).
  void CheckNow(double waited_s);

 private:
  void Watch(std::chrono::seconds after);

  transport::Node& node_;
  const std::string verb_;
  std::mutex mutex_;
  std::condition_variable stop_changed_;
  bool stopping_ = false;
  bool told_ = false;
  std::thread watcher_;
};

// A verb's node: created from the context's `dds` settings, stopped by Ctrl-C, watched for loneliness.
class CliNode {
 public:
  explicit CliNode(ComponentContext& context);
  transport::Node& node() { return node_; }
  AloneWatch& watch() { return watch_; }

 private:
  transport::Node node_;
  AloneWatch watch_;
};

}  // namespace ddslam::cli
