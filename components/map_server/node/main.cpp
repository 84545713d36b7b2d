// The map_server process (map_server_node.hpp).
#include "common/node_runner.hpp"
#include "map_server_node.hpp"

int main(int argc, char** argv) { return ddslam::RunNode<ddslam::map_server::MapServerNode>(argc, argv); }
