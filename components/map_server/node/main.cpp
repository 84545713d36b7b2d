// The map_server process (map_server_node.hpp).
#include "map_server_node.hpp"
#include "runtime/node_runner.hpp"

int main(int argc, char** argv) {
  return ddslam::RunNode<ddslam::map_server::MapServerNode>(argc, argv, ddslam::map_server::kProcess);
}
