// The odometry process: an upstream Odometry topic (a robot base driver's or the replay's
// /odom_raw) in; /odom out with the configured covariance, and tf odom -> base_link. Inputs:
// passthrough (the upstream pose, checked) or velocity (the upstream twist's linear.x and
// angular.z, integrated exactly over each interval: a message's velocities hold until the next).
#include <cmath>

#include "common/component.hpp"
#include "common/log.hpp"
#include "common/msg_conversions.hpp"
#include "nav_msgs.h"
#include "odometry/kinematics.hpp"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam::odometry {
namespace {

using transport::QosProfile;

// Everything the odometry process reads from configuration (config/odometry.yaml).
struct NodeConfig {
  std::string input = "passthrough";
  std::string input_topic = std::string(transport::topics::kOdomRaw);
  std::string output_topic = std::string(transport::topics::kOdom);
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  // Diagonals of the 6x6 pose and twist covariances (x, y, z, roll, pitch, yaw), SI units squared.
  std::vector<double> pose_covariance_diagonal = {0.01, 0.01, 1e6, 1e6, 1e6, 0.0025};
  std::vector<double> twist_covariance_diagonal = {0.01, 0.01, 1e6, 1e6, 1e6, 0.0025};
  bool publish_tf = true;
};

NodeConfig Load(const ConfigTree& tree) {
  NodeConfig c;
  const ConfigSection s(tree, "odometry");
  s.GetEnum<std::string>("input", c.input, {{"passthrough", "passthrough"}, {"velocity", "velocity"}});
  GetTopic(s, "input_topic", c.input_topic);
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
  return c;
}

int Run(NodeConfig& config, ComponentContext& context) {
  transport::Node node(context.transport());
  context.OnStop([&node] { node.Stop(); });
  auto out = node.CreatePublisher<nav_msgs::msg::dds_::Odometry_>(config.output_topic, QosProfile::kSensor);
  auto tf = node.CreatePublisher<tf2_msgs::msg::dds_::TFMessage_>(transport::topics::kTf, QosProfile::kState);
  RateLimitedLog bad_input;
  uint64_t forwarded = 0, dropped = 0;
  double last_stamp = -1e300;
  const bool integrate = config.input == "velocity";
  grid::Pose2 integrated;  // velocity input: the pose so far, from (0, 0, 0)
  double last_v_mps = 0, last_w_radps = 0;
  node.Subscribe<nav_msgs::msg::dds_::Odometry_>(
      config.input_topic, QosProfile::kSensor, [&](const nav_msgs::msg::dds_::Odometry_& in, const auto&) {
        const std::string problem = msgs::CheckOdometry(in);
        const double stamp = msgs::ToSeconds(in.header().stamp());
        if (!problem.empty() || stamp <= last_stamp) {
          ++dropped;
          bad_input.Warn(config.input_topic,
                         ": dropped odometry: ", problem.empty() ? "stamp not after the previous one" : problem);
          return;
        }
        const double v_mps = in.twist().twist().linear().x(), w_radps = in.twist().twist().angular().z();
        if (integrate && (!std::isfinite(v_mps) || !std::isfinite(w_radps))) {
          ++dropped;
          bad_input.Warn(config.input_topic, ": dropped odometry: the twist is not finite");
          return;
        }
        nav_msgs::msg::dds_::Odometry_ msg = in;
        if (integrate) {
          if (last_stamp > -1e299)
            integrated = IntegrateVelocity(integrated, last_v_mps, last_w_radps, stamp - last_stamp);
          last_v_mps = v_mps;
          last_w_radps = w_radps;
          msg.pose().pose(msgs::ToPose(integrated));
        }
        last_stamp = stamp;
        msg.header().frame_id(config.odom_frame);
        msg.child_frame_id(config.base_frame);
        for (size_t i = 0; i < 6; ++i) {
          msg.pose().covariance()[i * 7] = config.pose_covariance_diagonal[i];
          msg.twist().covariance()[i * 7] = config.twist_covariance_diagonal[i];
        }
        if (out->Publish(msg)) ++forwarded;
        if (config.publish_tf) {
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
        }
      });
  LogInfo(integrate ? "integrating the velocities of " : "forwarding ", config.input_topic, " -> ",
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
      {"odometry", "Odometry front end: /odom_raw -> /odom with covariance, tf odom -> base_link.", "",
       ddslam::odometry::Load, ddslam::odometry::Run});
}
