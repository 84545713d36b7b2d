#pragma once
// The messages a robot's drivers publish, built from the synthetic world's scans and known poses,
// for tests that play the drivers.
#include "common/msg_conversions.hpp"
#include "nav_msgs.h"
#include "sensor_msgs.h"
#include "tinyslam/scan.hpp"

namespace ddslam::testing {

inline sensor_msgs::msg::dds_::LaserScan_ ScanMessage(const tinyslam::Scan& s, double stamp_s) {
  sensor_msgs::msg::dds_::LaserScan_ scan;
  scan.header().stamp(msgs::ToTime(stamp_s));
  scan.header().frame_id("laser");
  scan.angle_min(static_cast<float>(s.angle_min_rad));
  scan.angle_max(static_cast<float>(s.angle_max_rad()));
  scan.angle_increment(static_cast<float>(s.angle_increment_rad));
  scan.range_min(static_cast<float>(s.range_min_m));
  scan.range_max(static_cast<float>(s.range_max_m));
  scan.ranges(s.ranges_m);
  return scan;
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
