// The map_merge process (map_merge_node.hpp).
#include "map_merge_node.hpp"
#include "runtime/node_runner.hpp"

int main(int argc, char** argv) {
  return ddslam::RunNode<ddslam::map_merge::MapMergeNode>(argc, argv, ddslam::map_merge::kProcess);
}
