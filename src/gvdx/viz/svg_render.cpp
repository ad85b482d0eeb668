#include "gvdx/viz/svg_render.h"

#include <cairo.h>
#include <librsvg/rsvg.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>

#include "gvdx/viz/png.h"
#include "gvdx/viz/svg.h"

namespace gvdx {

namespace {

struct GObjectUnref {
  void operator()(void* p) const { g_object_unref(p); }
};
struct SurfaceDestroy {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDestroy {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

std::string takeMessage(GError* error) {
  const std::string message = error ? error->message : "unknown error";
  if (error) g_error_free(error);
  return message;
}

// Cairo's ARGB32 (premultiplied, native-endian words) over white to RGB.
Image fromSurface(cairo_surface_t* surface, int width, int height) {
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  Image img(width, height);
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + std::ptrdiff_t(y) * stride);
    for (int x = 0; x < width; ++x) {
      const std::uint32_t p = row[x];
      img.set(x, y, {std::uint8_t(p >> 16), std::uint8_t(p >> 8), std::uint8_t(p)});
    }
  }
  return img;
}

}  // namespace

Image renderSvg(const std::string& svg) {
  GError* error = nullptr;
  std::unique_ptr<RsvgHandle, GObjectUnref> handle(rsvg_handle_new_from_data(
      reinterpret_cast<const guint8*>(svg.data()), gsize(svg.size()), &error));
  if (!handle) throw std::runtime_error("cannot parse SVG: " + takeMessage(error));
  double w = 0, h = 0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &w, &h) || !(w >= 1 && h >= 1))
    throw std::runtime_error("cannot render SVG: it has no width and height in pixels");
  const int width = int(std::ceil(w)), height = int(std::ceil(h));
  if (std::size_t(width) * std::size_t(height) > Image::kMaxPixels)
    throw std::runtime_error("cannot render SVG: larger than Image::kMaxPixels");
  std::unique_ptr<cairo_surface_t, SurfaceDestroy> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  std::unique_ptr<cairo_t, ContextDestroy> cr(cairo_create(surface.get()));
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  const RsvgRectangle viewport{0, 0, double(width), double(height)};
  if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error))
    throw std::runtime_error("cannot render SVG: " + takeMessage(error));
  return fromSurface(surface.get(), width, height);
}

void writeSvgAndPng(const std::string& svg, const std::string& stem) {
  writeSvgFile(stem + ".svg", svg);
  writePng(renderSvg(svg), stem + ".png");
}

}  // namespace gvdx
