#pragma once
// The map_merge process's Config and its declared keys (NodeKeys) under a name of its own, for a
// program that lists several processes' keys (`ddslam config`).
#include "node_config.hpp"  // this directory's
