// The series plot (see series_plot.hpp).
#include "grid/series_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "grid/pixel_font.hpp"

namespace ddslam::grid {
namespace {

constexpr int kLeftPx = 50, kBottomPx = 24, kTopPx = 10, kRightPx = 12;
constexpr int kFont = 2;

std::string Label(double value) {
  char text[32];
  std::snprintf(text, sizeof text, value >= 10 || value == std::floor(value) ? "%.0f" : "%.1f", value);
  return text;
}

}  // namespace

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  const size_t k = static_cast<size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

double RoundStep(double at_most) {
  const double decade = std::pow(10.0, std::floor(std::log10(at_most)));
  for (double step : {5.0, 2.0, 1.0}) {
    if (step * decade <= at_most) return step * decade;
  }
  return decade;
}

RgbImage RenderSeriesPlot(const std::vector<double>& values, const SeriesPlotOptions& options) {
  RgbImage image;
  image.width = options.width_px;
  image.height = options.height_px;
  image.pixels.assign(static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 3, 255);
  const int plot_w = image.width - kLeftPx - kRightPx, plot_h = image.height - kTopPx - kBottomPx;
  const Rgb axis{0, 0, 0}, grid_line{225, 225, 225}, median{30, 60, 160}, maximum{170, 190, 235};
  if (plot_w < 10 || plot_h < 10) return image;
  const double largest = values.empty() ? 1.0 : *std::max_element(values.begin(), values.end());
  double top = std::min(largest, options.top_over_p99 * Percentile(values, 0.99));
  if (!(top > 0)) top = 1.0;
  const auto y_of = [&](double v) {
    return kTopPx + plot_h - static_cast<int>(std::lround(std::min(v, top) / top * plot_h));
  };
  // Horizontal grid lines and their labels at round steps, about five of them.
  const double y_step = RoundStep(top / 4);
  for (double v = 0; v <= top * 1.0001; v += y_step) {
    const int y = y_of(v);
    for (int x = kLeftPx; x < kLeftPx + plot_w; ++x) image.Set(x, y, grid_line);
    const std::string label = Label(v);
    DrawText(image, kLeftPx - 6 - static_cast<int>(label.size()) * 4 * kFont, y - 5, label, kFont, axis);
  }
  // Each column: the maximum, then the median over it.
  const size_t n = values.size();
  for (int column = 0; column < plot_w && n > 0; ++column) {
    const size_t first = n * static_cast<size_t>(column) / static_cast<size_t>(plot_w);
    const size_t last = std::max(first + 1, n * static_cast<size_t>(column + 1) / static_cast<size_t>(plot_w));
    if (first >= n) break;
    std::vector<double> in(values.begin() + static_cast<long>(first),
                           values.begin() + static_cast<long>(std::min(last, n)));
    const int x = kLeftPx + column;
    const int y_max = y_of(*std::max_element(in.begin(), in.end())), y_median = y_of(Percentile(in, 0.5));
    for (int y = y_max; y <= kTopPx + plot_h; ++y) image.Set(x, y, y > y_median ? median : maximum);
  }
  // The axes, and the x ticks at round message counts.
  for (int x = kLeftPx; x < kLeftPx + plot_w; ++x) image.Set(x, kTopPx + plot_h, axis);
  for (int y = kTopPx; y <= kTopPx + plot_h; ++y) image.Set(kLeftPx - 1, y, axis);
  if (n > 0) {
    const double x_step = RoundStep(std::max(1.0, static_cast<double>(n) / 5));
    for (double i = 0; i <= static_cast<double>(n); i += x_step) {
      const int x = kLeftPx + static_cast<int>(std::lround(i / static_cast<double>(n) * plot_w));
      for (int y = kTopPx + plot_h; y < kTopPx + plot_h + 5; ++y) image.Set(x, y, axis);
      const std::string label = Label(i);
      DrawText(image, x - static_cast<int>(label.size()) * 2 * kFont, kTopPx + plot_h + 8, label, kFont, axis);
    }
  }
  DrawText(image, 4, 2, "ms", kFont, axis);
  return image;
}

}  // namespace ddslam::grid
