#pragma once
// The FastSLAM parameters' declarations (ranges, units, docs; the defaults are the structs'): what the
// process reads from its `fastslam:` section and what FastSlamConfig::Validate checks.
#include "fastslam/config.hpp"
#include "keys/key_set.hpp"

namespace ddslam::fastslam {

const keys::KeySet<GridConfig>& GridKeys();
const keys::KeySet<ExistenceConfig>& ExistenceKeys();
// particles, alphas, Q, ... at the section's top level and grid.*.
const keys::KeySet<FastSlamConfig>& FastSlamKeys();

}  // namespace ddslam::fastslam
