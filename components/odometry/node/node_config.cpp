// The one place the odometry parameters are read from configuration.
#include "node_config.hpp"

#include "common/component.hpp"

namespace ddslam::odometry {

NodeConfig LoadNodeConfig(const ConfigTree& tree) {
  NodeConfig c;
  const ConfigSection s(tree, "odometry");
  s.GetEnum<std::optional<OdometryInput>>("input", c.input,
                                          {{"auto", std::nullopt},
                                           {"passthrough", OdometryInput::kPassthrough},
                                           {"velocity", OdometryInput::kVelocity},
                                           {"wheel_ticks", OdometryInput::kWheelTicks}});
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
      if (!(v >= 0)) s.Fail(key, "variances must be >= 0");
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

}  // namespace ddslam::odometry
