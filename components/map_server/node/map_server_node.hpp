#pragma once
// The map_server process: keeps the newest /map, republishes it latched so that a subscriber joining
// an hour later gets it at once, saves nav2 map files (on request, every save_period_s, at shutdown)
// and can start from a saved map. Saves go through grid::SaveMap, which never leaves a torn file.
#include <memory>
#include <optional>

#include "common/log.hpp"
#include "ddslam_msgs.h"
#include "nav_msgs.h"
#include "node_config.hpp"
#include "transport/node.hpp"

namespace ddslam::map_server {

// The newest map, its latched republication and the saves.
class MapServerNode {
 public:
  using Config = NodeConfig;
  static constexpr const char* kName = "map_server";
  static constexpr const char* kSummary = "Keeps the newest /map latched, saves and loads nav2 map files.";
  static Config LoadConfig(const ConfigTree& tree) { return LoadNodeConfig(tree); }

  // Throws InputError when load_map_yaml cannot be read.
  MapServerNode(const Config& config, transport::Node& node);
  // Saves at shutdown when save_on_shutdown.
  void Finish();

 private:
  using OccupancyGridMsg = nav_msgs::msg::dds_::OccupancyGrid_;
  void LoadAndPublish(const std::string& yaml_path);
  void SaveConfigured(const char* why);
  void OnMap(const OccupancyGridMsg& m);
  void OnSaveRequest(const ddslam_msgs::msg::dds_::SaveMapRequest_& request);
  grid::SavedMapFiles Save(const std::string& prefix, grid::MapMode mode) const;

  const Config& config_;
  std::unique_ptr<transport::Publisher<OccupancyGridMsg>> map_pub_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::SaveMapResponse_>> response_pub_;
  std::optional<OccupancyGridMsg> newest_;
  uint64_t maps_received_ = 0;
  RateLimitedLog bad_input_;
};

}  // namespace ddslam::map_server
