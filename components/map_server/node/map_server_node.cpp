// The map_server process (see map_server_node.hpp).
#include "map_server_node.hpp"

#include <chrono>

#include "runtime/msg_conversions.hpp"
#include "runtime/node_runner.hpp"

namespace ddslam::map_server {
namespace {

using transport::QosProfile;
using SaveRequest = ddslam_msgs::msg::dds_::SaveMapRequest_;
using SaveResponse = ddslam_msgs::msg::dds_::SaveMapResponse_;

double SessionOf(const nav_msgs::msg::dds_::OccupancyGrid_& m) { return msgs::ToSeconds(m.info().map_load_time()); }

}  // namespace

MapServerNode::MapServerNode(const NodeConfig& config, transport::Node& node)
    : config_(config),
      store_(config.store),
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
  map_pub_->Publish(msgs::ToOccupancyGridMsg(map, config_.frame_id, now_s, now_s));
  store_.Offer({map, now_s, now_s, /*from_file=*/true});
  LogInfo("loaded ", yaml_path, ": ", map.width, " x ", map.height, " cells at ", map.resolution_m, " m");
}

void MapServerNode::SaveConfigured(const char* why) {
  try {
    if (const auto files = store_.SaveConfigured()) LogInfo(why, " save: ", files->yaml_path, ", ", files->image_path);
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
  const double served_s = store_.served() ? store_.served()->session_s : 0.0;
  const int served_width = store_.served() ? store_.served()->map.width : 0;
  const int served_height = store_.served() ? store_.served()->map.height : 0;
  std::string archive_note;
  const Offered verdict =
      store_.Offer({msgs::ToOccupancyMap(m), msgs::ToSeconds(m.header().stamp()), SessionOf(m)}, &archive_note);
  ReportSession(verdict, served_s, SessionOf(m), archive_note, served_width, served_height);
  if (verdict != Offered::kServed && verdict != Offered::kNewSession) return;
  ++maps_received_;
  map_pub_->Publish(m);
}

void MapServerNode::ReportSession(Offered verdict, double served_s, double offered_s, const std::string& archive_note,
                                  int served_width, int served_height) {
  if (verdict == Offered::kOlderSession) {
    bad_input_.Warn(config_.input_topic, ": dropped a map of session ", SessionName(offered_s),
                    ", older than the served session ", SessionName(served_s));
  } else if (verdict == Offered::kKeptServed && ignored_session_s_ != offered_s) {
    LogWarn(config_.input_topic, ": a new SLAM session ", SessionName(offered_s),
            " publishes a map; still serving the ", "map of session ", SessionName(served_s),
            " (map_server.on_new_session: keep)");
    ignored_session_s_ = offered_s;
  } else if (verdict == Offered::kNewSession) {
    LogWarn(config_.input_topic, ": a new SLAM session ", SessionName(offered_s), " replaces the map of session ",
            SessionName(served_s), " (", served_width, " x ", served_height, " cells); ", archive_note);
  }
}

void MapServerNode::OnSaveRequest(const SaveRequest& request) {
  SaveResponse response;
  response.request_id(request.request_id());
  try {
    if (!store_.served()) throw grid::MapIoError("no map received yet on " + config_.input_topic);
    if (request.path_prefix().empty()) throw grid::MapIoError("the request has an empty path_prefix");
    const grid::MapMode mode = request.mode().empty() ? config_.store.mode : grid::ParseMapMode(request.mode());
    const auto files = store_.Save(request.path_prefix(), mode);
    response.success(true);
    response.yaml_path(files.yaml_path);
    response.image_path(files.image_path);
    response.message("saved " + std::to_string(store_.served()->map.width) + " x " +
                     std::to_string(store_.served()->map.height) + " cells");
    LogInfo("request ", request.request_id(), ": saved ", files.yaml_path);
  } catch (const grid::MapIoError& e) {
    response.success(false);
    response.message(e.what());
    LogWarn("request ", request.request_id(), ": ", e.what());
  }
  response_pub_->Publish(response);
}

}  // namespace ddslam::map_server
