#pragma once
// A 3 x 5 pixel font for the labels of pictures (scale bars, plot axes): digits, '.', '-', 'm', 's'.
#include <string>

#include "grid/map_image.hpp"

namespace ddslam::grid {

// Draws `text` with its top-left corner at (x, y), each font pixel `size` pixels wide, 4 * size
// pixels a character; characters without a glyph leave a gap.
void DrawText(RgbImage& image, int x, int y, const std::string& text, int size, Rgb color);

}  // namespace ddslam::grid
