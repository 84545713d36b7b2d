// The replay process: `replay --set replay.dataset=PATH [--set replay.rate=lossless ...]`.
#include "replay/replay.hpp"

int main(int argc, char** argv) { return ddslam::replay::ReplayProcessMain(argc, argv, "replay"); }
