#pragma once
// The fuzz targets' bodies, shared by the libFuzzer mains (fuzz_*.cpp) and the plain regression
// test that replays fuzz/regressions/ (tests/reliability/fuzz_regression_test.cpp). Each takes
// one input, must return normally for every input, and aborts through fuzz::violated() when an
// invariant fails.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_common.h"
#include "gvdx/common/error.h"
#include "gvdx/grid/distance_transform.h"
#include "gvdx/io/cli_parse.h"
#include "gvdx/io/map_io.h"

namespace gvdx::fuzz {
// Fuzzes the map loader the way `gvdx explore --map FILE.yaml` reaches it (chooseMap ->
// loadMap -> largestClearancePose), in memory: the input is the YAML text, a NUL byte, then the
// image bytes (PGM/PPM/PNG, detected by magic bytes). loadMap is exactly parseMapYaml +
// readMapImage (file read + decodeMapImage) + mapImageToGrid; the file read is left out so that
// the fuzzed `image:` key cannot make the target read arbitrary files of the machine.
//
// Oracle: every input either throws InputError or gives a grid whose size matches the image,
// whose cells all lie in -1..100 (-1 unknown, 0..100 occupancy; trinary gives -1, 0, 100 only),
// and whose default start (when it has a free cell) lies in
// a free cell of the map (free as World and the simulator classify cells).

inline int mapTarget(const std::uint8_t* data, std::size_t size) {
  const auto* nul = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
  const std::size_t yaml_size = nul ? std::size_t(nul - data) : size;
  const std::string yaml(reinterpret_cast<const char*>(data), yaml_size);
  const std::vector<std::uint8_t> image_bytes(nul ? nul + 1 : data + size, data + size);

  // The CLI's limits, but a 65536-cell cap so that one input stays fast (larger declared sizes
  // still exercise the refusal, which happens before any allocation).
  MapLoadLimits limits;
  limits.max_cells = 1u << 16;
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
    violated("decoded image has inconsistent size");
  OccupancyGrid grid;
  try {
    grid = mapImageToGrid(image, meta);
  } catch (const InputError&) {
    return 0;
  }
  if (grid.width() != image.width || grid.height() != image.height)
    violated("grid size differs from the image size");
  bool any_free = false;
  for (std::size_t i = 0; i < grid.geometry().cellCount(); ++i) {
    const std::int8_t v = grid[i];
    if (v < -1 || v > 100) violated("cell value outside -1..100");
    if (meta.mode == MapMode::kTrinary && v != kUnknown && v != kFree && v != kOccupied)
      violated("trinary cell value not -1/0/100");
    any_free = any_free || grid.isFree(grid.geometry().cellAt(i));
  }
  try {
    const Pose2 start = largestClearancePose(grid);
    const Cell c = grid.geometry().cellOf(start.position());
    if (!grid.geometry().contains(c) || !grid.isFree(c))
      violated("default start is not in a free cell");
  } catch (const InputError&) {
    if (any_free) violated("largestClearancePose refused a map with a free cell");
  }
  return 0;
}

// Fuzzes the configuration loader (`gvdx explore --config FILE.yaml`): applyConfigYaml on the
// default RunConfig. Oracle: an input either throws InputError, or loads and then survives the
// print/load round trip unchanged.

inline int configTarget(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  RunConfig config;
  try {
    applyConfigYaml(config, text, "fuzz.yaml");
  } catch (const InputError&) {
    return 0;
  }
  checkConfigRoundTrip(config);
  return 0;
}

// Fuzzes the --set KEY=VALUE parser: each line of the input is one --set argument, applied in
// order on the default RunConfig as `gvdx explore --set A --set B ...` does. Oracle: a
// setting that fails throws InputError; whatever was applied survives the print/load round trip.

inline int setTarget(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  RunConfig config;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    try {
      applyConfigSetting(config, std::string_view(text).substr(start, nl - start));
    } catch (const InputError&) {
      break;  // the CLI stops at the first bad --set
    }
    start = nl + 1;
  }
  checkConfigRoundTrip(config);
  return 0;
}

// Fuzzes the number-list parser behind --start X,Y[,YAW] (and the X,Y options of other
// commands). Oracle: a parse either throws InputError or returns exactly the requested count
// of finite numbers, each of which formatDouble prints as text that parses back to it.

inline void checkNumbers(const std::string& text, std::size_t count, bool last_optional) {
  std::vector<double> v;
  try {
    v = parseNumbers(text, count, "--start", last_optional);
  } catch (const InputError&) {
    return;
  }
  if (v.size() != count) violated("wrong number of values", text);
  for (double x : v) {
    if (!std::isfinite(x)) violated("non-finite value accepted", text);
    // Printed command lines (soak rerun lines) rely on this: what formatDouble prints, the
    // parser reads back as the same double.
    if (parseNumbers(formatDouble(x), 1, "--start")[0] != x)
      violated("formatDouble does not read back", text);
  }
}

inline int startTarget(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  checkNumbers(text, 3, true);   // --start X,Y[,YAW]
  checkNumbers(text, 2, false);  // --from/--to X,Y
  return 0;
}

}  // namespace gvdx::fuzz
