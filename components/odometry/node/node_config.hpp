#pragma once
// Everything the odometry process reads from configuration (node_config.cpp declares every key).
#include <optional>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "common/topics.hpp"
#include "keys/key_set.hpp"
#include "odometry/heading_fusion.hpp"
#include "odometry/odometry_estimator.hpp"

namespace ddslam::odometry {

// What the process takes of an IMU (`imu.use`).
enum class ImuUse {
  kOff,          // the wheels alone
  kRate,         // the gyro's angular_velocity.z, integrated, its bias learned while still
  kOrientation,  // the IMU's own orientation (its filter's yaw)
};

struct NodeConfig {
  // nullopt (`input: auto`): the first input that arrives decides — /joint_states means wheel
  // ticks; an /odom_raw whose pose covariance[0] is -1 (pose not provided) means velocity; any other
  // /odom_raw means passthrough.
  std::optional<OdometryInput> input;
  std::string input_topic = std::string(topics::kOdomRaw);
  std::string joint_states_topic = std::string(topics::kJointStates);
  std::string output_topic = std::string(topics::kOdom);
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
  // The IMU: heading from the gyro, distance from the wheels (odometry/heading_fusion.hpp).
  ImuUse imu_use = ImuUse::kOff;
  std::string imu_topic = std::string(topics::kImu);
  double imu_max_wait_s = 0.25;
  GyroConfig gyro;
};

// The process's keys under `odometry:`, declared once (docs/configuration.md lists them).
const keys::KeySet<NodeConfig>& NodeKeys();
// Reads the `odometry` section; throws ConfigError naming the key.
NodeConfig LoadNodeConfig(const ConfigTree& tree);
// The process: its executable name (the log tag), its --help line and LoadNodeConfig.
extern const ProcessInfo<NodeConfig> kProcess;

}  // namespace ddslam::odometry
