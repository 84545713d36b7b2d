// Sensor mounts from /tf_static (see static_mounts.hpp).
#include "runtime/static_mounts.hpp"

#include <cmath>

#include "common/topics.hpp"
#include "runtime/msg_conversions.hpp"

namespace ddslam {

void StaticMounts::Add(const tf2_msgs::msg::dds_::TFMessage_& msg, RateLimitedLog& warn) {
  for (const auto& t : msg.transforms()) {
    if (t.child_frame_id().empty() || t.child_frame_id() == t.header().frame_id()) continue;
    const auto& v = t.transform().translation();
    const auto& q = t.transform().rotation();
    const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
    if (!std::isfinite(v.x()) || !std::isfinite(v.y()) || !std::isfinite(norm) || std::abs(norm - 1.0) > 1e-3) {
      warn.Warn(topic_, ": ignored a transform to '", t.child_frame_id(), "': not finite or not a unit quaternion");
      continue;
    }
    parents_[t.child_frame_id()] = {t.header().frame_id(), {v.x(), v.y(), msgs::YawOf(q)}};
  }
}

std::optional<grid::Pose2> StaticMounts::Chain(const std::string& frame) const {
  // base_frame -> p1 -> ... -> frame, composed from the frame up (planar: x, y, yaw).
  grid::Pose2 in_parent;
  std::string at = frame;
  for (size_t hops = 0; hops <= parents_.size(); ++hops) {
    if (at == base_frame_) return in_parent;
    const auto edge = parents_.find(at);
    if (edge == parents_.end()) return std::nullopt;
    in_parent = grid::Compose(edge->second.pose, in_parent);
    at = edge->second.parent;
  }
  return std::nullopt;  // a cycle
}

void StaticMounts::Subscribe(transport::Node& node, RateLimitedLog& warn) {
  on_transforms_ = [this, &warn](const tf2_msgs::msg::dds_::TFMessage_& m, const transport::MessageInfo&) {
    Add(m, warn);
  };
  subscriber_ = &node.Subscribe<tf2_msgs::msg::dds_::TFMessage_>(topics::kTfStatic, transport::QosProfile::kLatched,
                                                                 on_transforms_);
  topic_ = subscriber_->topic();
}

bool StaticMounts::Knows(const std::string& frame) {
  if (!use_tf_static_) return true;
  if (subscriber_ != nullptr) subscriber_->TakeAll(on_transforms_);
  return Chain(frame).has_value();
}

grid::Pose2 StaticMounts::MountFor(const std::string& frame) {
  if (subscriber_ != nullptr) subscriber_->TakeAll(on_transforms_);
  const std::optional<grid::Pose2> chained = use_tf_static_ ? Chain(frame) : std::nullopt;
  const grid::Pose2 mount = chained.value_or(fallback_);
  if (!announced_ || mount.x_m != last_.x_m || mount.y_m != last_.y_m || mount.yaw_rad != last_.yaw_rad) {
    LogInfo("laser mount for frame '", frame, "': [", mount.x_m, ", ", mount.y_m, ", ", mount.yaw_rad, "] from ",
            chained ? "/tf_static" : fallback_key_);
    if (announced_) LogWarn("the laser mount changed after scans were inserted with the previous one");
    announced_ = true;
    last_ = mount;
  }
  return mount;
}

}  // namespace ddslam
