// The fastslam process (fastslam_node.hpp).
#include "common/node_runner.hpp"
#include "fastslam_node.hpp"

int main(int argc, char** argv) { return ddslam::RunNode<ddslam::fastslam::FastSlamNode>(argc, argv); }
