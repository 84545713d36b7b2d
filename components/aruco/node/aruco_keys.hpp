#pragma once
// The aruco process's keys with their defaults, under a name of its own so that one program (the
// CLI's `ddslam config`) can list every process's.
#include "keys/key_set.hpp"

namespace ddslam::aruco {

keys::ComponentKeys DeclaredKeys();

}  // namespace ddslam::aruco
