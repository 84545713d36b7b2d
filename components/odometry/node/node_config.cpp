// The odometry process's keys: the input, topics, frames, covariances and the wheels.
#include "node_config.hpp"

#include "common/key_loader.hpp"
#include "runtime/component.hpp"

namespace ddslam::odometry {

const ProcessInfo<NodeConfig> kProcess{
    "odometry",
    "Odometry front end: /odom_raw (pose or velocities) or /joint_states (wheel encoders), with /imu's "
    "gyro for heading when imu.use is set -> /odom with covariance, tf odom -> base_link.",
    &LoadNodeConfig, &NodeKeys};

namespace {

using keys::Range;

const keys::KeySet<DiffDriveConfig>& WheelKeys() {
  using W = DiffDriveConfig;
  static const auto keys =
      keys::KeySet<W>()
          .Number("ticks_per_turn", &W::ticks_per_turn, Range::AtLeast(1e-9), "", "Encoder counts per wheel turn.")
          .Number("wheel_radius_m", &W::wheel_radius_m, Range::AtLeast(1e-6), "m", "The wheels' radius.")
          .Number("axle_length_m", &W::axle_length_m, Range::AtLeast(1e-6), "m", "The distance between the wheels.")
          .Number("counter_bits", &W::counter_bits, Range::Closed(8, 64), "", "The counters wrap at 2^bits.");
  return keys;
}

}  // namespace

const keys::KeySet<NodeConfig>& NodeKeys() {
  using N = NodeConfig;
  static const auto keys =
      keys::KeySet<N>()
          .Choice("input", &N::input,
                  {{"auto", std::nullopt},
                   {"passthrough", OdometryInput::kPassthrough},
                   {"velocity", OdometryInput::kVelocity},
                   {"wheel_ticks", OdometryInput::kWheelTicks}},
                  "auto: the first input to arrive decides; passthrough: the pose; velocity: the twist integrated; "
                  "wheel_ticks: /joint_states.")
          .Text("input_topic", &N::input_topic, "The nav_msgs/Odometry input (passthrough, velocity).", TopicKind())
          .Text("joint_states_topic", &N::joint_states_topic, "The sensor_msgs/JointState input (wheel_ticks).",
                TopicKind())
          .Text("output_topic", &N::output_topic, "The nav_msgs/Odometry published.", TopicKind())
          .Text("odom_frame", &N::odom_frame, "The odometry's frame.", FrameKind())
          .Text("base_frame", &N::base_frame, "The robot's frame.", FrameKind())
          .Numbers("pose_covariance_diagonal", &N::pose_covariance_diagonal, 6, Range::AtLeast(0.0), "",
                   "Variances of x, y, z, roll, pitch, yaw in the published pose (m^2, rad^2).")
          .Numbers("twist_covariance_diagonal", &N::twist_covariance_diagonal, 6, Range::AtLeast(0.0), "",
                   "Variances of the published twist, likewise.")
          .Flag("publish_tf", &N::publish_tf, "Publish odom -> base_frame on /tf.")
          .Text("wheels.left_joint", &N::left_joint, "wheel_ticks: the left wheel's joint name.")
          .Text("wheels.right_joint", &N::right_joint, "wheel_ticks: the right wheel's joint name.")
          .Choice("wheels.position_unit", &N::positions_in_ticks, {{"ticks", true}, {"rad", false}},
                  "ticks: raw encoder counts (whole numbers); rad: wheel angles.")
          .Section("wheels", &N::wheels, WheelKeys())
          .Choice("imu.use", &N::imu_use,
                  {{"off", ImuUse::kOff}, {"rate", ImuUse::kRate}, {"orientation", ImuUse::kOrientation}},
                  "off: the wheels alone; rate: heading from the gyro's angular_velocity.z (bias learned while "
                  "still), distance from the wheels; orientation: heading from the IMU's own orientation.")
          .Text("imu.topic", &N::imu_topic, "The sensor_msgs/Imu input (imu.use rate or orientation).", TopicKind())
          .Number("imu.max_wait_s", &N::imu_max_wait_s, Range::Closed(0, 10), "s",
                  "An odometry sample waits at most this long (wall clock) for the IMU to reach its stamp.")
          .Section("imu", &N::gyro, GyroKeys())
          .Require("wheels.right_joint", "expected two different joint names",
                   [](const N& c) { return !c.left_joint.empty() && c.left_joint != c.right_joint; });
  return keys;
}

NodeConfig LoadNodeConfig(const ConfigTree& tree) { return LoadKeys(NodeKeys(), tree, "odometry"); }

}  // namespace ddslam::odometry
