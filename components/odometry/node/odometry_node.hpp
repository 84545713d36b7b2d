#pragma once
// The odometry process: a robot base driver's (or the replay's) raw odometry in; /odom out with the
// configured covariance, and tf odom -> base_link. Inputs (odometry.input):
//   passthrough  the upstream Odometry's pose (/odom_raw), checked;
//   velocity     the upstream Odometry's twist (linear.x, angular.z) integrated exactly over each
//                interval: a message's velocities hold until the next;
//   wheel_ticks  sensor_msgs/JointState (/joint_states) with the two wheel joints' positions as raw
//                encoder counts (counter wrap-around handled) or as angles in rad: differential drive;
//   auto         the first of these that arrives (see NodeConfig::input).
// With imu.use (rate | orientation) the heading comes from sensor_msgs/Imu on /imu, the distance from
// the input above (odometry/heading_fusion.hpp): each estimate waits for the IMU to reach its stamp.
// Its counts go on /odometry/status after each dropped input and when it stops.
#include <deque>
#include <memory>
#include <optional>

#include "common/log.hpp"
#include "ddslam_msgs.h"
#include "nav_msgs.h"
#include "node_config.hpp"
#include "sensor_msgs.h"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam::odometry {

// Checks each input message, feeds the estimator, publishes its estimates.
class OdometryNode {
 public:
  OdometryNode(const NodeConfig& config, transport::Node& node);
  void Finish();

 private:
  void OnOdometry(const nav_msgs::msg::dds_::Odometry_& in);
  void OnJointStates(const sensor_msgs::msg::dds_::JointState_& in);
  void OnImu(const sensor_msgs::msg::dds_::Imu_& in);
  // The estimate out now, or into the heading fusion to wait for the IMU (with its upstream message).
  void Process(const OdometryEstimate& estimate, const nav_msgs::msg::dds_::Odometry_* upstream);
  void EmitFused(const std::vector<OdometryEstimate>& fused);
  // The estimator for `input`, created on first use; false (and the sample dropped) when another
  // input already decided the mode.
  bool Use(OdometryInput input, const std::string& topic);
  void Emit(const OdometryEstimate& estimate, const nav_msgs::msg::dds_::Odometry_* upstream);
  void Drop(const std::string& topic, const std::string& problem);

  const NodeConfig& config_;
  std::unique_ptr<transport::Publisher<nav_msgs::msg::dds_::Odometry_>> out_;
  std::unique_ptr<transport::Publisher<tf2_msgs::msg::dds_::TFMessage_>> tf_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::FrontEndStatus_>> status_;
  std::optional<OdometryEstimator> estimator_;
  std::optional<HeadingFusion> fusion_;
  std::deque<std::optional<nav_msgs::msg::dds_::Odometry_>> waiting_upstream_;  // one per estimate in fusion_
  bool warned_no_imu_ = false;
  RateLimitedLog bad_input_;
  uint64_t forwarded_ = 0, dropped_ = 0;
};

}  // namespace ddslam::odometry
