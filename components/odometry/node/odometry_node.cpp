// The odometry process (see odometry_node.hpp).
#include "odometry_node.hpp"

#include <algorithm>
#include <chrono>

#include "common/monotonic_clock.hpp"
#include "common/topics.hpp"
#include "runtime/msg_conversions.hpp"

namespace ddslam::odometry {

using transport::QosProfile;

OdometryNode::OdometryNode(const NodeConfig& config, transport::Node& node)
    : config_(config),
      out_(node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>(config.output_topic, QosProfile::kSensor)),
      tf_(node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(topics::kTf, QosProfile::kState)),
      status_(
          node.CreatePublisher<ddslam_msgs::msg::dds_::FrontEndStatus_>(topics::kOdometryStatus, QosProfile::kState)) {
  if (config.input) estimator_.emplace(*config.input, config.wheels, config.positions_in_ticks);
  if (config.imu_use != ImuUse::kOff) {
    fusion_.emplace(HeadingFusionConfig{config.gyro, config.imu_use == ImuUse::kOrientation, config.imu_max_wait_s});
    node.Subscribe<sensor_msgs::msg::dds_::Imu_>(
        config.imu_topic, QosProfile::kSensor,
        [this](const sensor_msgs::msg::dds_::Imu_& in, const transport::MessageInfo&) { OnImu(in); });
    // An estimate waiting for an IMU that went silent goes out when its wait ends, even if nothing arrives.
    node.AddTimer(std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::duration<double>(std::max(0.01, config.imu_max_wait_s / 4))),
                  [this] { EmitFused(fusion_->Ready(MonotonicSeconds())); });
  }
  const bool wheels = !config.input || *config.input == OdometryInput::kWheelTicks;
  const bool odometry = !config.input || *config.input != OdometryInput::kWheelTicks;
  if (wheels) {
    node.Subscribe<sensor_msgs::msg::dds_::JointState_>(
        config.joint_states_topic, QosProfile::kSensor,
        [this](const sensor_msgs::msg::dds_::JointState_& in, const transport::MessageInfo&) { OnJointStates(in); });
  }
  if (odometry) {
    node.Subscribe<nav_msgs::msg::dds_::Odometry_>(
        config.input_topic, QosProfile::kSensor,
        [this](const nav_msgs::msg::dds_::Odometry_& in, const transport::MessageInfo&) { OnOdometry(in); });
  }
  const std::string from = wheels && odometry ? config.input_topic + " or " + config.joint_states_topic
                                              : (wheels ? config.joint_states_topic : config.input_topic);
  const char* verb = config.input == OdometryInput::kPassthrough ? "forwarding " : "integrating ";
  LogInfo(config.input ? verb + std::string(ToString(*config.input)) : std::string("auto input (the first to arrive)"),
          " from ", from,
          config.imu_use == ImuUse::kOff ? std::string()
                                         : std::string(", heading from ") + config.imu_topic +
                                               (config.imu_use == ImuUse::kRate ? "'s gyro rate" : "'s orientation"),
          " -> ", config.output_topic);
}

bool OdometryNode::Use(OdometryInput input, const std::string& topic) {
  if (!estimator_) {
    estimator_.emplace(input, config_.wheels, config_.positions_in_ticks);
    LogInfo("input: auto -> ", ToString(input), " (the first sample came on ", topic, ")");
  }
  if (estimator_->input() == input) return true;
  Drop(topic, std::string("this process integrates its ") + ToString(estimator_->input()) + " input");
  return false;
}

void OdometryNode::Drop(const std::string& topic, const std::string& problem) {
  ++dropped_;
  status_->Publish(msgs::ToFrontEndStatus(kProcess.name, forwarded_, dropped_));
  bad_input_.Warn(topic, ": dropped a message: ", problem);
}

void OdometryNode::OnOdometry(const nav_msgs::msg::dds_::Odometry_& in) {
  const std::string problem = msgs::CheckOdometry(in);
  if (!problem.empty()) return Drop(config_.input_topic, problem);
  // ROS convention for sensor messages: a covariance whose first element is -1 marks the field as not provided.
  const OdometryInput kind = in.pose().covariance()[0] == -1.0 ? OdometryInput::kVelocity : OdometryInput::kPassthrough;
  if (!Use(estimator_ ? estimator_->input() : kind, config_.input_topic)) return;
  const OdometryEstimate e =
      estimator_->AddOdometry(msgs::ToSeconds(in.header().stamp()), msgs::ToPose2(in.pose().pose()),
                              in.twist().twist().linear().x(), in.twist().twist().angular().z());
  if (!e.problem.empty()) return Drop(config_.input_topic, e.problem);
  Process(e, &in);
}

void OdometryNode::OnJointStates(const sensor_msgs::msg::dds_::JointState_& in) {
  const std::string& topic = config_.joint_states_topic;
  if (in.position().size() != in.name().size()) {
    return Drop(topic,
                std::to_string(in.name().size()) + " names but " + std::to_string(in.position().size()) + " positions");
  }
  double left = 0, right = 0;
  int found = 0;
  for (size_t i = 0; i < in.name().size(); ++i) {
    if (in.name()[i] == config_.left_joint) left = in.position()[i], found |= 1;
    if (in.name()[i] == config_.right_joint) right = in.position()[i], found |= 2;
  }
  if (found != 3) return Drop(topic, "no " + (found & 1 ? config_.right_joint : config_.left_joint) + " joint");
  if (!Use(OdometryInput::kWheelTicks, topic)) return;
  const OdometryEstimate e = estimator_->AddWheelPositions(msgs::ToSeconds(in.header().stamp()), left, right);
  if (!e.problem.empty()) return Drop(topic, e.problem);
  Process(e, nullptr);
}

void OdometryNode::OnImu(const sensor_msgs::msg::dds_::Imu_& in) {
  const bool orientation = config_.imu_use == ImuUse::kOrientation;
  if (const std::string problem = msgs::CheckImu(in, orientation); !problem.empty()) {
    return Drop(config_.imu_topic, problem);
  }
  const double yaw_rad = orientation ? msgs::YawOf(in.orientation()) : 0.0;
  const std::string problem = fusion_->AddImu(msgs::ToSeconds(in.header().stamp()), in.angular_velocity().z(), yaw_rad);
  if (!problem.empty()) return Drop(config_.imu_topic, problem);
  EmitFused(fusion_->Ready(MonotonicSeconds()));
}

void OdometryNode::Process(const OdometryEstimate& e, const nav_msgs::msg::dds_::Odometry_* upstream) {
  if (!fusion_) return Emit(e, upstream);
  fusion_->AddWheels(e, MonotonicSeconds());
  waiting_upstream_.push_back(upstream ? std::optional(*upstream) : std::nullopt);
  EmitFused(fusion_->Ready(MonotonicSeconds()));
}

void OdometryNode::EmitFused(const std::vector<OdometryEstimate>& fused) {
  for (const OdometryEstimate& e : fused) {
    const std::optional<nav_msgs::msg::dds_::Odometry_> upstream = std::move(waiting_upstream_.front());
    waiting_upstream_.pop_front();
    Emit(e, upstream ? &*upstream : nullptr);
  }
  if (!warned_no_imu_ && fusion_->uncovered() > 0 && !fusion_->gyro().newest_stamp_s()) {
    warned_no_imu_ = true;
    LogWarn("no ", config_.imu_topic, " sample yet: the odometry's own heading stands until the IMU speaks");
  }
}

// Sends one estimate with this process's frames and covariances. Passthrough keeps the upstream
// pose whole (z, roll, pitch included).
void OdometryNode::Emit(const OdometryEstimate& e, const nav_msgs::msg::dds_::Odometry_* upstream) {
  nav_msgs::msg::dds_::Odometry_ msg;
  if (upstream != nullptr) {
    msg = *upstream;
    if (estimator_->input() != OdometryInput::kPassthrough || fusion_) msg.pose().pose(msgs::ToPose(e.pose));
    if (fusion_) msg.twist().twist().angular().z(e.angular_radps);
  } else {
    msg.header().stamp(msgs::ToTime(e.stamp_s));
    msg.pose().pose(msgs::ToPose(e.pose));
    msg.twist().twist().linear().x(e.linear_mps);
    msg.twist().twist().angular().z(e.angular_radps);
  }
  msg.header().frame_id(config_.odom_frame);
  msg.child_frame_id(config_.base_frame);
  for (size_t i = 0; i < 6; ++i) {
    msg.pose().covariance()[i * 7] = config_.pose_covariance_diagonal[i];
    msg.twist().covariance()[i * 7] = config_.twist_covariance_diagonal[i];
  }
  if (out_->Publish(msg)) ++forwarded_;
  if (config_.publish_tf) {
    tf_->Publish(msgs::ToTfMessage(
        msgs::ToTransform(msg.header().stamp(), config_.odom_frame, config_.base_frame, msg.pose().pose())));
  }
}

void OdometryNode::Finish() {
  // Lossless graphs: what has arrived is forwarded, and acknowledged, before leaving.
  if (fusion_) {
    EmitFused(fusion_->Flush());
    const GyroIntegrator& gyro = fusion_->gyro();
    LogInfo("gyro bias ", gyro.bias_radps(), " rad/s",
            gyro.bias_known() ? "" : " (not learned: never still long enough)", "; ", fusion_->uncovered(),
            " odometry intervals without IMU samples kept their own heading");
  }
  out_->WaitForAcknowledgments(std::chrono::seconds(30));
  status_->Publish(msgs::ToFrontEndStatus(kProcess.name, forwarded_, dropped_));
  status_->WaitForAcknowledgments(std::chrono::seconds(5));
  LogInfo("forwarded ", forwarded_, " odometry messages, dropped ", dropped_);
}

}  // namespace ddslam::odometry
