#include "gvdx/viz/image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gvdx {

Rgb colors::palette(std::size_t i) {
  static constexpr Rgb kColors[] = {kBlue,   kRed,  kGreen,        kOrange,
                                    kPurple, kCyan, {120, 80, 40}, {230, 90, 170}};
  return kColors[i % std::size(kColors)];
}

namespace {

bool finite(Point2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

// Clips segment a-b to the box [x0, x1] x [y0, y1] (Liang-Barsky). False when it misses.
bool clipSegment(Point2& a, Point2& b, double x0, double y0, double x1, double y1) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0.0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
      if (t0 > t1) return false;
    }
  }
  const Point2 s = a;
  a = {s.x + t0 * dx, s.y + t0 * dy};
  b = {s.x + t1 * dx, s.y + t1 * dy};
  return true;
}

double segmentDistance(Point2 p, Point2 a, Point2 b) {
  const Point2 ab = b - a;
  const double len2 = ab.x * ab.x + ab.y * ab.y;
  double t = len2 > 0 ? ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return distance(p, a + t * ab);
}

// Integer pixel range [lo, hi) covering [a, b], clipped to [0, n).
void pixelRange(double a, double b, int n, int& lo, int& hi) {
  lo = int(std::clamp(std::floor(std::min(a, b)), 0.0, double(n)));
  hi = int(std::clamp(std::ceil(std::max(a, b)) + 1.0, 0.0, double(n)));
}

// A pixel coordinate as an int, clamped well outside any image (no overflow for huge values).
int pixelInt(double v) {
  return std::isnan(v) ? 0 : int(std::lround(std::clamp(v, -1e9, 1e9)));
}
}  // namespace

Image::Image(int width, int height, Rgb fill) {
  if (width < 0 || height < 0 || std::size_t(width) * std::size_t(height) > kMaxPixels) {
    throw std::invalid_argument("Image: bad size " + std::to_string(width) + " x " +
                                std::to_string(height));
  }
  width_ = width;
  height_ = height;
  data_.resize(std::size_t(width) * std::size_t(height) * 3);
  this->fill(fill);
}

Rgb Image::at(int x, int y) const {
  const std::size_t i = (std::size_t(y) * std::size_t(width_) + std::size_t(x)) * 3;
  return {data_[i], data_[i + 1], data_[i + 2]};
}

void Image::set(int x, int y, Rgb c) {
  if (!contains(x, y)) return;
  const std::size_t i = (std::size_t(y) * std::size_t(width_) + std::size_t(x)) * 3;
  data_[i] = c.r;
  data_[i + 1] = c.g;
  data_[i + 2] = c.b;
}

void Image::blend(int x, int y, Rgb c, double alpha) {
  if (!contains(x, y) || !(alpha > 0)) return;
  alpha = std::min(alpha, 1.0);
  const Rgb o = at(x, y);
  auto mix = [alpha](std::uint8_t a, std::uint8_t b) {
    return std::uint8_t(std::lround(a * (1.0 - alpha) + b * alpha));
  };
  set(x, y, {mix(o.r, c.r), mix(o.g, c.g), mix(o.b, c.b)});
}

void Image::fill(Rgb c) {
  fillRect(0, 0, width_, height_, c);
}

void Image::fillRect(int x0, int y0, int x1, int y1, Rgb c) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, width_);
  y1 = std::min(y1, height_);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) set(x, y, c);
  }
}

void Image::line(Point2 a, Point2 b, Rgb c, double width) {
  if (!finite(a) || !finite(b) || !std::isfinite(width)) return;
  const double half = std::max(width, 1.0) / 2.0;
  if (!clipSegment(a, b, -half - 1, -half - 1, width_ + half + 1, height_ + half + 1)) return;
  if (!finite(a) || !finite(b)) return;  // huge inputs can overflow inside the clipping
  if (width <= 1.0) {
    const int steps = int(std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)))) + 1;
    for (int i = 0; i <= steps; ++i) {
      const double t = double(i) / steps;
      set(int(std::floor(a.x + t * (b.x - a.x))), int(std::floor(a.y + t * (b.y - a.y))), c);
    }
    return;
  }
  int x0, x1, y0, y1;
  pixelRange(std::min(a.x, b.x) - half, std::max(a.x, b.x) + half, width_, x0, x1);
  pixelRange(std::min(a.y, b.y) - half, std::max(a.y, b.y) + half, height_, y0, y1);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (segmentDistance({x + 0.5, y + 0.5}, a, b) <= half) set(x, y, c);
    }
  }
}

void Image::polyline(const std::vector<Point2>& points, Rgb c, double width) {
  for (std::size_t i = 1; i < points.size(); ++i) line(points[i - 1], points[i], c, width);
  if (points.size() == 1) line(points[0], points[0], c, width);
}

void Image::disc(Point2 center, double radius, Rgb c) {
  if (!finite(center) || !std::isfinite(radius) || radius < 0) return;
  int x0, x1, y0, y1;
  pixelRange(center.x - radius, center.x + radius, width_, x0, x1);
  pixelRange(center.y - radius, center.y + radius, height_, y0, y1);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (distance({x + 0.5, y + 0.5}, center) <= radius) set(x, y, c);
    }
  }
}

void Image::circle(Point2 center, double radius, Rgb c, double width) {
  if (!finite(center) || !std::isfinite(radius) || !std::isfinite(width) || radius < 0) return;
  const double half = std::max(width, 1.0) / 2.0;
  int x0, x1, y0, y1;
  pixelRange(center.x - radius - half, center.x + radius + half, width_, x0, x1);
  pixelRange(center.y - radius - half, center.y + radius + half, height_, y0, y1);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (std::abs(distance({x + 0.5, y + 0.5}, center) - radius) <= half) set(x, y, c);
    }
  }
}

Rgb cellColor(std::int8_t value) {
  if (value < 0 || value > 100) return colors::kUnknown;
  const auto v = std::uint8_t(255 - (int(value) * 255 + 50) / 100);
  return {v, v, v};
}

void drawGrid(Image& img, const OccupancyGrid& grid, int scale) {
  scale = std::max(scale, 1);
  const int h = grid.height();
  for (int y = 0; y < h; ++y) {
    const int py = (h - 1 - y) * scale;
    if (py >= img.height()) continue;
    for (int x = 0; x < grid.width() && x * scale < img.width(); ++x) {
      img.fillRect(x * scale, py, (x + 1) * scale, py + scale, cellColor(grid.at({x, y})));
    }
  }
}

MapCanvas::MapCanvas(const GridGeometry& geometry, int scale, Rgb background)
    : geometry_(geometry), scale_(scale) {
  if (scale < 1 || scale > 64) throw std::invalid_argument("MapCanvas: scale must be in 1..64");
  if (double(geometry.width()) * scale * double(geometry.height()) * scale >
      double(Image::kMaxPixels)) {
    throw std::invalid_argument("MapCanvas: picture too large");
  }
  image_ = Image(geometry.width() * scale, geometry.height() * scale, background);
}

MapCanvas::MapCanvas(const OccupancyGrid& grid, int scale) : MapCanvas(grid.geometry(), scale) {
  drawGrid(image_, grid, scale_);
}

Point2 MapCanvas::toPixel(Point2 world) const {
  const Point2 g = geometry_.toGrid(world);
  return {g.x * scale_, (geometry_.height() - g.y) * scale_};
}

Point2 MapCanvas::toWorld(Point2 pixel) const {
  return geometry_.toWorld({pixel.x / scale_, geometry_.height() - pixel.y / scale_});
}

void MapCanvas::drawMap(const OccupancyGrid& grid) {
  if (grid.geometry() == geometry_) {
    drawGrid(image_, grid, scale_);
    return;
  }
  const GridGeometry& g = grid.geometry();
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const Point2 lo = toPixel(g.toWorld({double(x), double(y + 1)}));
      const Point2 hi = toPixel(g.toWorld({double(x + 1), double(y)}));
      image_.fillRect(pixelInt(lo.x), pixelInt(lo.y), pixelInt(hi.x), pixelInt(hi.y),
                      cellColor(grid.at({x, y})));
    }
  }
}

void MapCanvas::fillCell(Cell c, Rgb color) {
  const int py = (geometry_.height() - 1 - c.y) * scale_;
  image_.fillRect(c.x * scale_, py, (c.x + 1) * scale_, py + scale_, color);
}

void MapCanvas::line(Point2 a, Point2 b, Rgb c, double width_px) {
  image_.line(toPixel(a), toPixel(b), c, width_px);
}

void MapCanvas::polyline(const std::vector<Point2>& world, Rgb c, double width_px) {
  std::vector<Point2> px;
  px.reserve(world.size());
  for (const auto& p : world) px.push_back(toPixel(p));
  image_.polyline(px, c, width_px);
}

void MapCanvas::disc(Point2 center, double radius_m, Rgb c) {
  image_.disc(toPixel(center), radius_m * pixelsPerMetre(), c);
}

void MapCanvas::marker(Point2 center, double radius_px, Rgb c) {
  image_.disc(toPixel(center), radius_px, c);
}

void MapCanvas::circle(Point2 center, double radius_m, Rgb c, double width_px) {
  image_.circle(toPixel(center), radius_m * pixelsPerMetre(), c, width_px);
}

void MapCanvas::pose(const Pose2& p, double radius_px, Rgb c) {
  const Point2 centre = toPixel(p.position());
  image_.disc(centre, radius_px, c);
  // Pixel y grows downwards, so the heading's y component flips.
  const Point2 tip{centre.x + 2.5 * radius_px * std::cos(p.yaw),
                   centre.y - 2.5 * radius_px * std::sin(p.yaw)};
  image_.line(centre, tip, c, std::max(1.0, radius_px / 2));
}

}  // namespace gvdx
