#pragma once
// Where each sensor sits on the robot: the static transforms base_frame -> sensor frame from
// /tf_static (lidar_ingest publishes the laser's; a robot_state_publisher's chain such as
// base_footprint -> base_link -> base_scan is composed), with a configured fallback. Shared by the
// backends.
#include <map>
#include <optional>
#include <string>

#include "common/log.hpp"
#include "grid/geometry.hpp"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam {

class StaticMounts {
 public:
  // `fallback_key` names the configuration key of `fallback` in the log.
  StaticMounts(std::string base_frame, const grid::Pose2& fallback, std::string fallback_key, bool use_tf_static)
      : base_frame_(std::move(base_frame)),
        fallback_(fallback),
        fallback_key_(std::move(fallback_key)),
        use_tf_static_(use_tf_static) {}

  // Subscribes to /tf_static (latched) on `node`; `warn` reports the transforms that are ignored.
  void Subscribe(transport::Node& node, RateLimitedLog& warn);
  // Takes the transforms (every parent -> child); warns (rate-limited) about non-finite ones and
  // non-unit quaternions, which are ignored.
  void Add(const tf2_msgs::msg::dds_::TFMessage_& msg, RateLimitedLog& warn);
  // The mount of sensor frame `frame`: from /tf_static when known (and allowed), else the fallback.
  // Transforms that have arrived but not been handled yet are taken first, so a scan handled
  // before the /tf_static sample in the same spin still gets its mount. Logs the mount the first
  // time and whenever it changes.
  grid::Pose2 MountFor(const std::string& frame);
  // Whether /tf_static has given the mount of `frame` (transforms not handled yet taken first);
  // always true when /tf_static is not used.
  bool Knows(const std::string& frame);

 private:
  std::string base_frame_;
  grid::Pose2 fallback_;
  std::string fallback_key_;
  bool use_tf_static_;
  // The pose of `frame` on base_frame through the chain of static transforms, if they connect.
  std::optional<grid::Pose2> Chain(const std::string& frame) const;

  struct Edge {
    std::string parent;
    grid::Pose2 pose;  // the child in the parent's frame
  };
  std::map<std::string, Edge> parents_;  // child frame -> its parent and pose
  transport::Subscriber<tf2_msgs::msg::dds_::TFMessage_>* subscriber_ = nullptr;
  std::string topic_ = "/tf_static";  // as the node resolved it (for warnings)
  transport::Subscriber<tf2_msgs::msg::dds_::TFMessage_>::Callback on_transforms_;  // Add with Subscribe's log
  grid::Pose2 last_;
  bool announced_ = false;
};

}  // namespace ddslam
