// The map picture people look at: crop, overlays, start/end marks and a scale bar (see map_image.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "grid/map_image.hpp"
#include "grid/pixel_font.hpp"
#include "grid/series_plot.hpp"

namespace ddslam::grid {
namespace {

void FillSquare(RgbImage& image, Cell centre, int half, Rgb color) {
  for (int y = centre.y - half; y <= centre.y + half; ++y) {
    for (int x = centre.x - half; x <= centre.x + half; ++x) image.Set(x, y, color);
  }
}

// A bar of a round length near a fifth of the picture's width, with its label, on a white plate.
void DrawScaleBar(RgbImage& image, double metres_per_pixel) {
  const double length_m = RoundStep(std::max(image.width / 5.0, 8.0) * metres_per_pixel);
  const int bar_px = static_cast<int>(std::lround(length_m / metres_per_pixel));
  char label[32];
  std::snprintf(label, sizeof label, length_m < 1 ? "%.1fm" : "%.0fm", length_m);
  const int font = image.width >= 400 ? 2 : 1;
  const int text_px = static_cast<int>(std::string(label).size()) * 4 * font;
  const int left = 4, bottom = image.height - 4;
  const int plate_w = std::max(bar_px, text_px) + 6, plate_h = 5 * font + 12;
  for (int y = bottom - plate_h; y <= bottom; ++y) {
    for (int x = left; x <= left + plate_w; ++x) image.Set(x, y, {255, 255, 255});
  }
  const Rgb black{0, 0, 0};
  for (int x = left + 3; x <= left + 3 + bar_px; ++x) {
    image.Set(x, bottom - 3, black);
    image.Set(x, bottom - 4, black);
  }
  for (int y = bottom - 7; y <= bottom - 3; ++y) {
    image.Set(left + 3, y, black);
    image.Set(left + 3 + bar_px, y, black);
  }
  DrawText(image, left + 3, bottom - plate_h + 2, label, font, black);
}

}  // namespace

OccupancyMap CropMap(const OccupancyMap& map, int x0, int y0, int width, int height) {
  OccupancyMap out;
  out.resolution_m = map.resolution_m;
  out.width = width;
  out.height = height;
  const double c = std::cos(map.origin.yaw_rad), s = std::sin(map.origin.yaw_rad);
  const double ox = x0 * map.resolution_m, oy = y0 * map.resolution_m;
  out.origin = {map.origin.x_m + c * ox - s * oy, map.origin.y_m + s * ox + c * oy, map.origin.yaw_rad};
  out.data.assign(static_cast<size_t>(width) * static_cast<size_t>(height), -1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int sx = x0 + x, sy = y0 + y;
      if (sx < 0 || sy < 0 || sx >= map.width || sy >= map.height) continue;
      out.data[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)] =
          map.data[static_cast<size_t>(sy) * static_cast<size_t>(map.width) + static_cast<size_t>(sx)];
    }
  }
  return out;
}

int PictureScale(int width_cells, int height_cells, const PictureOptions& options) {
  if (options.scale > 0) return options.scale;
  const int64_t long_side = std::max(1, std::max(width_cells, height_cells));
  const int64_t cells = std::max<int64_t>(1, static_cast<int64_t>(width_cells) * height_cells);
  int scale = 1;
  while (long_side * scale < options.min_long_side_px && cells * (scale + 1) * (scale + 1) <= options.pixel_budget)
    ++scale;
  return scale;
}

RgbImage RenderMapPicture(const OccupancyMap& map, const PictureOverlays& overlays, const PictureOptions& options) {
  OccupancyMap shown = map;
  PictureOptions o = options;
  if (o.crop) {
    double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
    const auto extend = [&](double x, double y) {
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x + 1), y1 = std::max(y1, y + 1);
    };
    for (int y = 0; y < map.height; ++y) {
      for (int x = 0; x < map.width; ++x) {
        if (map.data[static_cast<size_t>(y) * static_cast<size_t>(map.width) + static_cast<size_t>(x)] >= 0) {
          extend(x, y);
        }
      }
    }
    for (const auto* points : {&overlays.trajectory, &overlays.landmarks}) {
      for (const Point2& p : *points) {
        const Point2 g = GridCoordinates(map, p);
        extend(std::floor(g.x_m), std::floor(g.y_m));
      }
    }
    if (x0 <= x1) {
      const double margin = std::ceil(o.margin_m / map.resolution_m);
      const int cx0 = static_cast<int>(std::max(x0 - margin, -1e6)),
                cy0 = static_cast<int>(std::max(y0 - margin, -1e6));
      const int cx1 = static_cast<int>(std::min(x1 + margin, 1e6)), cy1 = static_cast<int>(std::min(y1 + margin, 1e6));
      shown = CropMap(map, cx0, cy0, cx1 - cx0, cy1 - cy0);
    }
  }
  o.scale = PictureScale(shown.width, shown.height, o);
  RgbImage image = RenderMap(shown, o.scale);
  DrawPath(image, shown, o.scale, overlays.trajectory, {220, 30, 30});
  for (const Point2& p : overlays.landmarks) DrawCross(image, shown, o.scale, p, 3 * o.scale + 1, {30, 90, 220});
  if (!overlays.trajectory.empty()) {
    const int half = std::max(2, o.scale + 1);
    FillSquare(image, PixelOf(shown, o.scale, overlays.trajectory.back()), half, {200, 0, 0});
    FillSquare(image, PixelOf(shown, o.scale, overlays.trajectory.front()), half, {0, 170, 0});
  }
  if (o.scale_bar) DrawScaleBar(image, shown.resolution_m / o.scale);
  return image;
}

}  // namespace ddslam::grid
