// A CLI verb's node and its notice when it finds nobody (see cli_node.hpp).
#include "cli_node.hpp"

#include <iostream>
#include <sstream>

#include "transport/topic_discovery.hpp"

namespace ddslam::cli {

std::string AloneNotice(const std::string& verb, const transport::TransportConfig& config, double waited_s) {
  std::ostringstream text;
  text << verb << ": no other DDS participant found in " << waited_s << " s on domain " << config.domain_id
       << " with discovery '" << transport::ToString(config.discovery) << "' (" << transport::ToString(config.vendor)
       << "). A graph on another domain or discovery is not seen: set ROS_DOMAIN_ID (or --set dds.domain_id=N) and "
          "ROS_AUTOMATIC_DISCOVERY_RANGE (or --set dds.discovery=lan|localhost) as the graph has them.";
  return text.str();
}

AloneWatch::AloneWatch(transport::Node& node, std::string verb, std::chrono::seconds after)
    : node_(node), verb_(std::move(verb)), watcher_([this, after] { Watch(after); }) {}

AloneWatch::~AloneWatch() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  stop_changed_.notify_all();
  watcher_.join();
}

void AloneWatch::Watch(std::chrono::seconds after) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (stop_changed_.wait_for(lock, after, [this] { return stopping_; })) return;
  lock.unlock();
  CheckNow(static_cast<double>(after.count()));
}

void AloneWatch::CheckNow(double waited_s) {
  if (transport::OtherParticipantCount(node_.participant()) > 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (told_) return;
  told_ = true;
  std::cerr << AloneNotice(verb_, node_.config(), waited_s) << std::endl;
}

CliNode::CliNode(ComponentContext& context)
    : node_(context.transport()), watch_(node_, context.name(), kAloneNoticeAfter) {
  context.OnStop([this] { node_.Stop(); });
}

}  // namespace ddslam::cli
