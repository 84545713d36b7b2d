#pragma once
// A picture of one series over its index (e.g. the per-message update time of a run): for each
// pixel column the median (dark) and the maximum (light) of the values falling in it, on axes with
// round ticks labelled in the pixel font; values above the top of the axis are drawn at it.
#include <vector>

#include "grid/map_image.hpp"

namespace ddslam::grid {

struct SeriesPlotOptions {
  int width_px = 900;
  int height_px = 300;
  // The top of the y axis: the largest value, or this many times the 99th percentile when smaller
  // (one stall does not flatten the rest).
  double top_over_p99 = 3.0;
};

// An empty series gives an empty frame.
RgbImage RenderSeriesPlot(const std::vector<double>& values, const SeriesPlotOptions& options = {});

// The q-quantile (0..1) of `values` by nearest rank; 0 for none.
double Percentile(std::vector<double> values, double q);

// The largest 1, 2 or 5 x 10^k not above `at_most` (> 0).
double RoundStep(double at_most);

}  // namespace ddslam::grid
