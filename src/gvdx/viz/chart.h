#pragma once
// Line and bar charts with axes, ticks and a legend, drawn as SVG text (fonts: DejaVu Sans). The
// PNG of a chart is that SVG rendered by librsvg (svg_render.h).

#include <optional>
#include <string>
#include <vector>

#include "gvdx/grid/geometry.h"
#include "gvdx/viz/image.h"

namespace gvdx {

struct ChartSeries {
  std::string name;
  std::vector<Point2> points;  ///< (x, y); non-finite points are skipped
  std::optional<Rgb> color;    ///< default: colors::palette(series index)
};

struct BarSeries {
  std::string name;
  std::vector<double> values;  ///< one per category
  std::optional<Rgb> color;
};

struct BarChartData {
  std::vector<std::string> categories;
  std::vector<BarSeries> series;
};

struct ChartOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width = 640;
  int height = 400;
  /// Axis ranges; unset: from the data, widened to whole ticks.
  std::optional<double> x_min, x_max, y_min, y_max;
  /// Logarithmic y axis (ticks at powers of ten, bars rise from the axis bottom): for values
  /// spanning decades. Values <= 0 are not drawn; y_min and y_max, when positive, widen the range
  /// (rounded out to whole decades).
  bool y_log = false;
};

/// About `target` round tick values (steps of 1, 2 or 5 times a power of ten) covering [lo, hi].
std::vector<double> niceTicks(double lo, double hi, int target = 6);

std::string lineChartSvg(const std::vector<ChartSeries>& series, const ChartOptions& options = {});
std::string barChartSvg(const BarChartData& data, const ChartOptions& options = {});

}  // namespace gvdx
