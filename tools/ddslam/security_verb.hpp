#pragma once
// `ddslam security create-keystore DIR | create-enclave DIR NAME`: DDS Security keystores as SROS2
// lays them out (see keystore.hpp and docs/security.md).
namespace ddslam::cli {
int SecurityMain(int argc, char** argv);
}  // namespace ddslam::cli
