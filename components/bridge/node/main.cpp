// The bridge process (bridge_node.hpp).
#include "bridge_node.hpp"
#include "runtime/node_runner.hpp"

int main(int argc, char** argv) {
  return ddslam::RunNode<ddslam::bridge::BridgeNode>(argc, argv, ddslam::bridge::kProcess);
}
