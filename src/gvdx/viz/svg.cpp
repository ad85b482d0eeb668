#include "gvdx/viz/svg.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "gvdx/common/error.h"

namespace gvdx {
namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "0";
  char buf[32];
  // Two decimals are plenty for pictures and keep files small.
  if (std::abs(v) >= 1e12) {
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s(buf);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
    }
  }
  return out;
}

std::string styleAttrs(const SvgStyle& s) {
  std::string a = " stroke=\"" + escape(s.stroke) + "\" fill=\"" + escape(s.fill) + "\"";
  if (s.stroke != "none") a += " stroke-width=\"" + num(s.stroke_width) + "\"";
  if (s.opacity < 1.0) a += " opacity=\"" + num(s.opacity) + "\"";
  if (!s.dash.empty()) a += " stroke-dasharray=\"" + escape(s.dash) + "\"";
  return a;
}

bool finite(Point2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

}  // namespace

std::string svgColor(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

SvgDocument::SvgDocument(double width, double height, std::string background)
    : width_(width), height_(height), background_(std::move(background)) {}

void SvgDocument::polyline(const std::vector<Point2>& points, const SvgStyle& style) {
  std::string pts;
  for (const auto& p : points) {
    if (!finite(p)) continue;
    if (!pts.empty()) pts += ' ';
    pts += num(p.x);
    pts += ',';
    pts += num(p.y);
  }
  if (pts.empty()) return;
  body_ +=
      "  <polyline points=\"" + pts + "\"" + styleAttrs(style) + " stroke-linejoin=\"round\"/>\n";
}

void SvgDocument::line(Point2 a, Point2 b, const SvgStyle& style) {
  if (!finite(a) || !finite(b)) return;
  body_ += "  <line x1=\"" + num(a.x) + "\" y1=\"" + num(a.y) + "\" x2=\"" + num(b.x) + "\" y2=\"" +
           num(b.y) + "\"" + styleAttrs(style) + "/>\n";
}

void SvgDocument::circle(Point2 c, double r, const SvgStyle& style) {
  if (!finite(c) || !std::isfinite(r) || r < 0) return;
  body_ += "  <circle cx=\"" + num(c.x) + "\" cy=\"" + num(c.y) + "\" r=\"" + num(r) + "\"" +
           styleAttrs(style) + "/>\n";
}

void SvgDocument::rect(double x, double y, double w, double h, const SvgStyle& style) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(w) || !std::isfinite(h)) return;
  if (w < 0) x += w, w = -w;
  if (h < 0) y += h, h = -h;
  body_ += "  <rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" +
           num(h) + "\"" + styleAttrs(style) + "/>\n";
}

void SvgDocument::text(Point2 at, std::string_view text, double size, std::string_view anchor,
                       std::string_view color, double rotate_deg) {
  if (!finite(at)) return;
  body_ += "  <text x=\"" + num(at.x) + "\" y=\"" + num(at.y) + "\" font-size=\"" + num(size) +
           "\" text-anchor=\"" + escape(anchor) + "\" fill=\"" + escape(color) + "\"";
  if (rotate_deg != 0) {
    body_ += " transform=\"rotate(" + num(rotate_deg) + " " + num(at.x) + " " + num(at.y) + ")\"";
  }
  body_ += '>';
  body_ += escape(text);
  body_ += "</text>\n";
}

std::string SvgDocument::str() const {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width_) + "\" height=\"" +
       num(height_) + "\" viewBox=\"0 0 " + num(width_) + " " + num(height_) +
       "\" font-family=\"DejaVu Sans, sans-serif\">\n";
  if (!background_.empty() && background_ != "none") {
    s += "  <rect x=\"0\" y=\"0\" width=\"" + num(width_) + "\" height=\"" + num(height_) +
         "\" fill=\"" + escape(background_) + "\"/>\n";
  }
  return s + body_ + "</svg>\n";
}

void SvgDocument::write(const std::string& path) const {
  writeSvgFile(path, str());
}

void writeSvgFile(const std::string& path, const std::string& svg) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path + ": cannot open SVG file for writing");
  out << svg;
  out.flush();
  if (!out) throw InputError(path + ": cannot write SVG file");
}

}  // namespace gvdx
