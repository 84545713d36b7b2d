#pragma once
// The lidar_ingest process: /scan_raw (a driver's or the replay's LaserScan), a 3D lidar's point
// clouds (sliced to a planar scan) or a lidar on a serial port (the LDS-01) in, /scan out — validated, REP 117 special
// values, optional crop/downsample/clip — the laser mounting pose on /tf_static (base_link -> laser), once, latched,
// and its counts on /lidar_ingest/status after each dropped scan and when it stops.
#include <deque>
#include <memory>
#include <optional>

#include "common/log.hpp"
#include "ddslam_msgs.h"
#include "lidar_ingest/mount_chain.hpp"
#include "lidar_ingest/serial_lidar.hpp"
#include "lidar_ingest/serial_port.hpp"
#include "node_config.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam::lidar_ingest {

// Checks, filters and forwards each scan; publishes the mount with the first.
class LidarIngestNode {
 public:
  LidarIngestNode(const NodeConfig& config, transport::Node& node);
  void Finish();

 private:
  void OnScan(const sensor_msgs::msg::dds_::LaserScan_& in);
  // A cloud source: the cloud's height band as a planar scan (lidar_ingest/cloud_slice.hpp).
  void OnCloud(const sensor_msgs::msg::dds_::PointCloud2_& in);
  // Slices one cloud on `mount` and forwards it.
  void SliceAndForward(const sensor_msgs::msg::dds_::PointCloud2_& in, const Mount3& mount);
  // The held clouds go out once their frame's mount is on /tf_static or the wait is over.
  void ReleaseHeldClouds();
  // The cloud frame's mount: /tf_static's chain, else the configured one (chosen once, at the first
  // cloud, or when the wait for the chain is over); nullopt while still waiting.
  std::optional<Mount3> CloudMountFor(const std::string& frame);
  // Filters and publishes one scan; `driver_stamp` is the input message's, kept bit for bit.
  void Forward(const grid::LaserScan& scan, const std::string& frame,
               const builtin_interfaces::msg::dds_::Time_* driver_stamp, float scan_time_s);
  // Counts a dropped scan and says so on /lidar_ingest/status.
  void CountDrop();
  // A serial source: (re)opens the device, reads what arrived, publishes completed turns.
  void PollSerial();

  const NodeConfig& config_;
  std::unique_ptr<transport::Publisher<sensor_msgs::msg::dds_::LaserScan_>> out_;
  std::unique_ptr<transport::Publisher<tf2_msgs::msg::dds_::TFMessage_>> tf_static_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::FrontEndStatus_>> status_;
  const std::string serial_frame_;  // a serial source's scans: frame_id, or laser under the namespace
  RateLimitedLog bad_input_;
  uint64_t forwarded_ = 0, dropped_ = 0;
  bool mount_published_ = false;
  MountChain tf_static_mounts_;  // cloud source: /tf_static's transforms
  std::deque<sensor_msgs::msg::dds_::PointCloud2_> held_clouds_;
  std::optional<double> first_cloud_wall_s_;
  bool cloud_wait_over_ = false;
  bool mount_decided_ = false;
  bool mount_from_tf_ = false;       // the clouds' mount comes from /tf_static (then it is not published here)
  bool driver_timing_told_ = false;  // beam_timing.driver auto: the recognised driver said once
  std::unique_ptr<SerialPort> serial_;
  std::unique_ptr<SerialLidarProtocol> protocol_;
  double next_open_s_ = 0;  // monotonic: when to retry opening the device
  uint64_t connects_ = 0, disconnects_ = 0;
  RateLimitedLog serial_log_;
};

}  // namespace ddslam::lidar_ingest
