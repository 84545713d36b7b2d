// ddslam: the command-line entry point; each verb group lives in its own file.
#include <cstring>
#include <iostream>
#include <string>

#include "replay_verb.hpp"
#include "topic_verbs.hpp"

namespace {

void Usage() {
  std::cout << "usage: ddslam VERB ...\n\n"
               "  topic list                       topics and types seen through DDS discovery\n"
               "  topic echo TOPIC [--once]        print messages of a topic as YAML\n"
               "  topic hz TOPIC                   rate, jitter and size of a topic\n"
               "  replay DATASET [--rate R | --lossless]  publish a CARMEN log on /scan_raw and /odom_raw\n\n"
               "Every verb takes --config FILE, --set key=value (e.g. --set dds.vendor=fastdds) and --help.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    Usage();
    return argc < 2 ? 2 : 0;
  }
  const std::string verb = argv[1];
  if (verb == "topic") return ddslam::cli::TopicMain(argc - 1, argv + 1);
  if (verb == "replay") return ddslam::cli::ReplayMain(argc - 1, argv + 1);
  std::cerr << "ddslam: unknown verb '" << verb << "' (see ddslam --help)\n";
  return 2;
}
