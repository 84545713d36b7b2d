#pragma once
// The messages a robot's drivers publish, built from the synthetic world's scans and known poses,
// for tests that play the drivers.
#include "grid/laser_scan.hpp"
#include "nav_msgs.h"
#include "runtime/msg_conversions.hpp"
#include "sensor_msgs.h"

namespace ddslam::testing {

inline sensor_msgs::msg::dds_::LaserScan_ ScanMessage(grid::LaserScan s, double stamp_s) {
  s.stamp_s = stamp_s;
  return msgs::ToLaserScanMsg(s, "laser");
}

inline nav_msgs::msg::dds_::Odometry_ OdometryMessage(const grid::Pose2& pose, double stamp_s) {
  nav_msgs::msg::dds_::Odometry_ o;
  o.header().stamp(msgs::ToTime(stamp_s));
  o.header().frame_id("odom");
  o.child_frame_id("base_link");
  o.pose().pose(msgs::ToPose(pose));
  return o;
}

}  // namespace ddslam::testing
