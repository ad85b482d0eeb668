// Fuzzes the map loader the way `gvdx explore --map FILE.yaml` reaches it (chooseMap ->
// loadMap -> largestClearancePose), in memory: the input is the YAML text, a NUL byte, then the
// image bytes (PGM/PPM/PNG, detected by magic bytes). loadMap is exactly parseMapYaml +
// readMapImage (file read + decodeMapImage) + mapImageToGrid; the file read is left out so that
// the fuzzed `image:` key cannot make the target read arbitrary files of the machine.
//
// Oracle: every input either throws InputError or gives a grid whose size matches the image,
// whose cells are all -1, 0 or 100, and whose default start (when it has a free cell) lies in
// a free cell of the map.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_common.h"
#include "gvdx/common/error.h"
#include "gvdx/io/map_io.h"
#include "gvdx/sim/world.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gvdx;
  const auto* nul = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
  const std::size_t yaml_size = nul ? std::size_t(nul - data) : size;
  const std::string yaml(reinterpret_cast<const char*>(data), yaml_size);
  const std::vector<std::uint8_t> image_bytes(nul ? nul + 1 : data + size, data + size);

  // The CLI's limits, but a smaller cell cap so that one input cannot take seconds.
  MapLoadLimits limits;
  limits.max_cells = 1u << 20;
  MapMetadata meta;
  try {
    meta = parseMapYaml(yaml, "fuzz.yaml", "/nonexistent-fuzz-dir");
  } catch (const InputError&) {
    // The image is decoded all the same: a bad YAML must not hide a decoder bug.
    meta = MapMetadata{};
  }
  MapImage image;
  try {
    image = decodeMapImage(image_bytes, "fuzz-image", limits);
  } catch (const InputError&) {
    return 0;
  }
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
      image.samples.size() !=
          std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels))
    fuzz::violated("decoded image has inconsistent size");
  OccupancyGrid grid;
  try {
    grid = mapImageToGrid(image, meta);
  } catch (const InputError&) {
    return 0;
  }
  if (grid.width() != image.width || grid.height() != image.height)
    fuzz::violated("grid size differs from the image size");
  bool any_free = false;
  for (std::size_t i = 0; i < grid.geometry().cellCount(); ++i) {
    const std::int8_t v = grid[i];
    if (v != kUnknown && v != kFree && v != kOccupied) fuzz::violated("cell value not -1/0/100");
    any_free = any_free || v == kFree;
  }
  try {
    const Pose2 start = largestClearancePose(grid);
    const Cell c = grid.geometry().cellOf(start.position());
    if (!grid.geometry().contains(c) || grid.at(c) != kFree)
      fuzz::violated("default start is not in a free cell");
  } catch (const InputError&) {
    if (any_free) fuzz::violated("largestClearancePose refused a map with a free cell");
  }
  return 0;
}
