#pragma once
// The map_server process's keys with their defaults, under a name of its own so that one program (the
// CLI's `ddslam config`) can list every process's.
#include "keys/key_set.hpp"

namespace ddslam::map_server {

keys::ComponentKeys DeclaredKeys();

}  // namespace ddslam::map_server
