// The fastslam process (fastslam_node.hpp).
#include "fastslam_node.hpp"
#include "runtime/node_runner.hpp"

int main(int argc, char** argv) {
  return ddslam::RunNode<ddslam::fastslam::FastSlamNode>(argc, argv, ddslam::fastslam::kProcess);
}
