#pragma once
// The registry of built-in environments: maps/envs.yaml (written by maps/generate_envs.py) lists
// each environment's name, map_server YAML, default start pose, size and a one-line description.
// The first entry is the default environment.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gvdx/grid/geometry.h"
#include "gvdx/grid/occupancy_grid.h"

namespace gvdx {

struct EnvironmentInfo {
  std::string name;         ///< e.g. "env-1"
  std::string map_file;     ///< absolute path of the map_server YAML
  std::string description;  ///< one line
  Pose2 start;              ///< default start pose (world metres, radians)
  double width_m = 0.0;     ///< map width as listed in envs.yaml
  double height_m = 0.0;    ///< map height as listed in envs.yaml
  /// Map lists only: a configuration file (absolute path) for this map's runs, such as the robot
  /// the map was made for; empty for none.
  std::string config_file;
};

/// Reads MAPS_DIR/envs.yaml. Entries look like
///   - {name: env-1, map: env-1.yaml, start: [x, y, yaw], size: [w, h], description: "..."}
/// `map` is relative to MAPS_DIR unless absolute. Throws InputError naming the file and the entry
/// for a missing or unreadable file, invalid YAML, an empty list, a missing, unknown or mistyped
/// key, a non-finite start, a non-positive size, a duplicate name or a map file that does not
/// exist.
std::vector<EnvironmentInfo> loadEnvironmentList(const std::string& maps_dir);

/// As loadEnvironmentList, from YAML text; `source` names the text in messages and map paths are
/// resolved against maps_dir.
std::vector<EnvironmentInfo> parseEnvironmentList(const std::string& yaml_text,
                                                  std::string_view source,
                                                  const std::string& maps_dir);

/// A bench's list of maps (`gvdx bench --maps FILE.yaml`, docs/bench.md): entries as in
/// envs.yaml, where `size` may be left out (0 x 0: the bench takes it from the map) and
/// `config` names a configuration file for that map's runs. `map` and `config` are relative to
/// the list's folder unless absolute. Throws InputError as loadEnvironmentList does, and for a
/// `config` file that does not exist.
std::vector<EnvironmentInfo> loadMapList(const std::string& list_file);

/// As loadMapList, from YAML text; paths are resolved against base_dir.
std::vector<EnvironmentInfo> parseMapList(const std::string& yaml_text, std::string_view source,
                                          const std::string& base_dir);

/// The environment called `name`; throws InputError listing the known names when there is none.
const EnvironmentInfo& findEnvironment(const std::vector<EnvironmentInfo>& envs,
                                       std::string_view name);

/// Where the built-in maps live: $GVDX_MAPS_DIR when set and non-empty, else the source tree's
/// maps/ directory as configured at build time.
std::string defaultMapsDirectory();

/// The ground truth chosen by environment name or map file, with its default start pose.
struct MapChoice {
  OccupancyGrid grid;
  std::string map_file;
  std::optional<std::string> env;
  Pose2 default_start;
};

/// Exactly one of env and map_file may be non-empty; both empty: the default environment.
/// Maps with more than max_cells cells are refused (InputError) before they are read.
MapChoice chooseMap(const std::string& env, const std::string& map_file,
                    std::size_t max_cells = 100'000'000);

}  // namespace gvdx
