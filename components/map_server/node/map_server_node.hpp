#pragma once
// The map_server process: keeps the newest /map, republishes it latched so that a subscriber joining
// an hour later gets it at once, saves nav2 map files (on request, every save_period_s, at shutdown)
// and can start from a saved map. Saves go through grid::SaveMap, which never leaves a torn file.
// A map names its SLAM session in info.map_load_time: a map of an older session is dropped, one of a
// newer session (a backend restarted without a checkpoint) replaces the served map only with a
// warning, after the served one was saved to PREFIX-session-<start> (map_server.on_new_session).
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
  // Throws InputError when load_map_yaml cannot be read.
  MapServerNode(const NodeConfig& config, transport::Node& node);
  // Saves at shutdown when save_on_shutdown.
  void Finish();

 private:
  using OccupancyGridMsg = nav_msgs::msg::dds_::OccupancyGrid_;
  void LoadAndPublish(const std::string& yaml_path);
  void SaveConfigured(const char* why);
  void OnMap(const OccupancyGridMsg& m);
  void OnSaveRequest(const ddslam_msgs::msg::dds_::SaveMapRequest_& request);
  // Says what became of a map the store did not simply serve.
  void ReportSession(Offered verdict, double served_s, double offered_s, const std::string& archive_note,
                     int served_width, int served_height);

  const NodeConfig& config_;
  MapStore store_;  // the served map (map_server/map_store.hpp)
  std::unique_ptr<transport::Publisher<OccupancyGridMsg>> map_pub_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::SaveMapResponse_>> response_pub_;
  std::optional<double> ignored_session_s_;  // on_new_session: keep, the session warned about
  uint64_t maps_received_ = 0;
  uint64_t maps_rejected_ = 0;  // malformed maps dropped
  RateLimitedLog bad_input_;
};

}  // namespace ddslam::map_server
