#pragma once
// The fastslam process: /odom + /landmarks (and /scan with the grid) in, merged by stamp; /pose
// (weighted mean with covariance), tf map -> odom, /trajectory, /landmark_map (latched) with rviz2
// markers, /particles, /map (latched, the best particle's grid) and /slam/status out. Thin glue:
// checks every message, converts it, hands it to the core.
#include <memory>

#include "node_config.hpp"
#include "transport/node.hpp"

namespace ddslam::fastslam {

// The filter, the merge of its inputs and the publications (the DDS glue lives in Impl).
class FastSlamNode {
 public:
  FastSlamNode(const NodeConfig& config, transport::Node& node);
  ~FastSlamNode();
  // End of the data: what the merge still holds is processed, the final results go out.
  void Finish();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ddslam::fastslam
