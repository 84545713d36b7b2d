// Fuzz target: nav2 map files as map_server and `ddslam map info` load them. The input's first part
// is the map YAML, the second (after a "====" line) the PGM image it names. A load must either give
// a map whose data matches its width x height or throw MapIoError naming the file.
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "grid/map_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ddslam;
  const auto parts = fuzz::SplitParts(data, size, 2);
  fuzz::WriteScratch("map.pgm", parts[1]);
  const std::string yaml = fuzz::WriteScratch("map.yaml", parts[0]);
  try {
    const grid::OccupancyMap map = grid::LoadMap(yaml);
    if (map.data.size() != static_cast<size_t>(map.width) * static_cast<size_t>(map.height)) std::abort();
  } catch (const grid::MapIoError& e) {
    fuzz::Rejected(e);
  }
  return 0;
}
