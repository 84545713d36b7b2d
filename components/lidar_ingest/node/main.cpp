// The lidar_ingest process (lidar_ingest_node.hpp).
#include "lidar_ingest_node.hpp"
#include "runtime/node_runner.hpp"

int main(int argc, char** argv) {
  return ddslam::RunNode<ddslam::lidar_ingest::LidarIngestNode>(argc, argv, ddslam::lidar_ingest::kProcess);
}
