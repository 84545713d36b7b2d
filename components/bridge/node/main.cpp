// The bridge process (bridge_node.hpp).
#include "bridge_node.hpp"
#include "common/node_runner.hpp"

int main(int argc, char** argv) { return ddslam::RunNode<ddslam::bridge::BridgeNode>(argc, argv); }
