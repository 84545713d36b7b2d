// The map_server process: keeps the newest /map, republishes it latched so that a subscriber joining
// an hour later gets it at once, saves nav2 map files (on request, every save_period_s, at shutdown)
// and can start from a saved map. Saves go through grid::SaveMap, which never leaves a torn file.
#include <chrono>
#include <optional>

#include "common/component.hpp"
#include "common/log.hpp"
#include "common/msg_conversions.hpp"
#include "ddslam_msgs.h"
#include "grid/map_io.hpp"
#include "nav_msgs.h"
#include "transport/node.hpp"

namespace ddslam::map_server {
namespace {

using transport::QosProfile;
using OccupancyGridMsg = nav_msgs::msg::dds_::OccupancyGrid_;
using SaveRequest = ddslam_msgs::msg::dds_::SaveMapRequest_;
using SaveResponse = ddslam_msgs::msg::dds_::SaveMapResponse_;

// Everything map_server reads from configuration (config/map_server.yaml).
struct NodeConfig {
  std::string input_topic = std::string(transport::topics::kMap);
  std::string output_topic = std::string(transport::topics::kMap);
  std::string frame_id = "map";
  std::string load_map_yaml;
  std::string save_prefix;
  bool save_on_shutdown = true;
  double save_period_s = 0.0;
  grid::MapMode mode = grid::MapMode::kTrinary;
  double occupied_thresh = 0.65;
  double free_thresh = 0.25;
  std::string request_topic = std::string(transport::topics::kSaveMapRequest);
  std::string response_topic = std::string(transport::topics::kSaveMapResponse);
};

NodeConfig Load(const ConfigTree& tree) {
  NodeConfig c;
  const ConfigSection s(tree, "map_server");
  GetTopic(s, "input_topic", c.input_topic);
  GetTopic(s, "output_topic", c.output_topic);
  s.Get("frame_id", c.frame_id);
  s.Get("load_map_yaml", c.load_map_yaml);
  s.Get("save_prefix", c.save_prefix);
  s.Get("save_on_shutdown", c.save_on_shutdown);
  s.Get("save_period_s", c.save_period_s, 0.0, 1e6);
  s.GetEnum<grid::MapMode>(
      "mode", c.mode,
      {{"trinary", grid::MapMode::kTrinary}, {"scale", grid::MapMode::kScale}, {"raw", grid::MapMode::kRaw}});
  s.Get("occupied_thresh", c.occupied_thresh, 0.0, 1.0);
  s.Get("free_thresh", c.free_thresh, 0.0, 1.0);
  if (c.free_thresh >= c.occupied_thresh) s.Fail("free_thresh", "must be less than occupied_thresh");
  GetTopic(s, "request_topic", c.request_topic);
  GetTopic(s, "response_topic", c.response_topic);
  if (c.save_period_s > 0 && c.save_prefix.empty()) s.Fail("save_period_s", "needs save_prefix");
  return c;
}

// The running process: the newest map, its latched republication and the saves.
class MapServerNode {
 public:
  MapServerNode(const NodeConfig& config, transport::Node& node)
      : config_(config),
        map_pub_(node.CreatePublisher<OccupancyGridMsg>(config.output_topic, QosProfile::kLatched)),
        response_pub_(node.CreatePublisher<SaveResponse>(config.response_topic, QosProfile::kLossless)) {
    node.Subscribe<OccupancyGridMsg>(config.input_topic, QosProfile::kLatched,
                                     [this](const OccupancyGridMsg& m, const transport::MessageInfo&) { OnMap(m); });
    node.Subscribe<SaveRequest>(config.request_topic, QosProfile::kLossless,
                                [this](const SaveRequest& r, const transport::MessageInfo&) { OnSaveRequest(r); });
    if (config.save_period_s > 0) {
      node.AddTimer(
          std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(config.save_period_s)),
          [this] { SaveConfigured("periodic"); });
    }
  }

  // Publishes the map of a nav2 map file (throws grid::MapIoError).
  void LoadAndPublish(const std::string& yaml_path) {
    const grid::OccupancyMap map = grid::LoadMap(yaml_path);
    const double now_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    newest_ = msgs::ToOccupancyGridMsg(map, config_.frame_id, now_s);
    map_pub_->Publish(*newest_);
    LogInfo("loaded ", yaml_path, ": ", map.width, " x ", map.height, " cells at ", map.resolution_m, " m");
  }

  void SaveConfigured(const char* why) {
    if (config_.save_prefix.empty() || !newest_) return;
    try {
      const auto files = Save(config_.save_prefix, config_.mode);
      LogInfo(why, " save: ", files.yaml_path, ", ", files.image_path);
    } catch (const grid::MapIoError& e) {
      LogError(why, " save failed: ", e.what());
    }
  }

  bool has_map() const { return newest_.has_value(); }
  uint64_t maps_received() const { return maps_received_; }

 private:
  void OnMap(const OccupancyGridMsg& m) {
    const std::string problem = msgs::CheckOccupancyGrid(m);
    if (!problem.empty()) {
      bad_input_.Warn(config_.input_topic, ": dropped a map: ", problem);
      return;
    }
    // Our own republication comes back when input and output are the same topic: the same map.
    if (newest_ && SameMap(*newest_, m)) return;
    newest_ = m;
    ++maps_received_;
    map_pub_->Publish(m);
  }

  static bool SameMap(const OccupancyGridMsg& a, const OccupancyGridMsg& b) {
    return a.header().stamp().sec() == b.header().stamp().sec() &&
           a.header().stamp().nanosec() == b.header().stamp().nanosec() && a.info().width() == b.info().width() &&
           a.info().height() == b.info().height() && a.info().resolution() == b.info().resolution() &&
           a.data() == b.data();
  }

  grid::SavedMapFiles Save(const std::string& prefix, grid::MapMode mode) const {
    return grid::SaveMap(msgs::ToOccupancyMap(*newest_), prefix, mode, config_.occupied_thresh, config_.free_thresh);
  }

  void OnSaveRequest(const SaveRequest& request) {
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

  const NodeConfig& config_;
  std::unique_ptr<transport::Publisher<OccupancyGridMsg>> map_pub_;
  std::unique_ptr<transport::Publisher<SaveResponse>> response_pub_;
  std::optional<OccupancyGridMsg> newest_;
  uint64_t maps_received_ = 0;
  RateLimitedLog bad_input_;
};

int Run(NodeConfig& config, ComponentContext& context) {
  transport::Node node(context.transport());
  context.OnStop([&node] { node.Stop(); });
  MapServerNode server(config, node);
  if (!config.load_map_yaml.empty()) {
    try {
      server.LoadAndPublish(config.load_map_yaml);
    } catch (const grid::MapIoError& e) {
      LogError("map_server.load_map_yaml: ", e.what());
      return kExitBadInput;
    }
  }
  LogInfo("serving ", config.input_topic, " -> ", config.output_topic, " (latched)");
  node.Spin();
  if (config.save_on_shutdown) server.SaveConfigured("shutdown");
  LogInfo("received ", server.maps_received(), " maps");
  return kExitOk;
}

}  // namespace
}  // namespace ddslam::map_server

int main(int argc, char** argv) {
  using ddslam::map_server::NodeConfig;
  return ddslam::RunComponent<NodeConfig>(
      argc, argv,
      {"map_server", "Keeps the newest /map latched, saves and loads nav2 map files.", "", ddslam::map_server::Load,
       ddslam::map_server::Run});
}
