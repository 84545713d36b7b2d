#pragma once
// `ddslam replay DATASET`: a dataset published as a robot's drivers would.
namespace ddslam::cli {
int ReplayMain(int argc, char** argv);
}  // namespace ddslam::cli
