#pragma once
// Everything the lidar_ingest process reads from configuration (config/lidar_ingest.yaml lists every key).
#include <string>

#include "common/config.hpp"
#include "common/topics.hpp"
#include "grid/geometry.hpp"
#include "keys/key_set.hpp"
#include "lidar_ingest/beam_timing.hpp"
#include "lidar_ingest/cloud_slice.hpp"
#include "lidar_ingest/scan_filter.hpp"
#include "lidar_ingest/scip2_protocol.hpp"

namespace ddslam::lidar_ingest {

// A cloud source: its sensor_msgs/PointCloud2 topic, the slice (lidar_ingest/cloud_slice.hpp) and the
// sensor's height and tilt on base_frame (its x, y and yaw are the node's `mount`), unless /tf_static
// gives the chain base_frame -> the cloud's frame (use_tf_static_mount), for which the first clouds
// wait at most mount_wait_s of wall time.
struct CloudSourceConfig {
  std::string topic = "/points";
  CloudSliceConfig slice;
  double height_m = 0;
  double roll_rad = 0;
  double pitch_rad = 0;
  bool use_tf_static_mount = true;
  double mount_wait_s = 2.0;
};

struct NodeConfig {
  // Where scans come from: a topic (`topic`: input_topic), a 3D lidar's point clouds (`cloud`:
  // cloud.topic, sliced to a planar scan), or a lidar on a serial port read directly
  // (`lds01:DEVICE`, the TurtleBot3's LDS-01; `scip2:DEVICE`, a Hokuyo URG over SCIP 2.0).
  enum class Source { kTopic, kCloud, kLds01, kScip2 } source = Source::kTopic;
  CloudSourceConfig cloud;  // a cloud source (cloud.*)
  // The cloud sensor's 3D mount: `mount`'s x, y, yaw with the cloud's height and tilt.
  Mount3 CloudMount() const {
    return {mount.x_m, mount.y_m, cloud.height_m, cloud.roll_rad, cloud.pitch_rad, mount.yaw_rad};
  }
  Scip2Config scip2;          // the URG's geometry (scip2.*)
  std::string serial_device;  // with a serial source
  int serial_baud = 230400;
  double reconnect_period_s = 1.0;  // a serial device that is absent or went away is retried this often
  std::string input_topic = std::string(topics::kScanRaw);
  std::string output_topic = std::string(topics::kScan);
  std::string frame_id;  // empty: keep the input's
  std::string base_frame = "base_link";
  // Publish base_frame -> the scan's frame on /tf_static (false where another node, e.g. the replay
  // of a dataset that knows its laser mount or a robot_state_publisher, already does).
  bool publish_mount = true;
  grid::Pose2 mount;  // laser pose on base_frame
  ScanFilterConfig filter;
  BeamTimingConfig beam_timing;  // a topic source's driver timing, rewritten before the filter (beam_timing.*)
};

// The process's keys under `lidar_ingest:`, declared once (docs/configuration.md lists them).
const keys::KeySet<NodeConfig>& NodeKeys();
// Reads the `lidar_ingest` section; throws ConfigError naming the key.
NodeConfig LoadNodeConfig(const ConfigTree& tree);
// The process: its executable name (the log tag), its --help line and LoadNodeConfig.
extern const ProcessInfo<NodeConfig> kProcess;

}  // namespace ddslam::lidar_ingest
