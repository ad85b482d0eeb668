#pragma once
// Raster pictures: an RGB8 image (y down, row 0 at the top, as image files store it) with a few
// clipped drawing primitives in continuous pixel coordinates (pixel (i, j) covers
// [i, i+1) x [j, j+1)), and MapCanvas, which draws in world metres on top of
// an occupancy grid. Nothing here draws outside the image or loops over more than the image's
// pixels, whatever the coordinates (non-finite ones are ignored).

#include <cstdint>
#include <vector>

#include "gvdx/grid/geometry.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

namespace colors {
inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kUnknown{205, 205, 205};  ///< map_saver's unknown grey
inline constexpr Rgb kRed{220, 40, 40};
inline constexpr Rgb kGreen{40, 170, 60};
inline constexpr Rgb kBlue{40, 90, 220};
inline constexpr Rgb kOrange{245, 150, 30};
inline constexpr Rgb kPurple{150, 60, 190};
inline constexpr Rgb kCyan{20, 170, 190};
/// A distinct colour for series i (cycles through 8).
Rgb palette(std::size_t i);
}  // namespace colors

class Image {
 public:
  /// Largest image accepted (pixels); bigger sizes throw std::invalid_argument.
  static constexpr std::size_t kMaxPixels = 1u << 28;

  Image() = default;
  /// Throws std::invalid_argument for negative sizes or more than kMaxPixels pixels.
  Image(int width, int height, Rgb fill = colors::kWhite);

  int width() const { return width_; }
  int height() const { return height_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  /// The pixel at (x, y); must be inside.
  Rgb at(int x, int y) const;
  /// Sets a pixel; outside the image: ignored.
  void set(int x, int y, Rgb c);
  /// Mixes c into a pixel with weight alpha in [0, 1].
  void blend(int x, int y, Rgb c, double alpha);
  /// RGB bytes, row-major, top row first.
  const std::vector<std::uint8_t>& data() const { return data_; }

  void fill(Rgb c);
  /// Fills the half-open pixel box [x0, x1) x [y0, y1), clipped.
  void fillRect(int x0, int y0, int x1, int y1, Rgb c);
  /// A straight segment of the given width in pixels (width <= 1: one pixel wide).
  void line(Point2 a, Point2 b, Rgb c, double width = 1.0);
  void polyline(const std::vector<Point2>& points, Rgb c, double width = 1.0);
  /// Pixels whose centres lie within radius of the centre.
  void disc(Point2 center, double radius, Rgb c);
  /// Pixels whose centres lie within width / 2 of the circle.
  void circle(Point2 center, double radius, Rgb c, double width = 1.0);

  friend bool operator==(const Image&, const Image&) = default;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> data_;
};

/// The colour of one cell value: -1 unknown grey, 0 free white .. 100 occupied black (values in
/// between as shades of grey).
Rgb cellColor(std::int8_t value);

/// Draws grid into img with scale x scale pixels a cell, grid row 0 at the bottom of the image
/// (top-left of the picture at image (0, 0)); clipped to the image.
void drawGrid(Image& img, const OccupancyGrid& grid, int scale = 1);

/// An image showing one map, and the world -> pixel mapping that goes with it: callers draw in
/// world metres (trajectories, goals, GVD cells). World point (x, y) maps to pixel
/// ((x - ox) / res * scale, (height_cells - (y - oy) / res) * scale).
class MapCanvas {
 public:
  /// scale: pixels a cell (>= 1). Throws std::invalid_argument for bad sizes.
  MapCanvas(const GridGeometry& geometry, int scale = 1, Rgb background = colors::kUnknown);
  /// A canvas showing grid.
  explicit MapCanvas(const OccupancyGrid& grid, int scale = 1);

  const GridGeometry& geometry() const { return geometry_; }
  int scale() const { return scale_; }
  Image& image() { return image_; }
  const Image& image() const { return image_; }

  Point2 toPixel(Point2 world) const;
  Point2 toWorld(Point2 pixel) const;
  /// Pixels per metre.
  double pixelsPerMetre() const { return scale_ / geometry_.resolution(); }

  /// Draws grid (any geometry: cells are placed by their world position).
  void drawMap(const OccupancyGrid& grid);
  void fillCell(Cell c, Rgb color);
  void line(Point2 a, Point2 b, Rgb c, double width_px = 1.0);
  void polyline(const std::vector<Point2>& world, Rgb c, double width_px = 1.0);
  /// A disc of the given radius in metres.
  void disc(Point2 center, double radius_m, Rgb c);
  /// A dot of the given radius in pixels (markers that stay visible at any scale).
  void marker(Point2 center, double radius_px, Rgb c);
  void circle(Point2 center, double radius_m, Rgb c, double width_px = 1.0);
  /// A pose arrow: a dot and a heading line, sizes in pixels.
  void pose(const Pose2& pose, double radius_px, Rgb c);

 private:
  GridGeometry geometry_;
  int scale_ = 1;
  Image image_;
};

}  // namespace gvdx
