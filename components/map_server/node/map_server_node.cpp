// The map_server process (see map_server_node.hpp).
#include "map_server_node.hpp"

#include <chrono>
#include <ctime>

#include "common/msg_conversions.hpp"
#include "common/node_runner.hpp"

namespace ddslam::map_server {
namespace {

using transport::QosProfile;
using SaveRequest = ddslam_msgs::msg::dds_::SaveMapRequest_;
using SaveResponse = ddslam_msgs::msg::dds_::SaveMapResponse_;

// Our own republication comes back when input and output are the same topic: the same map.
bool SameMap(const nav_msgs::msg::dds_::OccupancyGrid_& a, const nav_msgs::msg::dds_::OccupancyGrid_& b) {
  return a.header().stamp().sec() == b.header().stamp().sec() &&
         a.header().stamp().nanosec() == b.header().stamp().nanosec() && a.info().width() == b.info().width() &&
         a.info().height() == b.info().height() && a.info().resolution() == b.info().resolution() &&
         a.data() == b.data();
}

double SessionOf(const nav_msgs::msg::dds_::OccupancyGrid_& m) { return msgs::ToSeconds(m.info().map_load_time()); }

// A session start as UTC text for logs and file names: 20261215-154125.
std::string SessionName(double start_s) {
  const std::time_t t = static_cast<std::time_t>(start_s);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%d-%H%M%S", &utc);
  return text;
}

}  // namespace

MapServerNode::MapServerNode(const Config& config, transport::Node& node)
    : config_(config),
      map_pub_(node.CreatePublisher<OccupancyGridMsg>(config.output_topic, QosProfile::kLatched)),
      response_pub_(node.CreatePublisher<SaveResponse>(config.response_topic, QosProfile::kLossless)) {
  if (!config.load_map_yaml.empty()) {
    try {
      LoadAndPublish(config.load_map_yaml);
    } catch (const grid::MapIoError& e) {
      throw InputError(std::string("map_server.load_map_yaml: ") + e.what());
    }
  }
  node.Subscribe<OccupancyGridMsg>(config.input_topic, QosProfile::kLatched,
                                   [this](const OccupancyGridMsg& m, const transport::MessageInfo&) { OnMap(m); });
  node.Subscribe<SaveRequest>(config.request_topic, QosProfile::kLossless,
                              [this](const SaveRequest& r, const transport::MessageInfo&) { OnSaveRequest(r); });
  if (config.save_period_s > 0) {
    node.AddTimer(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(config.save_period_s)),
        [this] { SaveConfigured("periodic"); });
  }
  LogInfo("serving ", config.input_topic, " -> ", config.output_topic, " (latched)");
}

void MapServerNode::Finish() {
  if (config_.save_on_shutdown) SaveConfigured("shutdown");
  LogInfo("received ", maps_received_, " maps, rejected ", maps_rejected_, " malformed");
}

// Publishes the map of a nav2 map file (throws grid::MapIoError).
void MapServerNode::LoadAndPublish(const std::string& yaml_path) {
  const grid::OccupancyMap map = grid::LoadMap(yaml_path);
  const double now_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  newest_ = msgs::ToOccupancyGridMsg(map, config_.frame_id, now_s, now_s);
  newest_from_file_ = true;
  map_pub_->Publish(*newest_);
  LogInfo("loaded ", yaml_path, ": ", map.width, " x ", map.height, " cells at ", map.resolution_m, " m");
}

void MapServerNode::SaveConfigured(const char* why) {
  if (config_.save_prefix.empty() || !newest_) return;
  try {
    const auto files = Save(config_.save_prefix, config_.mode);
    LogInfo(why, " save: ", files.yaml_path, ", ", files.image_path);
  } catch (const grid::MapIoError& e) {
    LogError(why, " save failed: ", e.what());
  }
}

void MapServerNode::OnMap(const OccupancyGridMsg& m) {
  const std::string problem = msgs::CheckOccupancyGrid(m);
  if (!problem.empty()) {
    ++maps_rejected_;
    bad_input_.Warn(config_.input_topic, ": dropped a map: ", problem);
    return;
  }
  if (newest_ && SameMap(*newest_, m)) return;
  if (newest_ && !newest_from_file_ && SessionOf(m) != SessionOf(*newest_) && !AcceptSession(m)) return;
  newest_ = m;
  newest_from_file_ = false;
  ++maps_received_;
  map_pub_->Publish(m);
}

bool MapServerNode::AcceptSession(const OccupancyGridMsg& m) {
  const double served = SessionOf(*newest_), offered = SessionOf(m);
  if (offered < served) {
    bad_input_.Warn(config_.input_topic, ": dropped a map of session ", SessionName(offered),
                    ", older than the served session ", SessionName(served));
    return false;
  }
  if (config_.on_new_session == NodeConfig::NewSession::kKeep) {
    if (ignored_session_s_ != offered) {
      LogWarn(config_.input_topic, ": a new SLAM session ", SessionName(offered),
              " publishes a map; still serving the ", "map of session ", SessionName(served),
              " (map_server.on_new_session: keep)");
      ignored_session_s_ = offered;
    }
    return false;
  }
  std::string kept = "it was not saved (map_server.save_prefix is empty)";
  if (!config_.save_prefix.empty()) {
    try {
      kept = "it was saved to " + Save(config_.save_prefix + "-session-" + SessionName(served), config_.mode).yaml_path;
    } catch (const grid::MapIoError& e) {
      kept = std::string("saving it failed: ") + e.what();
    }
  }
  LogWarn(config_.input_topic, ": a new SLAM session ", SessionName(offered), " replaces the map of session ",
          SessionName(served), " (", newest_->info().width(), " x ", newest_->info().height(), " cells); ", kept);
  return true;
}

grid::SavedMapFiles MapServerNode::Save(const std::string& prefix, grid::MapMode mode) const {
  return grid::SaveMap(msgs::ToOccupancyMap(*newest_), prefix, mode, config_.occupied_thresh, config_.free_thresh);
}

void MapServerNode::OnSaveRequest(const SaveRequest& request) {
  SaveResponse response;
  response.request_id(request.request_id());
  try {
    if (!newest_) throw grid::MapIoError("no map received yet on " + config_.input_topic);
    if (request.path_prefix().empty()) throw grid::MapIoError("the request has an empty path_prefix");
    const grid::MapMode mode = request.mode().empty() ? config_.mode : grid::ParseMapMode(request.mode());
    const auto files = Save(request.path_prefix(), mode);
    response.success(true);
    response.yaml_path(files.yaml_path);
    response.image_path(files.image_path);
    response.message("saved " + std::to_string(newest_->info().width()) + " x " +
                     std::to_string(newest_->info().height()) + " cells");
    LogInfo("request ", request.request_id(), ": saved ", files.yaml_path);
  } catch (const grid::MapIoError& e) {
    response.success(false);
    response.message(e.what());
    LogWarn("request ", request.request_id(), ": ", e.what());
  }
  response_pub_->Publish(response);
}

}  // namespace ddslam::map_server
