#pragma once
// The replay graph's settings for one run: lossless end to end on a domain of its own, the backend's
// inputs waited for, and what the dataset needs of the backend (a grid, no speed check).
#include <string>
#include <vector>

#include "run/dataset_summary.hpp"
#include "run/run_options.hpp"

namespace ddslam::run {

// The domain: --set dds.domain_id, else DDSLAM_DOMAIN_ID (`domain_env`, may be null), else one
// from the process id (101..220), so that runs side by side do not hear each other.
int ChooseDomain(const RunOptions& o, const char* domain_env, int pid);

// The value the last `key=value` of `sets` gives `key` (spaces and quotes around either trimmed), or "".
std::string SetValue(const std::vector<std::string>& sets, const std::string& key);

// The `--set`s for bringup/replay.yaml, the user's own last (they win).
std::vector<std::string> GraphOverrides(const RunOptions& o, const DatasetSummary& dataset, int domain);

}  // namespace ddslam::run
