#pragma once
// A tiny SVG writer for plots: polylines, lines, circles, rectangles and text in user units
// (pixels, y down). Non-finite coordinates are dropped, text is XML-escaped.

#include <string>
#include <string_view>
#include <vector>

#include "gvdx/grid/geometry.h"
#include "gvdx/viz/image.h"

namespace gvdx {

/// "#rrggbb".
std::string svgColor(Rgb c);

struct SvgStyle {
  std::string stroke = "black";  ///< "none" for no outline
  double stroke_width = 1.0;
  std::string fill = "none";
  double opacity = 1.0;
  std::string dash;  ///< stroke-dasharray, for example "4 2"; empty: solid
};

class SvgDocument {
 public:
  SvgDocument(double width, double height, std::string background = "white");

  double width() const { return width_; }
  double height() const { return height_; }

  void polyline(const std::vector<Point2>& points, const SvgStyle& style = {});
  void line(Point2 a, Point2 b, const SvgStyle& style = {});
  void circle(Point2 center, double radius, const SvgStyle& style = {});
  void rect(double x, double y, double w, double h, const SvgStyle& style = {});
  /// anchor: "start", "middle" or "end".
  void text(Point2 at, std::string_view text, double size = 12, std::string_view anchor = "start",
            std::string_view color = "black", double rotate_deg = 0);

  /// The whole document.
  std::string str() const;
  /// Writes str() to path; throws InputError naming path on failure.
  void write(const std::string& path) const;

 private:
  double width_, height_;
  std::string background_;
  std::string body_;
};

/// Writes SVG text to path; throws InputError naming path on failure.
void writeSvgFile(const std::string& path, const std::string& svg);

}  // namespace gvdx
