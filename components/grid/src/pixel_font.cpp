// The pictures' pixel font (see pixel_font.hpp).
#include "grid/pixel_font.hpp"

#include <array>
#include <cstdint>

namespace ddslam::grid {
namespace {

// Rows top-down, three bits a row (left bit first).
const std::array<uint16_t, 5>* Glyph(char c) {
  static const std::array<std::array<uint16_t, 5>, 14> kGlyphs = {{
      {07, 05, 05, 05, 07},
      {02, 06, 02, 02, 07},
      {07, 01, 07, 04, 07},
      {07, 01, 07, 01, 07},
      {05, 05, 07, 01, 01},
      {07, 04, 07, 01, 07},
      {07, 04, 07, 05, 07},
      {07, 01, 01, 01, 01},
      {07, 05, 07, 05, 07},
      {07, 05, 07, 01, 07},
      {00, 00, 00, 00, 02},
      {00, 00, 07, 07, 05},
      {00, 00, 07, 00, 00},
      {00, 03, 06, 03, 06},
  }};
  if (c >= '0' && c <= '9') return &kGlyphs[static_cast<size_t>(c - '0')];
  if (c == '.') return &kGlyphs[10];
  if (c == 'm') return &kGlyphs[11];
  if (c == '-') return &kGlyphs[12];
  if (c == 's') return &kGlyphs[13];
  return nullptr;
}

}  // namespace

void DrawText(RgbImage& image, int x, int y, const std::string& text, int size, Rgb color) {
  for (char c : text) {
    if (const auto* glyph = Glyph(c)) {
      for (int row = 0; row < 5; ++row) {
        for (int col = 0; col < 3; ++col) {
          if (((*glyph)[static_cast<size_t>(row)] >> (2 - col)) & 1) {
            for (int dy = 0; dy < size; ++dy)
              for (int dx = 0; dx < size; ++dx) image.Set(x + col * size + dx, y + row * size + dy, color);
          }
        }
      }
    }
    x += 4 * size;
  }
}

}  // namespace ddslam::grid
