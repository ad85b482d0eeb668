#include "gvdx/io/environments.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "gvdx/common/error.h"
#include "gvdx/grid/distance_transform.h"
#include "gvdx/io/map_io.h"

#ifndef GVDX_DEFAULT_MAPS_DIR
#define GVDX_DEFAULT_MAPS_DIR "maps"
#endif

namespace gvdx {
namespace {

namespace fs = std::filesystem;

class EntryReader {
 public:
  EntryReader(std::string_view source, std::size_t index) : source_(source), index_(index) {}

  void setName(const std::string& name) { name_ = name; }

  [[noreturn]] void fail(const std::string& problem) const {
    std::string where = std::string(source_) + ": entry " + std::to_string(index_ + 1);
    if (!name_.empty()) where += " (" + name_ + ")";
    throw InputError(where + ": " + problem);
  }

  YAML::Node require(const YAML::Node& entry, const char* key) const {
    YAML::Node n = entry[key];
    if (!n.IsDefined() || n.IsNull()) fail(std::string("missing key '") + key + "'");
    return n;
  }

  std::string string(const YAML::Node& entry, const char* key) const {
    YAML::Node n = require(entry, key);
    if (!n.IsScalar() || n.Scalar().empty())
      fail(std::string("'") + key + "' must be a non-empty string");
    return n.Scalar();
  }

  std::vector<double> numbers(const YAML::Node& entry, const char* key, std::size_t count,
                              const char* what) const {
    YAML::Node n = require(entry, key);
    if (!n.IsSequence() || n.size() != count)
      fail(std::string("'") + key + "' must be a list of " + std::to_string(count) + " numbers " +
           what);
    std::vector<double> out;
    for (const auto& item : n) {
      double v = 0.0;
      if (!item.IsScalar()) fail(std::string("'") + key + "' must hold numbers " + what);
      try {
        v = item.as<double>();
      } catch (const YAML::Exception&) {
        fail(std::string("'") + key + "' holds '" + item.Scalar() + "', not a number");
      }
      if (!std::isfinite(v))
        fail(std::string("'") + key + "' holds '" + item.Scalar() + "', not a finite number");
      out.push_back(v);
    }
    return out;
  }

 private:
  std::string_view source_;
  std::size_t index_;
  std::string name_;
};

// The registry (envs.yaml) and a bench's map list share one format; a list may also give each
// map a configuration file and may leave its size to the map.
enum class ListKind { registry, map_list };

const std::set<std::string>& knownKeys(ListKind kind) {
  static const std::set<std::string> registry{"name", "map", "start", "size", "description"};
  static const std::set<std::string> map_list{"name", "map",         "start",
                                              "size", "description", "config"};
  return kind == ListKind::registry ? registry : map_list;
}

std::string keyList(ListKind kind) {
  std::string out;
  for (const auto& k : knownKeys(kind)) out += (out.empty() ? "" : ", ") + k;
  return out;
}

fs::path resolvedFile(const fs::path& base, const std::string& name) {
  fs::path path(name);
  if (path.is_relative()) path = base / path;
  return path.lexically_normal();
}

// The optional `size` and `config` of an entry (size required in the registry).
void readSizeAndConfig(const YAML::Node& entry, const EntryReader& r, ListKind kind,
                       const fs::path& base, EnvironmentInfo& info) {
  if (kind == ListKind::registry || entry["size"].IsDefined()) {
    const auto size = r.numbers(entry, "size", 2, "[width, height] in metres");
    if (size[0] <= 0.0 || size[1] <= 0.0) r.fail("'size' must be positive");
    info.width_m = size[0];
    info.height_m = size[1];
  }
  if (!entry["config"].IsDefined()) return;
  const fs::path config = resolvedFile(base, r.string(entry, "config"));
  info.config_file = config.string();
  std::error_code ec;
  if (!fs::is_regular_file(config, ec))
    r.fail("config file '" + info.config_file + "' does not exist");
}

std::vector<EnvironmentInfo> parseEntries(const std::string& yaml_text, std::string_view source,
                                          const std::string& maps_dir, ListKind kind) {
  const std::string src(source);
  const std::string what = kind == ListKind::registry ? "list of environments" : "list of maps";
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(src + ": not valid YAML: " + e.what());
  }
  if (!doc.IsSequence())
    throw InputError(src + ": must be a " + what + " (- {name: ..., map: ..., ...})");
  if (doc.size() == 0) throw InputError(src + ": the " + what + " is empty");

  std::error_code ec;
  fs::path base = fs::absolute(fs::path(maps_dir.empty() ? "." : maps_dir), ec);
  if (ec) base = fs::path(maps_dir);

  std::vector<EnvironmentInfo> envs;
  std::set<std::string> names;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    const YAML::Node entry = doc[i];
    EntryReader r(source, i);
    if (!entry.IsMap()) r.fail("must be a mapping {name: ..., map: ..., start: ..., size: ...}");
    EnvironmentInfo info;
    info.name = r.string(entry, "name");
    r.setName(info.name);
    for (const auto& kv : entry) {
      std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
      if (!knownKeys(kind).count(key))
        r.fail("unknown key '" + key + "' (known: " + keyList(kind) + ")");
    }
    if (!names.insert(info.name).second) r.fail("duplicate name '" + info.name + "'");
    const std::string map = r.string(entry, "map");
    const auto start = r.numbers(entry, "start", 3, "[x, y, yaw]");
    info.start = {start[0], start[1], start[2]};
    readSizeAndConfig(entry, r, kind, base, info);
    if (entry["description"].IsDefined()) {
      if (!entry["description"].IsScalar()) r.fail("'description' must be a string");
      info.description = entry["description"].Scalar();
    }
    info.map_file = resolvedFile(base, map).string();
    if (!fs::is_regular_file(info.map_file, ec))
      r.fail("map file '" + info.map_file + "' does not exist");
    envs.push_back(std::move(info));
  }
  return envs;
}

std::string readListFile(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the " + what);
  return text.str();
}

}  // namespace

std::vector<EnvironmentInfo> parseEnvironmentList(const std::string& yaml_text,
                                                  std::string_view source,
                                                  const std::string& maps_dir) {
  return parseEntries(yaml_text, source, maps_dir, ListKind::registry);
}

std::vector<EnvironmentInfo> parseMapList(const std::string& yaml_text, std::string_view source,
                                          const std::string& base_dir) {
  return parseEntries(yaml_text, source, base_dir, ListKind::map_list);
}

std::vector<EnvironmentInfo> loadMapList(const std::string& list_file) {
  const std::string base = fs::path(list_file).parent_path().string();
  return parseMapList(readListFile(list_file, "list of maps"), list_file, base);
}

std::vector<EnvironmentInfo> loadEnvironmentList(const std::string& maps_dir) {
  const std::string path = (fs::path(maps_dir) / "envs.yaml").string();
  return parseEnvironmentList(readListFile(path, "list of environments"), path, maps_dir);
}

const EnvironmentInfo& findEnvironment(const std::vector<EnvironmentInfo>& envs,
                                       std::string_view name) {
  for (const auto& e : envs)
    if (e.name == name) return e;
  std::string known;
  for (const auto& e : envs) known += (known.empty() ? "" : ", ") + e.name;
  throw InputError("unknown environment '" + std::string(name) +
                   "' (known: " + (known.empty() ? std::string("none") : known) + ")");
}

std::string defaultMapsDirectory() {
  if (const char* env = std::getenv("GVDX_MAPS_DIR"); env && *env) return env;
  return GVDX_DEFAULT_MAPS_DIR;
}

MapChoice chooseMap(const std::string& env, const std::string& map_file, std::size_t max_cells) {
  MapLoadLimits limits;
  limits.max_cells = max_cells;
  if (!env.empty() && !map_file.empty()) throw InputError("--env and --map exclude each other");
  MapChoice choice;
  if (!map_file.empty()) {
    choice.grid = loadMap(map_file, limits).grid;
    choice.map_file = map_file;
    choice.default_start = largestClearancePose(choice.grid);
    return choice;
  }
  const auto envs = loadEnvironmentList(defaultMapsDirectory());
  const EnvironmentInfo& info = env.empty() ? envs.front() : findEnvironment(envs, env);
  choice.grid = loadMap(info.map_file, limits).grid;
  choice.map_file = info.map_file;
  choice.env = info.name;
  choice.default_start = info.start;
  return choice;
}

}  // namespace gvdx
