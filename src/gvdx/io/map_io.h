#pragma once
// ROS map_server maps: a YAML file (image, resolution, origin, negate, occupied_thresh,
// free_thresh, mode) naming a PGM (P2/P5, also PPM P3/P6) or PNG image. Pixels become cells by
// map_server's rules (docs/io.md gives them exactly). Every problem with the input is an
// InputError whose message names the file and the problem; nothing allocates before the image
// size has been checked against MapLoadLimits.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gvdx/grid/geometry.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

enum class MapMode { kTrinary, kScale, kRaw };

/// "trinary", "scale" or "raw".
const char* mapModeName(MapMode mode);

/// The YAML fields. image_path is as written in the YAML; resolved_image_path is the file read
/// (relative paths are taken relative to the YAML's folder, as map_server does).
struct MapMetadata {
  std::string image_path;
  std::string resolved_image_path;
  double resolution = 0.05;
  Point2 origin{};
  double origin_yaw = 0.0;  ///< Recorded, never applied (most ROS consumers ignore it too).
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

struct MapLoadLimits {
  std::size_t max_cells = 100'000'000;  ///< Larger images are refused before any allocation.
  std::size_t max_yaml_bytes = 1 << 20;
};

struct LoadedMap {
  OccupancyGrid grid;
  MapMetadata meta;
  std::string yaml_path;
};

/// A decoded image, 8 bits per sample, row 0 at the TOP (as stored in image files).
/// channels: 1 grey, 3 RGB, 4 RGBA (grey+alpha PNGs are expanded to RGBA, as SDL_image does for
/// map_server). has_alpha is true when the last channel is alpha.
struct MapImage {
  int width = 0;
  int height = 0;
  int channels = 1;
  bool has_alpha = false;
  std::vector<std::uint8_t> samples;  ///< width * height * channels, row-major, top row first.
};

/// Loads a map_server map. Throws InputError naming the YAML or image file on any problem.
LoadedMap loadMap(const std::string& yaml_path, const MapLoadLimits& limits = {});

/// Parses map YAML text. source names it in errors; relative image paths resolve against
/// yaml_dir (empty: the current folder).
MapMetadata parseMapYaml(const std::string& yaml_text, const std::string& source,
                         const std::string& yaml_dir);

/// Decodes PGM/PPM (P2, P3, P5, P6; maxval 1..65535) or PNG bytes, detected by magic bytes.
MapImage decodeMapImage(const std::vector<std::uint8_t>& bytes, const std::string& source,
                        const MapLoadLimits& limits = {});
/// Reads and decodes an image file.
MapImage readMapImage(const std::string& path, const MapLoadLimits& limits = {});

/// map_server's pixel -> cell conversion (image row 0 becomes the grid's top row).
OccupancyGrid mapImageToGrid(const MapImage& image, const MapMetadata& meta);

/// One pixel's cell value (samples: the pixel's channels).
std::int8_t pixelToCell(const std::uint8_t* samples, int channels, bool has_alpha,
                        const MapMetadata& meta);

struct MapSaveOptions {
  /// Image file name, written next to the YAML; empty: the YAML's stem + ".pgm".
  std::string image_name;
  double origin_yaw = 0.0;
  /// Cells classified free -> 254, occupied -> 0, anything else -> 205 (as map_saver).
  OccupancyThresholds thresholds{};
};

/// Writes a trinary P5 PGM and its YAML (image path relative to the YAML). Throws InputError
/// naming the file when it cannot be written. Returns the image path written.
std::string saveMap(const OccupancyGrid& grid, const std::string& yaml_path,
                    const MapSaveOptions& options = {});

}  // namespace gvdx
