#pragma once
// A dataset or bag to topics, as a robot's drivers would publish it, with its original stamps: paced
// by the stamps (`rate`) or as fast as the slowest lossless subscriber takes (`lossless`, waiting for
// every acknowledgment before it ends), in stamp order (the readers sort logs; out-of-order stamps
// are counted), the dataset's mounts latched on /tf_static, after waiting for the subscribers of the
// waited-for topics. Topics nobody waits for are sent only while someone listens.
//
// CARMEN logs: /scan_raw LaserScan and /odom_raw Odometry (pose). CoreSLAM logs: /scan_raw and
// /joint_states JointState (wheel encoder counts). MRCLAM (a directory, `robot`): /odom_raw carrying
// the wheel velocities in its twist, and /landmarks. Simulated worlds: /scan_raw, /odom_raw,
// /landmarks; with a camera also /camera/image_raw frames rendered as they are sent, /camera/camera_info
// and each frame's ground truth on /camera/ground_truth. Datasets with ground truth also send
// /ground_truth (frame `world`, best effort unless named in wait_for). rosbag2 recordings: their own
// messages' bytes. Image folders and video files: /camera/image_raw (or /compressed) and
// /camera/camera_info.
#include <string>

#include "replay/replay_config.hpp"
#include "transport/node.hpp"

namespace ddslam::replay {

// Replays config.dataset on `node`. Prints the summary ("sent /scan_raw N, ...; failed F; ...") on
// stdout and problems on stderr after `log_name: `; returns kExitOk, kExitFailure (no subscriber,
// unacknowledged samples) or kExitBadInput (an unreadable dataset).
int ReplayDataset(const ReplayConfig& config, transport::Node& node, const std::string& log_name);

// An image folder or a video (see ReplayDataset).
int ReplayImages(const ReplayConfig& config, transport::Node& node, const std::string& log_name);

// The replay process: `replay --set replay.dataset=PATH ...` in the one component skeleton, logged
// as `name`, `usage` its --help text (the `ddslam replay` verb passes its flags as the same keys and
// lists them in its own).
int ReplayProcessMain(int argc, char** argv, const std::string& name, const std::string& usage);

}  // namespace ddslam::replay
