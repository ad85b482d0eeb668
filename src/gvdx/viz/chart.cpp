#include "gvdx/viz/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "gvdx/viz/svg.h"

namespace gvdx {
namespace {

enum class Anchor { kStart, kMiddle, kEnd };

SvgStyle strokeStyle(Rgb c, double width) {
  SvgStyle s;
  s.stroke = svgColor(c);
  s.stroke_width = width;
  return s;
}

// The drawing operations a chart needs, on an SVG document.
class Painter {
 public:
  explicit Painter(SvgDocument& doc) : doc_(doc) {}
  void line(Point2 a, Point2 b, Rgb c, double width) { doc_.line(a, b, strokeStyle(c, width)); }
  void polyline(const std::vector<Point2>& pts, Rgb c, double width) {
    doc_.polyline(pts, strokeStyle(c, width));
  }
  void rect(double x, double y, double w, double h, Rgb fill) {
    SvgStyle s;
    s.stroke = "none";
    s.fill = svgColor(fill);
    doc_.rect(x, y, w, h, s);
  }
  /// Text vertically centred on at.y.
  void text(Point2 at, const std::string& s, Rgb c, Anchor anchor, bool large = false,
            bool vertical = false) {
    const double size = large ? 15 : 11;
    const char* a = anchor == Anchor::kStart    ? "start"
                    : anchor == Anchor::kMiddle ? "middle"
                                                : "end";
    doc_.text({at.x, at.y + size * 0.35}, s, size, a, svgColor(c), vertical ? -90 : 0);
  }

 private:
  SvgDocument& doc_;
};

std::string tickLabel(double v, double step) {
  char buf[64];
  if (std::abs(v) < step * 1e-9) v = 0;
  if (std::abs(v) >= 1e6 || (std::abs(v) > 0 && std::abs(v) < 1e-4)) {
    std::snprintf(buf, sizeof buf, "%.3g", v);
  } else {
    const int decimals = std::clamp(int(-std::floor(std::log10(step) + 1e-9)), 0, 6);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  // Sorted-out range with whole ticks at both ends, honouring fixed ends.
  std::vector<double> finish(std::optional<double> fix_lo, std::optional<double> fix_hi) {
    if (fix_lo && std::isfinite(*fix_lo)) lo = *fix_lo;
    if (fix_hi && std::isfinite(*fix_hi)) hi = *fix_hi;
    if (!(lo <= hi)) lo = 0, hi = 1;
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(lo))) {
      const double pad = std::abs(lo) > 0 ? std::abs(lo) * 0.5 : 1.0;
      if (!fix_lo) lo -= pad;
      if (!fix_hi) hi += pad;
      if (!(lo < hi)) lo -= 1, hi += 1;
    }
    auto ticks = niceTicks(lo, hi);
    if (ticks.size() >= 2) {
      const double step = ticks[1] - ticks[0];
      if (!fix_lo) lo = std::min(lo, std::floor(lo / step + 1e-9) * step);
      if (!fix_hi) hi = std::max(hi, std::ceil(hi / step - 1e-9) * step);
      ticks = niceTicks(lo, hi);
    }
    return ticks;
  }
};

struct Frame {
  double left, top, right, bottom;  // plot area in pixels
  Range x, y;
  Point2 map(Point2 p) const {
    return {left + (p.x - x.lo) / (x.hi - x.lo) * (right - left),
            bottom - (p.y - y.lo) / (y.hi - y.lo) * (bottom - top)};
  }
};

const Rgb kAxis{60, 60, 60};
const Rgb kGridLine{225, 225, 225};

// The plotted y of a value: log10 on a logarithmic axis (NaN for values <= 0, not drawn).
double plotY(const ChartOptions& o, double v) {
  if (!o.y_log) return v;
  return v > 0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN();
}

// Whole decades covering a range of log10 values (and the positive fixed ends), every second or
// fifth one when there are many.
std::vector<double> decadeTicks(Range& yr, std::optional<double> fix_lo,
                                std::optional<double> fix_hi) {
  if (fix_lo && *fix_lo > 0) yr.add(std::log10(*fix_lo));
  if (fix_hi && *fix_hi > 0) yr.add(std::log10(*fix_hi));
  if (!(yr.lo <= yr.hi)) yr.lo = 0, yr.hi = 1;
  yr.lo = std::floor(yr.lo + 1e-9);
  yr.hi = std::max(yr.lo + 1, std::ceil(yr.hi - 1e-9));
  const double span = yr.hi - yr.lo;
  const double step = span > 20 ? 5 : span > 8 ? 2 : 1;
  std::vector<double> out;
  for (double t = yr.lo; t <= yr.hi + 1e-9; t += step) out.push_back(t);
  return out;
}

Frame drawAxes(Painter& p, const ChartOptions& o, Range xr, Range yr, bool x_ticks) {
  Frame f{62, o.title.empty() ? 16.0 : 34.0, o.width - 16.0, o.height - 44.0, {}, {}};
  std::vector<double> xt = xr.finish(o.x_min, o.x_max);
  std::vector<double> yt =
      o.y_log ? decadeTicks(yr, o.y_min, o.y_max) : yr.finish(o.y_min, o.y_max);
  f.x = xr;
  f.y = yr;
  const double ystep = yt.size() >= 2 ? yt[1] - yt[0] : 1.0;
  for (double t : yt) {
    const double py = f.map({f.x.lo, t}).y;
    p.line({f.left, py}, {f.right, py}, kGridLine, 1);
    p.line({f.left - 4, py}, {f.left, py}, kAxis, 1);
    const double value = o.y_log ? std::pow(10.0, t) : t;
    p.text({f.left - 7, py}, tickLabel(value, o.y_log ? value : ystep), kAxis, Anchor::kEnd);
  }
  if (x_ticks) {
    const double xstep = xt.size() >= 2 ? xt[1] - xt[0] : 1.0;
    for (double t : xt) {
      const double px = f.map({t, f.y.lo}).x;
      p.line({px, f.bottom}, {px, f.bottom + 4}, kAxis, 1);
      p.text({px, f.bottom + 12}, tickLabel(t, xstep), kAxis, Anchor::kMiddle);
    }
  }
  p.line({f.left, f.top}, {f.left, f.bottom}, kAxis, 1);
  p.line({f.left, f.bottom}, {f.right, f.bottom}, kAxis, 1);
  if (!o.title.empty()) p.text({o.width / 2.0, 16}, o.title, kAxis, Anchor::kMiddle, true);
  if (!o.x_label.empty()) {
    p.text({(f.left + f.right) / 2, o.height - 12.0}, o.x_label, kAxis, Anchor::kMiddle);
  }
  if (!o.y_label.empty())
    p.text({14, (f.top + f.bottom) / 2}, o.y_label, kAxis, Anchor::kMiddle, false, true);
  return f;
}

void drawLegend(Painter& p, const Frame& f, const std::vector<std::pair<std::string, Rgb>>& items) {
  std::size_t longest = 0;
  for (const auto& [name, c] : items) longest = std::max(longest, name.size());
  if (items.empty() || longest == 0) return;
  const double w = 30 + 6.5 * double(longest);
  const double x = f.right - w - 6, y0 = f.top + 6;
  p.rect(x, y0, w, 16.0 * double(items.size()) + 6, {250, 250, 250});
  for (std::size_t i = 0; i < items.size(); ++i) {
    const double y = y0 + 11 + 16.0 * double(i);
    p.line({x + 5, y}, {x + 20, y}, items[i].second, 3);
    p.text({x + 25, y}, items[i].first, kAxis, Anchor::kStart);
  }
}

void lineChart(Painter& p, const std::vector<ChartSeries>& series, const ChartOptions& o) {
  Range xr, yr;
  for (const auto& s : series) {
    for (const auto& q : s.points) xr.add(q.x), yr.add(plotY(o, q.y));
  }
  const Frame f = drawAxes(p, o, xr, yr, true);
  std::vector<std::pair<std::string, Rgb>> legend;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Rgb c = series[i].color.value_or(colors::palette(i));
    std::vector<Point2> px;
    for (const auto& q : series[i].points) {
      const double y = plotY(o, q.y);
      if (std::isfinite(q.x) && std::isfinite(y)) px.push_back(f.map({q.x, y}));
    }
    p.polyline(px, c, 2);
    legend.emplace_back(series[i].name, c);
  }
  drawLegend(p, f, legend);
}

void barChart(Painter& p, const BarChartData& d, const ChartOptions& o) {
  Range xr, yr;
  xr.add(0);
  xr.add(double(std::max<std::size_t>(d.categories.size(), 1)));
  if (!o.y_log) yr.add(0);
  for (const auto& s : d.series) {
    for (double v : s.values) yr.add(plotY(o, v));
  }
  ChartOptions fixed = o;
  fixed.x_min = xr.lo;
  fixed.x_max = xr.hi;
  const Frame f = drawAxes(p, fixed, xr, yr, false);
  const std::size_t n = std::max<std::size_t>(d.series.size(), 1);
  const double group = (f.right - f.left) / double(std::max<std::size_t>(d.categories.size(), 1));
  const double bar = group * 0.8 / double(n);
  const double zero = o.y_log ? f.bottom : f.map({0, 0}).y;
  for (std::size_t c = 0; c < d.categories.size(); ++c) {
    const double gx = f.left + group * double(c);
    p.text({gx + group / 2, f.bottom + 12}, d.categories[c], kAxis, Anchor::kMiddle);
    for (std::size_t s = 0; s < d.series.size(); ++s) {
      if (c >= d.series[s].values.size()) continue;
      const double v = plotY(o, d.series[s].values[c]);
      if (!std::isfinite(v)) continue;
      const double top = f.map({0, v}).y;
      p.rect(gx + group * 0.1 + bar * double(s), top, bar, zero - top,
             d.series[s].color.value_or(colors::palette(s)));
    }
  }
  std::vector<std::pair<std::string, Rgb>> legend;
  for (std::size_t s = 0; s < d.series.size(); ++s) {
    legend.emplace_back(d.series[s].name, d.series[s].color.value_or(colors::palette(s)));
  }
  drawLegend(p, f, legend);
}

ChartOptions sane(ChartOptions o) {
  o.width = std::clamp(o.width, 160, 8000);
  o.height = std::clamp(o.height, 120, 8000);
  return o;
}

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int target) {
  std::vector<double> out;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) return out;
  target = std::clamp(target, 2, 20);
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  if (!(step > 0) || !std::isfinite(step)) return out;
  const double first = std::ceil(lo / step - 1e-9);
  for (int i = 0; i <= 4 * target + 2; ++i) {
    const double v = (first + i) * step;
    if (v > hi + step * 1e-9) break;
    out.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  return out;
}

std::string lineChartSvg(const std::vector<ChartSeries>& series, const ChartOptions& options) {
  const ChartOptions o = sane(options);
  SvgDocument doc(o.width, o.height);
  Painter p(doc);
  lineChart(p, series, o);
  return doc.str();
}

std::string barChartSvg(const BarChartData& data, const ChartOptions& options) {
  const ChartOptions o = sane(options);
  SvgDocument doc(o.width, o.height);
  Painter p(doc);
  barChart(p, data, o);
  return doc.str();
}

}  // namespace gvdx
