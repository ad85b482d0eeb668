#pragma once
// PNG encoding of an Image (libpng).

#include <cstdint>
#include <string>
#include <vector>

#include "gvdx/viz/image.h"

namespace gvdx {

/// The image as an 8-bit RGB PNG. Throws std::runtime_error if libpng fails.
std::vector<std::uint8_t> encodePng(const Image& img);

/// Writes the image as a PNG file. Throws InputError naming path when it cannot be written.
void writePng(const Image& img, const std::string& path);

}  // namespace gvdx
