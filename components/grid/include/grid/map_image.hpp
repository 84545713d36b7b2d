#pragma once
// A picture of a map for people: the occupancy in grey levels (as the PGM), cropped to what is known,
// a trajectory drawn as a line with its start and end marked, landmarks as crosses, a scale bar;
// written as PNG.
#include <cstdint>
#include <string>
#include <vector>

#include "grid/map_io.hpp"
#include "grid/occupancy_grid.hpp"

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

// Where a world point falls on the map, in cells from the origin (fractional, unclamped; x_m and
// y_m hold cell units here), and the pixel of a RenderMap image at `scale` (rows top-down).
Point2 GridCoordinates(const OccupancyMap& map, Point2 p);
Cell PixelOf(const OccupancyMap& map, int scale, Point2 p);

// Free white, occupied black, unknown grey, values in between shaded; `scale` pixels per cell.
RgbImage RenderMap(const OccupancyMap& map, int scale = 1);
// Draws the world-frame polyline `points` (m) over a RenderMap image of `map`.
void DrawPath(RgbImage& image, const OccupancyMap& map, int scale, const std::vector<Point2>& points, Rgb color);
// Draws a cross of half-size `half_px` at world point `p`.
void DrawCross(RgbImage& image, const OccupancyMap& map, int scale, Point2 p, int half_px, Rgb color);

// What a picture of a map shows over its cells (world frame, m).
struct PictureOverlays {
  std::vector<Point2> trajectory;  // a red line, a green square at its start and a red one at its end
  std::vector<Point2> landmarks;   // blue crosses
};

// How a picture of a map is drawn.
struct PictureOptions {
  // Pixels per cell; 0: the smallest whole scale that makes the picture's long side at least
  // min_long_side_px (nearest neighbour: cells stay crisp), within pixel_budget pixels (PictureScale).
  int scale = 0;
  int min_long_side_px = 800;
  int64_t pixel_budget = 16'000'000;
  double margin_m = 1.0;  // around what is known and drawn
  bool crop = true;       // false: the whole grid
  bool scale_bar = true;  // a labelled bar of a round length (1, 2, 5 x 10^k m) in the lower left
};

// The picture people look at: the known cells (not -1), the trajectory and the landmarks, cropped
// to them plus the margin (the whole grid when nothing is known), with the overlays and a scale bar.
RgbImage RenderMapPicture(const OccupancyMap& map, const PictureOverlays& overlays, const PictureOptions& options = {});

// The scale `options` gives a picture of width x height cells (options.scale when it is set).
int PictureScale(int width_cells, int height_cells, const PictureOptions& options);

// The part of `map` from cell (x0, y0) spanning width x height cells, with its origin moved to match.
OccupancyMap CropMap(const OccupancyMap& map, int x0, int y0, int width, int height);

// PNG (8-bit RGB, zlib-compressed), written atomically; throws MapIoError naming the path.
void WritePng(const std::string& path, const RgbImage& image);

}  // namespace ddslam::grid
