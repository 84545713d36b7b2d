// ddslam_stock_reader VENDOR DOMAIN COUNT TIMEOUT_S [TOPIC]: receives COUNT samples of TOPIC (a ROS
// name, default /pose) with the vendor's stock configuration (see stock_reader.hpp); prints
// "received N", then "frame F" for each frame_id heard, and exits 0 when all arrived.
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "stock_reader.hpp"

int main(int argc, char** argv) {
  if (argc != 5 && argc != 6) {
    std::fprintf(stderr, "usage: ddslam_stock_reader cyclonedds|fastdds DOMAIN COUNT TIMEOUT_S [TOPIC]\n");
    return 2;
  }
  // Stock means stock: no configuration file a parent process may have exported.
  for (const char* v : {"CYCLONEDDS_URI", "FASTRTPS_DEFAULT_PROFILES_FILE", "FASTDDS_DEFAULT_PROFILES_FILE",
                        "ROS_LOCALHOST_ONLY", "ROS_AUTOMATIC_DISCOVERY_RANGE"}) {
    unsetenv(v);
  }
  const std::string vendor = argv[1];
  const auto domain = static_cast<uint32_t>(std::stoul(argv[2]));
  const int count = std::stoi(argv[3]);
  const double timeout_s = std::stod(argv[4]);
  const std::string dds_topic = "rt" + std::string(argc == 6 ? argv[5] : "/pose");
  std::set<std::string> frames;
  int received = 0;
  if (vendor == "cyclonedds") {
    received = stock_reader::ReadPosesWithCyclone(domain, dds_topic, count, timeout_s, frames);
  } else if (vendor == "fastdds") {
    received = stock_reader::ReadPosesWithFastDds(domain, dds_topic, count, timeout_s, frames);
  } else {
    std::fprintf(stderr, "unknown vendor '%s'\n", vendor.c_str());
    return 2;
  }
  std::printf("received %d\n", received);
  for (const std::string& frame : frames) std::printf("frame %s\n", frame.c_str());
  return received >= count ? 0 : 1;
}
