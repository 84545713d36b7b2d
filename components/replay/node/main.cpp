// The replay process: `replay --set replay.dataset=PATH [--set replay.rate=lossless ...]`.
#include "replay/replay.hpp"

int main(int argc, char** argv) {
  return ddslam::replay::ReplayProcessMain(
      argc, argv, "replay",
      "Publishes a dataset as a robot's drivers would (/scan_raw, /odom_raw, /joint_states, /landmarks, camera "
      "topics) with its original stamps; the replay.* keys say which dataset and how (ddslam config list replay).");
}
