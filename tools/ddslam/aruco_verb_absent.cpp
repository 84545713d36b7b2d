// `ddslam aruco` in a build without the camera parts (DDSLAM_WITH_CAMERA=OFF): says so and how to
// get them.
#include <iostream>

#include "aruco_verb.hpp"
#include "runtime/component.hpp"

namespace ddslam::cli {

int ArucoMain(int /*argc*/, char** /*argv*/) {
  std::cerr << "ddslam aruco: this build has no camera parts (configured with -DDDSLAM_WITH_CAMERA=OFF, as the "
               "README's first command builds); tools/setup.sh --processes builds them\n";
  return kExitFailure;
}

}  // namespace ddslam::cli
