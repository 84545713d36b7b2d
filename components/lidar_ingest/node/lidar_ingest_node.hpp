#pragma once
// The lidar_ingest process: /scan_raw (a driver's or the replay's LaserScan) in, /scan out —
// validated, REP 117 special values, optional crop/downsample/clip — and the laser mounting pose on
// /tf_static (base_link -> laser), once, latched.
#include <memory>

#include "common/log.hpp"
#include "node_config.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam::lidar_ingest {

// Checks, filters and forwards each scan; publishes the mount with the first.
class LidarIngestNode {
 public:
  using Config = NodeConfig;
  static constexpr const char* kName = "lidar_ingest";
  static constexpr const char* kSummary = "Validates and filters laser scans: /scan_raw -> /scan, mount on /tf_static.";
  static Config LoadConfig(const ConfigTree& tree) { return LoadNodeConfig(tree); }

  LidarIngestNode(const Config& config, transport::Node& node);
  void Finish();

 private:
  void OnScan(const sensor_msgs::msg::dds_::LaserScan_& in);

  const Config& config_;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::LaserScan_>> out_;
  std::unique_ptr<transport::Publisher<tf2_msgs::msg::dds_::TFMessage_>> tf_static_;
  RateLimitedLog bad_input_;
  uint64_t forwarded_ = 0, dropped_ = 0;
  bool mount_published_ = false;
};

}  // namespace ddslam::lidar_ingest
