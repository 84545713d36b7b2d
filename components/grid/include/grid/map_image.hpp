#pragma once
// A picture of a map for people: the occupancy in grey levels (as the PGM), a trajectory drawn as a
// line and landmarks as crosses, written as PNG.
#include <cstdint>
#include <string>
#include <vector>

#include "grid/map_io.hpp"

namespace ddslam::grid {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

// An 8-bit RGB image, rows top-down.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // width * height * 3
  void Set(int x, int y, Rgb c);
};

// Free white, occupied black, unknown grey, values in between shaded; `scale` pixels per cell.
RgbImage RenderMap(const OccupancyMap& map, int scale = 1);
// Draws the world-frame polyline `points` (m) over a RenderMap image of `map`.
void DrawPath(RgbImage& image, const OccupancyMap& map, int scale, const std::vector<Point2>& points, Rgb color);
// Draws a cross of half-size `half_px` at world point `p`.
void DrawCross(RgbImage& image, const OccupancyMap& map, int scale, Point2 p, int half_px, Rgb color);

// PNG (8-bit RGB, zlib-compressed), written atomically; throws MapIoError naming the path.
void WritePng(const std::string& path, const RgbImage& image);

}  // namespace ddslam::grid
