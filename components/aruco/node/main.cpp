// The aruco process (aruco_node.hpp).
#include "aruco_node.hpp"
#include "runtime/node_runner.hpp"

int main(int argc, char** argv) {
  return ddslam::RunNode<ddslam::aruco::ArucoNode>(argc, argv, ddslam::aruco::kProcess);
}
