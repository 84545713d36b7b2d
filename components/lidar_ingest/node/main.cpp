// The lidar_ingest process (lidar_ingest_node.hpp).
#include "common/node_runner.hpp"
#include "lidar_ingest_node.hpp"

int main(int argc, char** argv) { return ddslam::RunNode<ddslam::lidar_ingest::LidarIngestNode>(argc, argv); }
