#pragma once
// SVG to PNG with a real renderer: librsvg draws the document with cairo, with the system's fonts
// (fontconfig; the figures ask for DejaVu Sans), anti-aliased. The bench's figures are drawn once,
// as SVG (chart.h, the trajectory panels), and their PNG is this rendering of it
// (writeSvgAndPng).

#include <string>

#include "gvdx/viz/image.h"

namespace gvdx {

/// The document rendered at its own size (its width and height attributes, in pixels) on white.
/// Throws std::runtime_error when librsvg cannot parse it or it has no size.
Image renderSvg(const std::string& svg);

/// A figure's two files: svg to stem + ".svg" and its rendering to stem + ".png". Throws InputError
/// naming the file that cannot be written, std::runtime_error when the SVG cannot be rendered.
void writeSvgAndPng(const std::string& svg, const std::string& stem);

}  // namespace gvdx
