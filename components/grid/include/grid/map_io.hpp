#pragma once
// nav2-compatible map files: a YAML description (image, mode, resolution, origin, negate,
// occupied_thresh, free_thresh) next to a PGM image whose first row is the grid's top row.
// Free functions over plain structs, as nav2_map_server's map_io; every failure is a MapIoError
// whose message names the file and, where there is one, the key.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "grid/geometry.hpp"

namespace ddslam::grid {

// A map as nav_msgs/OccupancyGrid holds it: row-major from the bottom-left cell, -1 unknown, 0..100.
struct OccupancyMap {
  double resolution_m = 0.05;
  int width = 0;
  int height = 0;
  Pose2 origin;  // world pose of the bottom-left corner of cell (0, 0)
  std::vector<int8_t> data;
};

// How image pixels map to occupancy values (nav2's MapMode).
enum class MapMode {
  kTrinary,  // free / occupied / unknown by the thresholds
  kScale,    // free and occupied by the thresholds, values in between scaled to 1..99
  kRaw,      // the pixel value is the cell value (255 = unknown)
};

// The YAML side of a map file.
struct MapMetadata {
  std::string image_path;  // resolved against the YAML file's directory
  MapMode mode = MapMode::kTrinary;
  double resolution_m = 0.05;
  Pose2 origin;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.25;
};

struct MapIoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Where SaveMap wrote.
struct SavedMapFiles {
  std::string yaml_path;
  std::string image_path;
};

MapMode ParseMapMode(const std::string& name);  // "trinary" | "scale" | "raw"; throws MapIoError
std::string MapModeName(MapMode mode);

// Reads and checks the YAML (unknown keys rejected, thresholds 0 <= free < occupied <= 1).
MapMetadata LoadMapMetadata(const std::string& yaml_path);
// Reads the YAML and its PGM (P5 or P2, maxval <= 255) into a map.
OccupancyMap LoadMap(const std::string& yaml_path);

// Writes PREFIX.pgm and PREFIX.yaml atomically: each goes to a temporary file in the same directory,
// is fsynced and renamed over the target, so a crash never leaves a torn map. The thresholds
// classify cells as map_saver does (trinary: value <= 100 free_thresh -> free 254, value >= 100
// occupied_thresh -> occupied 0, else unknown 205). The YAML gets the thresholds that decode the
// written pixels back to exactly those cells: trinary 0.65 / 0.196 (an unknown pixel has occupancy
// 1 - 205/255 = 0.196, which a free_thresh of 0.25 would read as free), scale 1 / 0, raw unused.
SavedMapFiles SaveMap(const OccupancyMap& map, const std::string& path_prefix, MapMode mode = MapMode::kTrinary,
                      double occupied_thresh = 0.65, double free_thresh = 0.25);

// Writes `bytes` to `path` through a temporary file in the same directory: write, fsync, rename.
void WriteFileAtomically(const std::string& path, const std::string& bytes);

// The pixel SaveMap writes for a cell value, and the cell value LoadMap reads from a pixel
// (nav2 semantics; exposed for tests and the PNG renderer).
uint8_t PixelForCell(int8_t value, MapMode mode, double occupied_thresh, double free_thresh);
int8_t CellForPixel(uint8_t pixel, const MapMetadata& metadata);

}  // namespace ddslam::grid
