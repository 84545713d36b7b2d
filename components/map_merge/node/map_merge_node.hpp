#pragma once
// The map_merge process: every robot's latched landmark map in (each robot in its namespace), the
// merged map out latched, with map -> robotN/map on /tf for each robot aligned onto it; a robot
// sharing too little stays apart (logged when that changes). At exit the merged map and the
// alignments go to save_dir.
#include <memory>
#include <string>
#include <vector>

#include "common/log.hpp"
#include "ddslam_msgs.h"
#include "map_merge/landmark_merge.hpp"
#include "node_config.hpp"
#include "tf2_msgs.h"
#include "transport/node.hpp"

namespace ddslam::map_merge {

class MapMergeNode {
 public:
  MapMergeNode(const NodeConfig& config, transport::Node& node);
  void Finish();

 private:
  void OnRobotMap(size_t robot, const ddslam_msgs::msg::dds_::LandmarkMap_& msg);
  void Publish();
  void SayWhatChanged();
  void Save() const;

  const NodeConfig& config_;
  std::vector<RobotLandmarkMap> maps_;  // one per robot, in config order
  std::vector<std::string> robot_frames_;
  MergedLandmarkMap merged_;
  std::vector<bool> said_aligned_;
  double stamp_s_ = 0;
  size_t maps_received_ = 0;
  RateLimitedLog bad_input_;
  std::unique_ptr<transport::Publisher<ddslam_msgs::msg::dds_::LandmarkMap_>> map_pub_;
  std::unique_ptr<transport::Publisher<tf2_msgs::msg::dds_::TFMessage_>> tf_pub_;
};

}  // namespace ddslam::map_merge
