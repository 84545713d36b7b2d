// The tinyslam process (tinyslam_node.hpp).
#include "runtime/node_runner.hpp"
#include "tinyslam_node.hpp"

int main(int argc, char** argv) {
  return ddslam::RunNode<ddslam::tinyslam::TinySlamNode>(argc, argv, ddslam::tinyslam::kProcess);
}
