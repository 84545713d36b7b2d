// ddslam: the command-line entry point; each verb group lives in its own file.
#include <cstring>
#include <iostream>
#include <string>

#include "aruco_verb.hpp"
#include "common/component.hpp"
#include "eval_verbs.hpp"
#include "launch_verb.hpp"
#include "map_verbs.hpp"
#include "record_verb.hpp"
#include "replay_verb.hpp"
#include "run_verb.hpp"
#include "security_verb.hpp"
#include "topic_verbs.hpp"

namespace {

void Usage() {
  std::cout
      << "usage: ddslam VERB ...\n\n"
         "  topic list                       topics and types seen through DDS discovery\n"
         "  topic echo TOPIC [--once]        print messages of a topic as YAML\n"
         "  topic hz TOPIC                   rate, jitter and size of a topic\n"
         "  replay DATASET [--rate R | --lossless]  publish a dataset (log, world, images, rosbag2) as drivers would\n"
         "  run DATASET [--backend B] [--out DIR]  the main job: replay, SLAM, map, report\n"
         "  record OUT.mcap [TOPIC...] [--all]  record topics into an MCAP file (Foxglove, ros2 bag)\n"
         "  launch GRAPH.yaml [--set k=v]    start a process graph (bringup/*.yaml)\n"
         "  map save|info|png ...            save the served map, describe or draw a map file\n"
         "  eval ate|rpe|relations|landmarks ...  accuracy against a reference\n"
         "  aruco detect IMAGE [--calibration FILE]  the ArUco markers of one image\n"
         "  security create-keystore|create-enclave ...  DDS Security keystores (SROS2's layout)\n\n"
         "Every verb takes --config FILE, --set key=value (e.g. --set dds.vendor=fastdds) and --help.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    Usage();
    return argc < 2 ? ddslam::kExitConfig : ddslam::kExitOk;
  }
  const std::string verb = argv[1];
  if (verb == "topic") return ddslam::cli::TopicMain(argc - 1, argv + 1);
  if (verb == "replay") return ddslam::cli::ReplayMain(argc - 1, argv + 1);
  if (verb == "run") return ddslam::cli::RunMain(argc - 1, argv + 1);
  if (verb == "record") return ddslam::cli::RecordMain(argc - 1, argv + 1);
  if (verb == "launch") return ddslam::cli::LaunchMain(argc - 1, argv + 1);
  if (verb == "map") return ddslam::cli::MapMain(argc - 1, argv + 1);
  if (verb == "eval") return ddslam::cli::EvalMain(argc - 1, argv + 1);
  if (verb == "aruco") return ddslam::cli::ArucoMain(argc - 1, argv + 1);
  if (verb == "security") return ddslam::cli::SecurityMain(argc - 1, argv + 1);
  std::cerr << "ddslam: unknown verb '" << verb << "' (see ddslam --help)\n";
  return ddslam::kExitConfig;
}
