// The odometry process (odometry_node.hpp).
#include "odometry_node.hpp"
#include "runtime/node_runner.hpp"

int main(int argc, char** argv) {
  return ddslam::RunNode<ddslam::odometry::OdometryNode>(argc, argv, ddslam::odometry::kProcess);
}
