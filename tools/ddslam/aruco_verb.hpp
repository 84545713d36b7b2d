#pragma once
// `ddslam aruco detect IMAGE`: the ArUco markers of one image (ids; range and bearing when calibrated).
namespace ddslam::cli {
int ArucoMain(int argc, char** argv);
}  // namespace ddslam::cli
