#pragma once
// `ddslam run`'s job: the dataset losslessly through the real replay graph (bringup/replay.yaml) on
// a domain of its own, progress while it runs, the graph drained in order (front ends, then the
// backend once it has everything), the map saved, and the results scored and written (run_report.hpp).
// Exit codes: 0 done, 1 a process or the save failed, 2 a bad graph or configuration, 3 an
// unreadable dataset (thrown as datasets::DatasetError, launcher::GraphError: the caller maps them).
#include "run/run_options.hpp"

namespace ddslam::run {

int Run(const RunOptions& o);

}  // namespace ddslam::run
