// The camera process (camera_node.hpp).
#include "camera_node.hpp"
#include "runtime/node_runner.hpp"

int main(int argc, char** argv) {
  return ddslam::RunNode<ddslam::camera::CameraNode>(argc, argv, ddslam::camera::kProcess);
}
