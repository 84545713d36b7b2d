// The odometry process (odometry_node.hpp).
#include "common/node_runner.hpp"
#include "odometry_node.hpp"

int main(int argc, char** argv) { return ddslam::RunNode<ddslam::odometry::OdometryNode>(argc, argv); }
