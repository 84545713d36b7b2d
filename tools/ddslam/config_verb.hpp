#pragma once
// `ddslam config list [SECTION] | explain KEY | markdown [--check FILE | --write FILE]`: every
// process's configuration keys from their declarations (keys/key_set.hpp), the same that load,
// check and document them (docs/configuration.md's key tables are `ddslam config markdown`).
namespace ddslam::cli {

int ConfigMain(int argc, char** argv);

}  // namespace ddslam::cli
