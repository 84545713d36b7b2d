// The map picture: cropped to what is known plus the margin, start/end marks, a scale bar.
#include <gtest/gtest.h>

#include "grid/map_image.hpp"
#include "grid/series_plot.hpp"

namespace ddslam::grid {
namespace {

// A 200 x 100 grid at 0.1 m, origin (-5, -2), unknown but for a 10 x 10 free patch with one wall cell.
OccupancyMap MostlyUnknown() {
  OccupancyMap m;
  m.resolution_m = 0.1;
  m.width = 200;
  m.height = 100;
  m.origin = {-5.0, -2.0, 0.0};
  m.data.assign(200 * 100, -1);
  for (int y = 40; y < 50; ++y) {
    for (int x = 60; x < 70; ++x) m.data[static_cast<size_t>(y * 200 + x)] = 0;
  }
  m.data[45 * 200 + 69] = 100;
  return m;
}

Rgb At(const RgbImage& image, int x, int y) {
  const uint8_t* p = &image.pixels[(static_cast<size_t>(y) * static_cast<size_t>(image.width) + x) * 3];
  return {p[0], p[1], p[2]};
}

bool Is(Rgb a, Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

TEST(MapPicture, CropsToTheKnownCellsPlusTheMargin) {
  PictureOptions o;
  o.scale = 1;
  o.margin_m = 0.5;  // 5 cells
  o.scale_bar = false;
  const RgbImage image = RenderMapPicture(MostlyUnknown(), {}, o);
  EXPECT_EQ(image.width, 10 + 2 * 5);
  EXPECT_EQ(image.height, 10 + 2 * 5);
  // The wall cell (column 69, row 45 from the bottom) is black at the cropped image's pixel.
  EXPECT_TRUE(Is(At(image, 5 + 9, 20 - 1 - (5 + 5)), {0, 0, 0}));
  EXPECT_TRUE(Is(At(image, 5 + 2, 20 - 1 - (5 + 2)), {254, 254, 254}));  // free
  EXPECT_TRUE(Is(At(image, 0, 0), {205, 205, 205}));                     // unknown margin
  o.crop = false;
  EXPECT_EQ(RenderMapPicture(MostlyUnknown(), {}, o).width, 200);
}

TEST(MapPicture, TheTrajectoryWidensTheCropAndItsEndsAreMarked) {
  PictureOverlays overlays;
  // From the centre of cell (65, 45) in the patch to cell (100, 45), 3 m beyond its right edge.
  overlays.trajectory = {{1.55, 2.55}, {3.05, 2.55}, {5.05, 2.55}};
  PictureOptions o;
  o.scale = 1;
  o.margin_m = 0.5;
  o.scale_bar = false;
  const RgbImage image = RenderMapPicture(MostlyUnknown(), overlays, o);
  EXPECT_EQ(image.width, 100 - 60 + 1 + 2 * 5);  // columns 60 .. 100, then the margin
  const int row = image.height - 1 - (45 - 40 + 5);
  EXPECT_TRUE(Is(At(image, 5 + 5, row), {0, 170, 0}));     // start: green
  EXPECT_TRUE(Is(At(image, 5 + 40, row), {200, 0, 0}));    // end: red
  EXPECT_TRUE(Is(At(image, 5 + 20, row), {220, 30, 30}));  // the path between
}

TEST(MapPicture, TheScaleBarSitsInTheLowerLeftOnAWhitePlate) {
  PictureOptions o;
  o.scale = 4;
  o.margin_m = 2.0;
  const RgbImage image = RenderMapPicture(MostlyUnknown(), {}, o);
  // 50 cells x 4 px = 200 px at 0.025 m/px: a fifth of the width is 1 m, a bar of 40 px.
  size_t black = 0;
  for (int x = 0; x < image.width; ++x) black += Is(At(image, x, image.height - 8), {0, 0, 0});
  EXPECT_EQ(black, 41u);  // the bar's row, both end ticks included
  EXPECT_TRUE(Is(At(image, 5, image.height - 5), {255, 255, 255}));
}

}  // namespace
}  // namespace ddslam::grid

namespace ddslam::grid {
namespace {

// A TurtleBot3-sized map (74 x 123 cells of 0.1 m) gets the smallest whole scale that makes its
// long side at least 800 pixels (7: 861 px; 6 gives 738); a large one stays at one pixel per cell,
// and no scale passes the pixel budget; a scale given is kept.
TEST(PictureScale, TheLongSideReachesEightHundredPixelsWithinTheBudget) {
  const PictureOptions automatic;
  EXPECT_EQ(PictureScale(74, 123, automatic), 7);
  EXPECT_EQ(PictureScale(800, 10, automatic), 1);
  EXPECT_EQ(PictureScale(4000, 4000, automatic), 1);
  PictureOptions small_budget;
  small_budget.pixel_budget = 4 * 74 * 123;
  EXPECT_EQ(PictureScale(74, 123, small_budget), 2);
  PictureOptions given;
  given.scale = 3;
  EXPECT_EQ(PictureScale(74, 123, given), 3);
  // The known 10 x 10 cells and 1 m of margin: 30 cells, 27 pixels each.
  EXPECT_EQ(RenderMapPicture(MostlyUnknown(), {}, automatic).width, 30 * 27);
}

}  // namespace
}  // namespace ddslam::grid

namespace ddslam::grid {
namespace {

// A flat series with one stall: the median band lies at the series' level, the stall reaches the
// top of its column (the axis clipped at 3 x p99 = 3 ms), and the columns are painted left to right.
TEST(SeriesPlot, TheMedianBandSitsAtTheSeriesLevelAndAStallReachesTheTop) {
  std::vector<double> ms(10000, 1.0);  // about 12 a pixel column
  ms[5000] = 50.0;
  SeriesPlotOptions options;
  const RgbImage image = RenderSeriesPlot(ms, options);
  ASSERT_EQ(image.width, 900);
  ASSERT_EQ(image.height, 300);
  const Rgb median{30, 60, 160}, maximum{170, 190, 235};
  // Plot area: x from 50, y from 10 to 276 (266 px for 3 ms): 1 ms is 89 px above the axis.
  const int axis_y = 276;
  EXPECT_TRUE(Is(At(image, 100, axis_y - 10), median));
  EXPECT_TRUE(Is(At(image, 100, axis_y - 80), median));
  EXPECT_FALSE(Is(At(image, 100, axis_y - 100), median));
  const int stall_x = 50 + 5000 * 838 / 10000;
  EXPECT_TRUE(Is(At(image, stall_x, 11), maximum));
  EXPECT_FALSE(Is(At(image, 100, 11), maximum));
  EXPECT_DOUBLE_EQ(RoundStep(0.74), 0.5);
  EXPECT_DOUBLE_EQ(RoundStep(3.0), 2.0);
}

}  // namespace
}  // namespace ddslam::grid
