#pragma once
// Every process's declared configuration keys in one list: the `dds` section (every process), then
// each component's section, in the order docs/configuration.md lists them.
#include <vector>

#include "keys/key_set.hpp"

namespace ddslam::cli {

std::vector<keys::ComponentKeys> AllDeclaredKeys();

}  // namespace ddslam::cli
