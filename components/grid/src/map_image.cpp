// Map pictures and the PNG encoder (see map_image.hpp). PNG: signature, IHDR, one IDAT holding the
// zlib stream of filter-0 scanlines, IEND; each chunk with its CRC-32.
#include "grid/map_image.hpp"

#include <zlib.h>

#include <cmath>

#include "grid/ray_trace.hpp"

namespace ddslam::grid {
namespace {

void AppendBigEndian(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xff));
}

void AppendChunk(std::string& out, const char* type, const std::string& data) {
  AppendBigEndian(out, static_cast<uint32_t>(data.size()));
  const std::string typed = std::string(type, 4) + data;
  out += typed;
  AppendBigEndian(out, static_cast<uint32_t>(
                           crc32(0L, reinterpret_cast<const Bytef*>(typed.data()), static_cast<uInt>(typed.size()))));
}

}  // namespace

Point2 GridCoordinates(const OccupancyMap& map, Point2 p) {
  const double c = std::cos(map.origin.yaw_rad), s = std::sin(map.origin.yaw_rad);
  const double dx = p.x_m - map.origin.x_m, dy = p.y_m - map.origin.y_m;
  return {(c * dx + s * dy) / map.resolution_m, (-s * dx + c * dy) / map.resolution_m};
}

Cell PixelOf(const OccupancyMap& map, int scale, Point2 p) {
  const Point2 g = GridCoordinates(map, p);
  return {static_cast<int>(std::floor(g.x_m * scale)), static_cast<int>(std::floor((map.height - g.y_m) * scale))};
}

void RgbImage::Set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  uint8_t* p = &pixels[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

RgbImage RenderMap(const OccupancyMap& map, int scale) {
  RgbImage image;
  image.width = map.width * scale;
  image.height = map.height * scale;
  image.pixels.assign(static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 3, 0);
  for (int row = 0; row < map.height; ++row) {
    for (int col = 0; col < map.width; ++col) {
      const int8_t v = map.data[static_cast<size_t>(row) * static_cast<size_t>(map.width) + static_cast<size_t>(col)];
      const uint8_t grey = v < 0 ? 205 : static_cast<uint8_t>(std::lround(254.0 * (100 - v) / 100.0));
      for (int dy = 0; dy < scale; ++dy) {
        for (int dx = 0; dx < scale; ++dx)
          image.Set(col * scale + dx, (map.height - 1 - row) * scale + dy, {grey, grey, grey});
      }
    }
  }
  return image;
}

void DrawPath(RgbImage& image, const OccupancyMap& map, int scale, const std::vector<Point2>& points, Rgb color) {
  for (size_t i = 1; i < points.size(); ++i) {
    TraceLine(PixelOf(map, scale, points[i - 1]), PixelOf(map, scale, points[i]),
              [&](Cell c) { image.Set(c.x, c.y, color); });
  }
}

void DrawCross(RgbImage& image, const OccupancyMap& map, int scale, Point2 p, int half_px, Rgb color) {
  const Cell c = PixelOf(map, scale, p);
  for (int d = -half_px; d <= half_px; ++d) {
    image.Set(c.x + d, c.y + d, color);
    image.Set(c.x + d, c.y - d, color);
  }
}

void WritePng(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0) throw MapIoError(path + ": cannot write an empty image");
  std::string raw;
  const size_t row_bytes = static_cast<size_t>(image.width) * 3;
  raw.reserve((row_bytes + 1) * static_cast<size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    raw.push_back('\0');  // filter type 0 (none)
    raw.append(reinterpret_cast<const char*>(&image.pixels[static_cast<size_t>(y) * row_bytes]), row_bytes);
  }
  uLongf compressed_size = compressBound(static_cast<uLong>(raw.size()));
  std::string compressed(compressed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(compressed.data()), &compressed_size,
                reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()), 6) != Z_OK) {
    throw MapIoError(path + ": PNG compression failed");
  }
  compressed.resize(compressed_size);
  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string header;
  AppendBigEndian(header, static_cast<uint32_t>(image.width));
  AppendBigEndian(header, static_cast<uint32_t>(image.height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, filter 0, no interlace
  AppendChunk(png, "IHDR", header);
  AppendChunk(png, "IDAT", compressed);
  AppendChunk(png, "IEND", "");
  WriteFileAtomically(path, png);
}

}  // namespace ddslam::grid
