// The odometry process: a robot base driver's (or the replay's) raw odometry in; /odom out with the
// configured covariance, and tf odom -> base_link. Inputs (odometry.input):
//   passthrough  the upstream Odometry's pose (/odom_raw), checked;
//   velocity     the upstream Odometry's twist (linear.x, angular.z) integrated exactly over each
//                interval: a message's velocities hold until the next;
//   wheel_ticks  sensor_msgs/JointState (/joint_states) with the two wheel joints' positions as raw
//                encoder counts (counter wrap-around handled) or as angles in rad: differential drive.
#include <cmath>

#include "common/component.hpp"
#include "common/log.hpp"
#include "common/msg_conversions.hpp"
#include "nav_msgs.h"
#include "odometry/kinematics.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam::odometry {
namespace {

using transport::QosProfile;

// Everything the odometry process reads from configuration (config/odometry.yaml).
struct NodeConfig {
  std::string input = "passthrough";
  std::string input_topic = std::string(transport::topics::kOdomRaw);
  std::string joint_states_topic = std::string(transport::topics::kJointStates);
  std::string output_topic = std::string(transport::topics::kOdom);
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  // Diagonals of the 6x6 pose and twist covariances (x, y, z, roll, pitch, yaw), SI units squared.
  std::vector<double> pose_covariance_diagonal = {0.01, 0.01, 1e6, 1e6, 1e6, 0.0025};
  std::vector<double> twist_covariance_diagonal = {0.01, 0.01, 1e6, 1e6, 1e6, 0.0025};
  bool publish_tf = true;
  // wheel_ticks input.
  std::string left_joint = "wheel_left_joint";
  std::string right_joint = "wheel_right_joint";
  bool positions_in_ticks = true;  // false: the positions are wheel angles in rad
  DiffDriveConfig wheels;
};

NodeConfig Load(const ConfigTree& tree) {
  NodeConfig c;
  const ConfigSection s(tree, "odometry");
  s.GetEnum<std::string>("input", c.input,
                         {{"passthrough", "passthrough"}, {"velocity", "velocity"}, {"wheel_ticks", "wheel_ticks"}});
  GetTopic(s, "input_topic", c.input_topic);
  GetTopic(s, "joint_states_topic", c.joint_states_topic);
  GetTopic(s, "output_topic", c.output_topic);
  s.Get("odom_frame", c.odom_frame);
  s.Get("base_frame", c.base_frame);
  s.Get("pose_covariance_diagonal", c.pose_covariance_diagonal, 6);
  s.Get("twist_covariance_diagonal", c.twist_covariance_diagonal, 6);
  s.Get("publish_tf", c.publish_tf);
  for (const auto& [key, diagonal] : {std::pair{"pose_covariance_diagonal", &c.pose_covariance_diagonal},
                                      std::pair{"twist_covariance_diagonal", &c.twist_covariance_diagonal}}) {
    for (double v : *diagonal) {
      if (v < 0) s.Fail(key, "variances must be >= 0");
    }
  }
  const ConfigSection w = s.Sub("wheels");
  w.Get("left_joint", c.left_joint);
  w.Get("right_joint", c.right_joint);
  if (c.left_joint.empty() || c.left_joint == c.right_joint)
    w.Fail("right_joint", "expected two different joint names");
  w.GetEnum<bool>("position_unit", c.positions_in_ticks, {{"ticks", true}, {"rad", false}});
  w.Get("ticks_per_turn", c.wheels.ticks_per_turn, 1e-9);
  w.Get("wheel_radius_m", c.wheels.wheel_radius_m, 1e-6);
  w.Get("axle_length_m", c.wheels.axle_length_m, 1e-6);
  w.GetInt("counter_bits", c.wheels.counter_bits, 8, 64);
  return c;
}

// Finds the two wheels in a JointState; returns the problem, or "" with their positions set.
std::string WheelPositions(const sensor_msgs::msg::dds_::JointState_& m, const NodeConfig& c, double& left,
                           double& right) {
  if (m.position().size() != m.name().size()) {
    return std::to_string(m.name().size()) + " names but " + std::to_string(m.position().size()) + " positions";
  }
  int found = 0;
  for (size_t i = 0; i < m.name().size(); ++i) {
    if (m.name()[i] == c.left_joint) left = m.position()[i], found |= 1;
    if (m.name()[i] == c.right_joint) right = m.position()[i], found |= 2;
  }
  if (found != 3) return "no " + (found & 1 ? c.right_joint : c.left_joint) + " joint";
  if (!std::isfinite(left) || !std::isfinite(right)) return "a wheel position is not finite";
  if (c.positions_in_ticks &&
      (std::abs(left) > 9e15 || std::abs(right) > 9e15 || left != std::floor(left) || right != std::floor(right))) {
    return "wheel positions are not whole tick counts (position_unit: ticks)";
  }
  return "";
}

int Run(NodeConfig& config, ComponentContext& context) {
  transport::Node node(context.transport());
  context.OnStop([&node] { node.Stop(); });
  auto out = node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>(config.output_topic, QosProfile::kSensor);
  auto tf = node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(transport::topics::kTf, QosProfile::kState);
  RateLimitedLog bad_input;
  uint64_t forwarded = 0, dropped = 0;
  double last_stamp = -1e300;

  // Sends one odometry estimate (its pose and twist already set) with this process's frames and covariances.
  const auto emit = [&](nav_msgs::msg::dds_::Odometry_& msg) {
    msg.header().frame_id(config.odom_frame);
    msg.child_frame_id(config.base_frame);
    for (size_t i = 0; i < 6; ++i) {
      msg.pose().covariance()[i * 7] = config.pose_covariance_diagonal[i];
      msg.twist().covariance()[i * 7] = config.twist_covariance_diagonal[i];
    }
    if (out->Publish(msg)) ++forwarded;
    if (!config.publish_tf) return;
    geometry_msgs::msg::dds_::TransformStamped_ t;
    t.header() = msg.header();
    t.child_frame_id(config.base_frame);
    t.transform().translation().x(msg.pose().pose().position().x());
    t.transform().translation().y(msg.pose().pose().position().y());
    t.transform().translation().z(msg.pose().pose().position().z());
    t.transform().rotation(msg.pose().pose().orientation());
    tf2_msgs::msg::dds_::TFMessage_ m;
    m.transforms().push_back(t);
    tf->Publish(m);
  };
  const auto drop = [&](const std::string& topic, const std::string& problem) {
    ++dropped;
    bad_input.Warn(topic, ": dropped a message: ", problem);
  };

  std::string source = config.input_topic;
  if (config.input == "wheel_ticks") {
    source = config.joint_states_topic;
    WheelOdometry wheels(config.wheels);
    node.Subscribe<sensor_msgs::msg::dds_::JointState_>(
        config.joint_states_topic, QosProfile::kSensor,
        [&, wheels](const sensor_msgs::msg::dds_::JointState_& in, const auto&) mutable {
          const double stamp = msgs::ToSeconds(in.header().stamp());
          double left = 0, right = 0;
          std::string problem = WheelPositions(in, config, left, right);
          if (problem.empty() && !(stamp > last_stamp)) problem = "stamp not after the previous one";
          if (!problem.empty()) return drop(config.joint_states_topic, problem);
          const double dt_s = stamp - last_stamp;
          const bool first = last_stamp < -1e299;
          last_stamp = stamp;
          const grid::Pose2 pose = config.positions_in_ticks
                                       ? wheels.Update(static_cast<int64_t>(left), static_cast<int64_t>(right))
                                       : wheels.UpdateAngles(left, right);
          nav_msgs::msg::dds_::Odometry_ msg;
          msg.header().stamp(in.header().stamp());
          msg.pose().pose(msgs::ToPose(pose));
          if (!first) {  // the mean velocities over the interval that ends here
            msg.twist().twist().linear().x(wheels.last_distance_m() / dt_s);
            msg.twist().twist().angular().z(wheels.last_turn_rad() / dt_s);
          }
          emit(msg);
        });
  } else {
    const bool integrate = config.input == "velocity";
    grid::Pose2 integrated;  // velocity input: the pose so far, from (0, 0, 0)
    double last_v_mps = 0, last_w_radps = 0;
    node.Subscribe<nav_msgs::msg::dds_::Odometry_>(
        config.input_topic, QosProfile::kSensor,
        [&, integrate, integrated, last_v_mps, last_w_radps](const nav_msgs::msg::dds_::Odometry_& in,
                                                             const auto&) mutable {
          const double stamp = msgs::ToSeconds(in.header().stamp());
          std::string problem = msgs::CheckOdometry(in);
          if (problem.empty() && !(stamp > last_stamp)) problem = "stamp not after the previous one";
          const double v_mps = in.twist().twist().linear().x(), w_radps = in.twist().twist().angular().z();
          if (problem.empty() && integrate && (!std::isfinite(v_mps) || !std::isfinite(w_radps))) {
            problem = "the twist is not finite";
          }
          if (!problem.empty()) return drop(config.input_topic, problem);
          nav_msgs::msg::dds_::Odometry_ msg = in;
          if (integrate) {
            if (last_stamp > -1e299)
              integrated = IntegrateVelocity(integrated, last_v_mps, last_w_radps, stamp - last_stamp);
            last_v_mps = v_mps;
            last_w_radps = w_radps;
            msg.pose().pose(msgs::ToPose(integrated));
          }
          last_stamp = stamp;
          emit(msg);
        });
  }
  LogInfo(config.input == "passthrough" ? "forwarding " : "integrating ", config.input, " from ", source, " -> ",
          config.output_topic);
  node.Spin();
  // Lossless graphs: what has arrived is forwarded, and acknowledged, before leaving.
  while (node.SpinSome() > 0) {
  }
  out->WaitForAcknowledgments(std::chrono::seconds(30));
  LogInfo("forwarded ", forwarded, " odometry messages, dropped ", dropped);
  return kExitOk;
}

}  // namespace
}  // namespace ddslam::odometry

int main(int argc, char** argv) {
  using ddslam::odometry::NodeConfig;
  return ddslam::RunComponent<NodeConfig>(
      argc, argv,
      {"odometry",
       "Odometry front end: /odom_raw (pose or velocities) or /joint_states (wheel encoders) -> /odom with "
       "covariance, tf odom -> base_link.",
       "", ddslam::odometry::Load, ddslam::odometry::Run});
}
