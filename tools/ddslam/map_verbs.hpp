#pragma once
// `ddslam map save|info|png`: ask the map server to save, describe a map file, draw one as PNG.
namespace ddslam::cli {
int MapMain(int argc, char** argv);
}  // namespace ddslam::cli
