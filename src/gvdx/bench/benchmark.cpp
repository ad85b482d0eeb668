#include "gvdx/bench/benchmark.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numbers>
#include <set>
#include <sstream>
#include <thread>

#include "gvdx/bench/run_record.h"
#include "gvdx/bench/seeding.h"
#include "gvdx/common/error.h"
#include "gvdx/explore/registry.h"
#include "gvdx/io/config.h"
#include "gvdx/io/environments.h"
#include "gvdx/io/map_io.h"
#include "gvdx/ros2/run_recorder.h"
#include "gvdx/sim/coverage_bound.h"
#include "gvdx/sim/world.h"

namespace gvdx {
namespace fs = std::filesystem;

std::string safeFileName(std::string name) {
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  if (name.empty() || name == "." || name == "..") name = "_" + name;
  return name;
}

namespace {

std::string compilerName() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("g++ ") + __VERSION__;
#else
  return "unknown";
#endif
}

std::string hostName() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// The host's 1-minute load average when the bench starts: timings on a shared machine need it.
double loadAverage() {
  double load[1] = {0.0};
  return ::getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::optional<double> optionalNumber(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) return std::nullopt;
  return j[key].get<double>();
}

// Reads a CSV of numbers with a header line; rows of the wrong width are skipped.
std::vector<std::vector<double>> readNumberCsv(const fs::path& path, std::size_t width) {
  std::vector<std::vector<double>> rows;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string part;
    while (std::getline(s, part, ',')) {
      char* end = nullptr;
      const double v = std::strtod(part.c_str(), &end);
      if (end == part.c_str()) break;
      row.push_back(v);
    }
    if (row.size() == width) rows.push_back(std::move(row));
  }
  return rows;
}

void fillFromRecord(BenchRun& run, const nlohmann::json& r) {
  run.termination = r.at("termination").get<std::string>();
  run.time_s = r.at("time_s").get<double>();
  run.path_m = r.at("path_m").get<double>();
  run.coverage = r.at("coverage").get<double>();
  run.known_coverage = r.at("known_coverage").get<double>();
  run.t90_s = optionalNumber(r, "t90_s");
  run.t95_s = optionalNumber(r, "t95_s");
  run.t99_s = optionalNumber(r, "t99_s");
  run.decisions = r.at("decisions").get<int>();
  run.goals_failed = r.at("goals_failed").get<int>();
  run.collisions = r.at("collisions").get<int>();
  run.robot_collisions = r.value("robot_collisions", 0);
  if (const auto robots = r.find("robots"); robots != r.end() && robots->is_array()) {
    double swept = 0.0;
    for (const auto& robot : *robots) swept += robot.at("coverage").get<double>();
    run.overlap = swept - run.coverage;
  }
  run.wall_s = r.at("wall_s").get<double>();
  if (const auto profile = r.find("profile_ms"); profile != r.end() && profile->is_object()) {
    const nlohmann::json decision = profile->value("decision", nlohmann::json::object());
    if (decision.value("count", 0) > 0)
      run.decision_median_ms = decision.at("median").get<double>();
  }
}

void fillFromResult(BenchRun& run, const RunResult& r) {
  run.termination = r.termination;
  run.time_s = r.time_s;
  run.path_m = r.path_m;
  run.coverage = r.coverage;
  run.known_coverage = r.known_coverage;
  run.t90_s = r.t90_s;
  run.t95_s = r.t95_s;
  run.t99_s = r.t99_s;
  run.decisions = r.decisions;
  run.goals_failed = r.goals_failed;
  run.collisions = r.collisions;
  run.robot_collisions = r.robot_collisions;
  if (!r.robots.empty()) {
    double swept = 0.0;
    for (const RobotResult& robot : r.robots) swept += robot.swept_coverage;
    run.overlap = swept - r.coverage;
  }
  run.wall_s = r.wall_s;
  // summarize(), as result.json's profile_ms has it, so a resumed run reads back the same value.
  if (const auto it = r.profile.stages().find("decision");
      it != r.profile.stages().end() && !it->second.empty())
    run.decision_median_ms = summarize(it->second).median;
  run.curves = r.curves;
  run.trajectory = r.trajectory;
}

std::vector<std::string> splitNames(const std::vector<std::string>& names, const char* what) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const std::string& n : names) {
    if (n.empty()) throw InputError(std::string(what) + ": an empty name");
    if (!seen.insert(n).second)
      throw InputError(std::string(what) + ": '" + n + "' is listed twice");
    out.push_back(n);
  }
  return out;
}

}  // namespace

bool readBenchRun(const std::string& dir_name, const BenchMap& map, BenchRun& run,
                  const std::string& config_hash, bool deterministic) {
  const fs::path dir = dir_name;
  const fs::path file = dir / "result.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return false;
  try {
    std::ifstream in(file);
    const nlohmann::json r = nlohmann::json::parse(in);
    if (r.value("schema", "") != kRunSchema ||
        r.value("preset", "") != parseTeamMethod(run.method).preset ||
        r.value("map", "") != map.map_file || r.at("seed").get<std::uint64_t>() != run.seed ||
        r.at("deterministic").get<bool>() != deterministic || !r.contains("config") ||
        configHash(r["config"]) != config_hash)
      return false;
    const auto& s = r.at("start");
    if (!run.start || s.size() != 3 || std::abs(s[0].get<double>() - run.start->x) > 1e-9 ||
        std::abs(s[1].get<double>() - run.start->y) > 1e-9 ||
        std::abs(s[2].get<double>() - run.start->yaw) > 1e-9)
      return false;
    fillFromRecord(run, r);
  } catch (const std::exception&) {
    return false;
  }
  for (const auto& row : readNumberCsv(dir / "curves.csv", 4))
    run.curves.push_back({row[0], row[1], row[2], row[3]});
  for (const auto& row : readNumberCsv(dir / "trajectory.csv", 3))
    run.trajectory.push_back({row[0], row[1], row[2]});
  run.resumed = true;
  return true;
}

nlohmann::json benchReferenceKey(const BenchOptions& o, const BenchMap& map,
                                 const std::string& config_hash) {
  return {{"schema", "gvdx.bench.reference/1"},
          {"name", map.name},
          {"map", map.map_file},
          {"spacing_m", o.reference.spacing_m},
          {"coverage_target", o.reference.coverage_target},
          {"max_candidates", o.reference.max_candidates},
          {"rays", o.reference.rays},
          {"config_hash", config_hash}};
}

nlohmann::json referenceRecordJson(const nlohmann::json& key, const ReferenceRecord& record) {
  nlohmann::json j = {{"key", key}, {"error", record.error}};
  if (!record.tour) return j;
  const ReferenceTour& t = *record.tour;
  auto points = [](const std::vector<Point2>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (Point2 p : v) a.push_back({p.x, p.y});
    return a;
  };
  j["tour"] = {{"length_m", t.length_m},
               {"covered", t.covered},
               {"seeable", t.seeable},
               {"wall_s", t.wall_s},
               {"viewpoints", points(t.viewpoints)},
               {"path", points(t.path)}};
  return j;
}

std::optional<ReferenceRecord> referenceFromRecord(const nlohmann::json& record,
                                                   const nlohmann::json& key) {
  try {
    if (!record.is_object() || record.at("key") != key) return std::nullopt;
    ReferenceRecord out;
    out.error = record.at("error").get<std::string>();
    if (!record.contains("tour")) return out;
    const nlohmann::json& t = record["tour"];
    auto points = [](const nlohmann::json& a) {
      std::vector<Point2> v;
      for (const auto& p : a) v.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
      return v;
    };
    out.tour = ReferenceTour{t.at("length_m").get<double>(), points(t.at("viewpoints")),
                             points(t.at("path")),           t.at("covered").get<double>(),
                             t.at("seeable").get<double>(),  t.at("wall_s").get<double>()};
    return out;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string benchRunLogLine(const BenchRun& r) {
  char buf[512];
  if (!r.ok()) {
    std::snprintf(buf, sizeof buf, "%s %s trial %d seed %llu: error: %s", r.map.c_str(),
                  r.method.c_str(), r.trial, static_cast<unsigned long long>(r.seed),
                  r.error.c_str());
  } else {
    std::snprintf(
        buf, sizeof buf,
        "%s %s trial %d seed %llu: %s time %.1f s path %.1f m coverage %.3f wall %.2f s%s",
        r.map.c_str(), r.method.c_str(), r.trial, static_cast<unsigned long long>(r.seed),
        r.termination.c_str(), r.time_s, r.path_m, r.coverage, r.wall_s,
        r.resumed ? " (resumed)" : "");
  }
  return buf;
}

std::vector<std::string> defaultBenchMethods() {
  std::vector<std::string> out;
  const auto& known = explorerNames();
  for (const char* m : {"gvd", "rrt", "nearest", "greedy", "mexplore"})
    if (std::find(known.begin(), known.end(), m) != known.end()) out.push_back(m);
  return out;
}

std::string configHash(const nlohmann::json& config) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(config.dump())));
  return buf;
}

std::string benchRunDir(const std::string& map, const std::string& method, int trial) {
  return "runs/" + safeFileName(map) + "/" + safeFileName(method) + "/trial-" +
         std::to_string(trial);
}

std::string benchStartText(Pose2 start) {
  char text[96];
  std::snprintf(text, sizeof text, "%.3f %.3f %.4f", start.x, start.y, start.yaw);
  return text;
}

std::vector<Pose2> trialStarts(const OccupancyGrid& truth, Pose2 default_start,
                               const std::string& map_name, std::uint64_t seed, int trials,
                               double clearance_m, const NavOptions& nav,
                               const RobotOptions& robot) {
  std::vector<Pose2> starts;
  if (trials <= 0) return starts;
  starts.push_back(default_start);
  if (trials == 1) return starts;
  World world(truth);
  const GridGeometry& g = truth.geometry();
  world.setCoverageStart(default_start.position());
  const double min_cells = clearance_m / g.resolution();
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < g.cellCount(); ++i)
    if (world.countsForCoverage(i) && world.clearanceCells(g.cellAt(i)) >= min_cells)
      candidates.push_back(i);
  // A draw the robot cannot drive to from the default start (a closet behind a gap narrower
  // than the planner lets it pass: every method ended such a trial at once, p2_25min's trial 4 at
  // coverage 0.066) is drawn again. Drawing again, rather than dropping those cells from the
  // candidates, keeps every start that was already reachable where it was.
  const std::vector<std::uint8_t> reached =
      robotReach(world, default_start.position(), nav, robot).reached;
  constexpr int kMaxDraws = 1000;
  const std::uint64_t base = seed ^ fnv1a(map_name);
  for (int k = 1; k < trials; ++k) {
    std::uint64_t state = base + 0x632BE59BD9B4E019ull * std::uint64_t(k);
    std::optional<std::size_t> drawn;
    for (int n = 0; n < kMaxDraws && !drawn && !candidates.empty(); ++n) {
      const std::size_t i = candidates[splitMix64(state) % candidates.size()];
      if (reached[i]) drawn = i;
    }
    if (!drawn) {
      starts.push_back(default_start);  // nowhere roomy and reachable: the default start
      continue;
    }
    const std::size_t i = *drawn;
    const double yaw = (double(splitMix64(state) >> 11) * 0x1.0p-53 * 2.0 - 1.0) * std::numbers::pi;
    // Rounded to what benchStartText prints: a start 1 ulp off makes a different run.
    const Point2 p = g.centerOf(g.cellAt(i));
    // (k / 10^n is the double nearest to the decimal, as parsing the printed text gives.)
    auto rounded = [](double v, double per_unit) { return std::round(v * per_unit) / per_unit; };
    starts.push_back({rounded(p.x, 1e3), rounded(p.y, 1e3), rounded(yaw, 1e4)});
  }
  return starts;
}

nlohmann::json benchHeader(const BenchOptions& o, const std::vector<std::string>& methods,
                           const std::vector<BenchMap>& maps, const nlohmann::json& config,
                           const std::string& config_hash) {
  nlohmann::json map_list = nlohmann::json::array();
  for (const BenchMap& m : maps) {
    nlohmann::json starts = nlohmann::json::array();
    for (const Pose2& s : m.starts) starts.push_back({s.x, s.y, s.yaw});
    map_list.push_back({{"name", m.name},
                        {"map", m.map_file},
                        {"env", m.env ? nlohmann::json(*m.env) : nlohmann::json(nullptr)},
                        {"size_m", {m.width_m, m.height_m}},
                        {"config", m.config_file},
                        {"robot_radius_m", m.config.robot.radius_m},
                        {"starts", starts},
                        {"load_error", m.load_error}});
  }
  return {{"schema", "gvdx.bench/1"},
          {"gvdx_version", o.gvdx_version},
          {"git_revision", o.git_revision},
          {"compiler", compilerName()},
          {"host", hostName()},
          {"date_utc", utcNow()},
          {"load_average", loadAverage()},
          {"command", o.command_line},
          {"seed", o.seed},
          {"seed_rule",
           "run seed = seed + trial; trial 0 starts at the default start, trial k at "
           "a seeded random reachable free cell (start_clearance_m)"},
          {"trials", o.trials},
          {"jobs", o.jobs},
          {"deterministic", o.deterministic},
          {"start_clearance_m", o.start_clearance_m},
          {"methods", methods},
          {"planning",
           {{"pairs", o.planning.pairs},
            {"rrt_pairs", o.planning.rrt_pairs},
            {"planners",
             o.planning.pairs > 0 ? planningPlanners(o.planning) : std::vector<std::string>{}},
            {"rrt_samples", o.planning.rrt_samples},
            {"clearance_m", o.planning.clearance_m},
            {"min_distance_fraction", o.planning.min_distance_fraction},
            {"build_repeats", o.planning.build_repeats},
            {"seed_rule",
             "pair k: start and goal drawn with SplitMix64 on seed ^ fnv1a(\"planning:\" + map) "
             "and k among cells reachable for the robot with clearance_m; Informed RRT* seed = "
             "seed + k"}}},
          {"maps", map_list},
          {"config_hash", config_hash},
          {"config", config}};
}

int BenchResults::errors() const {
  return int(std::count_if(runs.begin(), runs.end(), [](const BenchRun& r) { return !r.ok(); }));
}

std::vector<PlanningRow> BenchResults::planningRows() const {
  std::vector<PlanningRow> out;
  for (const BenchMap& m : maps)
    out.insert(out.end(), m.planning.rows.begin(), m.planning.rows.end());
  return out;
}

int BenchResults::planningErrors() const {
  int n = 0;
  for (const BenchMap& m : maps)
    for (const PlanningRow& r : m.planning.rows) n += !r.ok();
  return n;
}

namespace {

// Every option a bench checks before it loads anything; an InputError names the option.
void checkBenchOptions(BenchOptions& o) {
  if (o.trials < 1)
    throw InputError("--trials " + std::to_string(o.trials) + ": must be at least 1");
  if (o.trials > 10000)
    throw InputError("--trials " + std::to_string(o.trials) + ": at most 10000");
  if (o.jobs < 0) throw InputError("--jobs " + std::to_string(o.jobs) + ": must be at least 1");
  if (o.jobs == 0) o.jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  if (o.planning.pairs < 0)
    throw InputError("--planning-pairs " + std::to_string(o.planning.pairs) +
                     ": must be at least 0 (0: no planning experiment)");
  if (o.planning.pairs > 1000)
    throw InputError("--planning-pairs " + std::to_string(o.planning.pairs) + ": at most 1000");
  if (o.planning.rrt_pairs < 0)
    throw InputError("planning: rrt_pairs " + std::to_string(o.planning.rrt_pairs) +
                     ": must be at least 0");
  for (int s : o.planning.rrt_samples)
    if (s < 1) throw InputError("planning: Informed RRT* samples must be at least 1");
  if (o.shard.on() &&
      (o.shard.count > kMaxShards || o.shard.index < 0 || o.shard.index >= o.shard.count))
    throw InputError("--shard " + o.shard.text() +
                     ": want 0 <= K < N <= " + std::to_string(kMaxShards));
}

// Given methods must all exist; the default list is whatever is registered.
std::vector<std::string> benchMethods(const std::vector<std::string>& given,
                                      const std::vector<int>& robots) {
  std::vector<std::string> methods =
      given.empty() ? defaultBenchMethods() : splitNames(given, "--methods");
  const auto& known = explorerNames();
  for (const std::string& label : methods)
    if (const std::string m = parseTeamMethod(label).preset;
        std::find(known.begin(), known.end(), m) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("--methods: unknown method '" + m + "' (known: " + list + ")");
    }
  if (methods.empty()) throw InputError("--methods: no exploration method is registered");
  return teamMethods(methods, robots);
}

// Every *.yaml of the --maps folder, sorted; a map that fails to load is a load_error.
std::vector<BenchMap> folderMaps(const std::string& folder, const RunConfig& config) {
  const fs::path dir(folder);
  std::error_code ec;
  if (!fs::exists(dir, ec))
    throw InputError("--maps " + folder + ": no such folder or list of maps");
  if (!fs::is_directory(dir, ec)) throw InputError("--maps " + folder + ": not a folder");
  const auto unreadable = [&] {
    return InputError("--maps " + folder + ": cannot read the folder: " + ec.message());
  };
  std::vector<fs::path> files;
  fs::directory_iterator it(dir, ec);
  if (ec) throw unreadable();
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) throw unreadable();
    if (it->path().extension() == ".yaml") files.push_back(it->path());
  }
  if (ec) throw unreadable();
  if (files.empty()) throw InputError("--maps " + folder + ": contains no *.yaml map");
  std::sort(files.begin(), files.end());
  std::vector<BenchMap> maps;
  for (const fs::path& f : files) {
    BenchMap m;
    m.name = f.stem().string();
    m.map_file = f.string();
    try {
      m.choice = chooseMap("", m.map_file, std::size_t(config.sim.max_map_cells));
      m.width_m = m.choice.grid.geometry().widthMetres();
      m.height_m = m.choice.grid.geometry().heightMetres();
    } catch (const std::exception& e) {
      m.load_error = e.what();
    }
    maps.push_back(std::move(m));
  }
  return maps;
}

// The maps of a list file (loadMapList): each with its start and, where the list gives one, its
// configuration file applied on top of the bench's; a map that fails to load is a load_error.
std::vector<BenchMap> listMaps(const std::string& list_file, const RunConfig& config) {
  std::vector<EnvironmentInfo> entries;
  try {
    entries = loadMapList(list_file);
  } catch (const InputError& e) {
    throw InputError(std::string("--maps: ") + e.what());
  }
  std::vector<BenchMap> maps;
  for (const EnvironmentInfo& info : entries) {
    BenchMap m;
    m.name = info.name;
    m.map_file = info.map_file;
    m.config_file = info.config_file;
    m.config = config;
    try {
      if (!m.config_file.empty()) applyConfigFile(m.config, m.config_file);
      MapLoadLimits limits;
      limits.max_cells = std::size_t(m.config.sim.max_map_cells);
      m.choice.grid = loadMap(info.map_file, limits).grid;
      m.choice.map_file = info.map_file;
      m.choice.default_start = info.start;
      const bool sized = info.width_m > 0.0;
      m.width_m = sized ? info.width_m : m.choice.grid.geometry().widthMetres();
      m.height_m = sized ? info.height_m : m.choice.grid.geometry().heightMetres();
    } catch (const std::exception& e) {
      m.load_error = e.what();
    }
    maps.push_back(std::move(m));
  }
  return maps;
}

// A folder of maps or a list file.
std::vector<BenchMap> givenMaps(const std::string& maps, const RunConfig& config) {
  std::error_code ec;
  if (fs::is_regular_file(maps, ec)) {
    if (fs::path(maps).extension() != ".yaml")
      throw InputError("--maps " + maps + ": not a folder or a .yaml list of maps");
    return listMaps(maps, config);
  }
  return folderMaps(maps, config);
}

// The built-in environments named (empty or "all": every one); an unknown name is an
// InputError naming --envs.
std::vector<BenchMap> environmentMaps(const std::vector<std::string>& given,
                                      const RunConfig& config) {
  const auto envs = loadEnvironmentList(defaultMapsDirectory());
  std::vector<std::string> names;
  if (given.empty() || (given.size() == 1 && given[0] == "all")) {
    for (const auto& e : envs) names.push_back(e.name);
  } else {
    names = splitNames(given, "--envs");
    for (const std::string& n : names) {
      try {
        findEnvironment(envs, n);
      } catch (const InputError& e) {
        throw InputError(std::string("--envs: ") + e.what());
      }
    }
  }
  std::vector<BenchMap> maps;
  for (const std::string& n : names) {
    const EnvironmentInfo& info = findEnvironment(envs, n);
    BenchMap m;
    m.name = info.name;
    m.env = info.name;
    m.map_file = info.map_file;
    m.width_m = info.width_m;
    m.height_m = info.height_m;
    try {
      MapLoadLimits limits;
      limits.max_cells = std::size_t(config.sim.max_map_cells);
      m.choice.grid = loadMap(info.map_file, limits).grid;
      m.choice.map_file = info.map_file;
      m.choice.env = info.name;
      m.choice.default_start = info.start;
    } catch (const std::exception& e) {
      m.load_error = e.what();
    }
    maps.push_back(std::move(m));
  }
  return maps;
}

}  // namespace

Benchmark::Benchmark(BenchOptions options, RunConfig config)
    : options_(std::move(options)), config_(std::move(config)) {
  checkBenchOptions(options_);
  config_hash_ = gvdx::configHash(configToJson(config_));
  methods_ = benchMethods(options_.methods, options_.robots);
  if (!options_.maps_dir.empty() && !options_.envs.empty())
    throw InputError("--envs and --maps exclude each other");
  maps_ = options_.maps_dir.empty() ? environmentMaps(options_.envs, config_)
                                    : givenMaps(options_.maps_dir, config_);
  for (BenchMap& m : maps_) {
    if (m.config_file.empty()) m.config = config_;
    m.config_hash = m.config_file.empty() ? config_hash_ : gvdx::configHash(configToJson(m.config));
    if (!m.load_error.empty()) continue;
    try {
      m.starts =
          trialStarts(m.choice.grid, m.choice.default_start, m.name, options_.seed, options_.trials,
                      options_.start_clearance_m, m.config.nav, m.config.robot);
    } catch (const std::exception& e) {
      m.load_error = e.what();
    }
  }
  if (!options_.out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(options_.out_dir, ec);
    if (ec || !fs::is_directory(options_.out_dir))
      throw InputError("--out " + options_.out_dir + ": cannot create the output folder" +
                       (ec ? ": " + ec.message() : std::string()));
  }
}

int Benchmark::totalRuns() const {
  return int(maps_.size() * methods_.size()) * options_.trials;
}

// What one run() shares among its workers; everything mutable is under log_mutex.
struct Benchmark::RunState {
  BenchResults results;
  std::vector<int> run_map;  ///< the map index of each of results.runs
  fs::path out;
  bool writing = false;
  std::chrono::steady_clock::time_point wall_start = std::chrono::steady_clock::now();
  std::function<void(const BenchProgress&)> progress;
  std::mutex log_mutex;
  std::ofstream log;
  BenchProgress state;
  int executed = 0;
  double eta_base = 0.0, eta_time = 0.0;  ///< the ETA at the last completion, and when
  std::atomic<std::size_t> next{0};
  std::vector<Task> tasks;
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  }
};

// The results before anything ran: options, header and the plan (map, method, trial order),
// only this shard's runs when sharded.
BenchResults Benchmark::startResults() {
  BenchResults results;
  results.options = options_;
  results.methods = methods_;
  results.maps = maps_;
  results.header = benchHeader(options_, methods_, maps_, configToJson(config_), config_hash_);
  std::size_t plan_index = 0;
  for (const BenchMap& m : maps_)
    for (const std::string& method : methods_)
      for (int k = 0; k < options_.trials; ++k, ++plan_index) {
        if (!options_.shard.owns(plan_index)) continue;
        BenchRun r;
        r.map = m.name;
        r.method = method;
        r.trial = k;
        r.seed = options_.seed + std::uint64_t(k);
        if (std::size_t(k) < m.starts.size()) r.start = m.starts[std::size_t(k)];
        results.runs.push_back(std::move(r));
      }
  return results;
}

// bench.log, or a shard's own bench-shard-K-of-N.log: shards sharing a folder keep their logs.
void Benchmark::openLog(RunState& s) const {
  const std::string name =
      options_.shard.on() ? "bench-" + options_.shard.fileStem() + ".log" : "bench.log";
  s.log.open(s.out / name);
  s.log << "# gvdx bench log\n";
  for (const auto& [key, value] : s.results.header.items())
    if (key != "config" && key != "maps") s.log << "# " << key << ": " << value.dump() << "\n";
  if (options_.shard.on()) s.log << "# shard: " << options_.shard.text() << "\n";
  s.log << "# maps:";
  for (const BenchMap& m : maps_) s.log << " " << m.name;
  s.log << "\n# config: " << s.results.header["config"].dump() << "\n";
  s.log.flush();
}

// Reference tours first, then runs, biggest maps first (longest-processing-time order balances
// the threads), with the planning experiments spread evenly among the runs: OMPL queries are
// serialised (informed_rrt.h), so two planning tasks side by side would leave a thread waiting.
std::vector<Benchmark::Task> Benchmark::schedule(RunState& s) const {
  auto cells = [&](std::size_t m) { return maps_[m].choice.grid.geometry().cellCount(); };
  auto biggestFirst = [](std::vector<Task>& v) {
    std::stable_sort(v.begin(), v.end(),
                     [](const Task& a, const Task& b) { return a.cells > b.cells; });
  };
  std::vector<Task> tasks, run_tasks, planning_tasks;
  for (std::size_t i = 0; i < maps_.size(); ++i)
    if (options_.reference_tour && maps_[i].load_error.empty() && ownsMap(i))
      tasks.push_back({int(i), kReferenceTask, cells(i)});
  for (std::size_t r = 0; r < s.results.runs.size(); ++r)
    run_tasks.push_back({s.run_map[r], int(r), cells(std::size_t(s.run_map[r]))});
  for (std::size_t i = 0; i < maps_.size() && options_.planning.pairs > 0; ++i) {
    if (!ownsMap(i)) continue;
    if (maps_[i].load_error.empty())
      planning_tasks.push_back({int(i), kPlanningTask, cells(i)});
    else
      s.results.maps[i].planning =
          planningErrorRows(maps_[i].name, options_.planning, maps_[i].load_error);
  }
  biggestFirst(tasks);
  biggestFirst(run_tasks);
  biggestFirst(planning_tasks);
  const std::size_t stride =
      planning_tasks.empty() ? 0
                             : std::max<std::size_t>(1, run_tasks.size() / planning_tasks.size());
  for (std::size_t i = 0, p = 0; i < run_tasks.size() || p < planning_tasks.size(); ++i) {
    if (p < planning_tasks.size() && (i >= run_tasks.size() || i % stride == 0))
      tasks.push_back(planning_tasks[p++]);
    if (i < run_tasks.size()) tasks.push_back(run_tasks[i]);
  }
  return tasks;
}

namespace {

RunConfig teamConfig(RunConfig config, const std::string& label) {
  config.sim.robots = parseTeamMethod(label).robots;
  return config;
}

// Runs one exploration into run (its outputs into dir when writing); an exception is an error
// row.
void explore(const BenchMap& map, BenchRun& run, const fs::path& dir, bool writing,
             const BenchOptions& options, const RunConfig& config) {
  try {
    ExplorationRequest req;
    req.method = parseTeamMethod(run.method).preset;
    req.start = run.start;
    req.seed = run.seed;
    req.deterministic = options.deterministic;
    req.gvdx_version = options.gvdx_version;
    if (writing) {
      std::error_code ec;
      fs::remove(dir / "result.json", ec);  // a stale record of another configuration
      fs::remove(dir / "error.txt", ec);
      req.out_dir = dir.string();
    }
    std::optional<RunRecorder> recorder;
    if (writing && options.record) {
      fs::create_directories(dir);
      recorder.emplace((dir / "run.mcap").string());
      req.on_step = recorder->observer();
    }
    fillFromResult(run, runExplorationOn(map.choice, req, teamConfig(config, run.method)).result);
    if (recorder) recorder->close();
  } catch (const std::exception& e) {
    run.termination = "error";
    run.error = e.what();
    if (run.error.empty()) run.error = "unknown error";
  } catch (...) {
    run.termination = "error";
    run.error = "unknown error";
  }
}

}  // namespace

std::string Benchmark::runConfigHash(const BenchMap& map, const std::string& label) const {
  return parseTeamMethod(label).robots == 1 ? map.config_hash : [&] {
    RunConfig team = teamConfig(map.config, label);
    return gvdx::configHash(configToJson(team));
  }();
}

void Benchmark::runOne(RunState& s, const Task& task) {
  const BenchMap& map = maps_[std::size_t(task.map)];
  BenchRun& run = s.results.runs[std::size_t(task.run)];
  const fs::path dir = s.out / benchRunDir(run.map, run.method, run.trial);
  if (!map.load_error.empty()) {
    run.termination = "error";
    run.error = map.load_error;
  } else if (!(s.writing && options_.resume &&
               readBenchRun(dir.string(), map, run, runConfigHash(map, run.method),
                            options_.deterministic))) {
    explore(map, run, dir, s.writing, options_, map.config);
  }
  if (!run.ok() && s.writing) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    std::ofstream(dir / "error.txt") << run.error << "\n";
  }
  report(s, run, !run.resumed && map.load_error.empty());
}

// Counts a finished run (ran: it was explored, not read back), logs it and tells the progress
// callback.
void Benchmark::report(RunState& s, const BenchRun& run, bool ran) {
  std::lock_guard lock(s.log_mutex);
  BenchProgress& state = s.state;
  s.executed += ran;
  ++state.done;
  state.resumed += run.resumed;
  state.errors += !run.ok();
  state.elapsed_s = s.elapsed();
  state.eta_s = s.executed > 0 ? state.elapsed_s / s.executed * (state.total - state.done) : 0.0;
  s.eta_base = state.eta_s;
  s.eta_time = state.elapsed_s;
  state.last = &run;
  if (s.writing) {
    s.log << "[" << state.done << "/" << state.total << "] " << benchRunLogLine(run) << "\n";
    s.log.flush();
  }
  if (s.progress) s.progress(state);
}

nlohmann::json benchPlanningKey(const BenchOptions& o, const BenchMap& map,
                                const std::string& config_hash) {
  return {{"schema", "gvdx.bench.planning/1"},
          {"name", map.name},
          {"map", map.map_file},
          {"seed", o.seed},
          {"pairs", o.planning.pairs},
          {"rrt_pairs", o.planning.rrt_pairs},
          {"planners", planningPlanners(o.planning)},
          {"clearance_m", o.planning.clearance_m},
          {"min_distance_fraction", o.planning.min_distance_fraction},
          {"build_repeats", o.planning.build_repeats},
          {"config_hash", config_hash}};
}

// A map's planning experiment: read back planning/MAP.json when it matches, else run and write
// it (last and atomically, as result.json).
void Benchmark::planOne(RunState& s, const Task& task) {
  BenchMap& map = s.results.maps[std::size_t(task.map)];
  const nlohmann::json key = benchPlanningKey(options_, map, map.config_hash);
  const fs::path file = s.out / "planning" / (safeFileName(map.name) + ".json");
  std::optional<PlanningMapResult> back;
  std::string write_error;
  if (s.writing && options_.resume) {
    const nlohmann::json record = readJsonFile(file.string());
    if (!record.is_null()) back = planningFromRecord(record, key);
  }
  if (back) {
    map.planning = std::move(*back);
  } else {
    try {
      map.planning = runPlanningMap(map.choice.grid, map.choice.default_start.position(), map.name,
                                    options_.seed, map.config, options_.planning);
    } catch (const std::exception& e) {
      map.planning = planningErrorRows(map.name, options_.planning, e.what());
    }
    if (s.writing) {
      std::error_code ec;
      fs::create_directories(file.parent_path(), ec);
      try {
        writeFileAtomically(file.string(), planningRecordJson(key, map.planning).dump(2) + "\n");
      } catch (const std::exception& e) {
        write_error = e.what();  // the rows still reach planning.csv; only resume loses them
      }
    }
  }
  std::lock_guard lock(s.log_mutex);
  if (!s.writing) return;
  int ok = 0, errors = 0;
  for (const PlanningRow& r : map.planning.rows) ok += r.success, errors += !r.ok();
  s.log << "# planning " << map.name << ": " << map.planning.rows.size() << " queries, " << ok
        << " found a path, " << errors << " errors" << (map.planning.resumed ? " (resumed)" : "")
        << "\n";
  if (!write_error.empty()) s.log << "# planning " << map.name << ": " << write_error << "\n";
  s.log.flush();
}

// A map's reference tour, written to reference/MAP.json (a failure too) for the merge of a
// sharded bench, which runs none.
void Benchmark::referenceOne(RunState& s, const Task& task) {
  BenchMap& map = s.results.maps[std::size_t(task.map)];
  ReferenceRecord record;
  try {
    record.tour =
        referenceTour(map.choice.grid, map.choice.default_start, map.config, options_.reference);
    map.reference = record.tour;
  } catch (const std::exception& e) {
    record.error = e.what();
  }
  std::string write_error;
  if (s.writing) {
    const fs::path file = s.out / "reference" / (safeFileName(map.name) + ".json");
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    try {
      const nlohmann::json key = benchReferenceKey(options_, map, map.config_hash);
      writeFileAtomically(file.string(), referenceRecordJson(key, record).dump(1) + "\n");
    } catch (const std::exception& e) {
      write_error = e.what();
    }
  }
  std::lock_guard lock(s.log_mutex);
  if (!s.writing) return;
  if (!record.error.empty())
    s.log << "# reference tour of " << map.name << " failed: " << record.error << "\n";
  if (!write_error.empty())
    s.log << "# reference tour of " << map.name << ": " << write_error << "\n";
}

void Benchmark::work(RunState& s) {
  for (;;) {
    const std::size_t i = s.next.fetch_add(1);
    if (i >= s.tasks.size()) return;
    const Task& task = s.tasks[i];
    if (task.run >= 0)
      runOne(s, task);
    else if (task.run == kPlanningTask)
      planOne(s, task);
    else
      referenceOne(s, task);
  }
}

BenchResults Benchmark::run(const std::function<void(const BenchProgress&)>& progress) {
  RunState s;
  s.results = startResults();
  s.out = options_.out_dir;
  s.writing = !options_.out_dir.empty();
  s.progress = progress;
  for (const BenchRun& r : s.results.runs)
    for (std::size_t m = 0; m < maps_.size(); ++m)
      if (maps_[m].name == r.map) s.run_map.push_back(int(m));
  if (s.writing) openLog(s);
  s.tasks = schedule(s);
  s.state.total = int(s.results.runs.size());
  if (progress) progress(s.state);  // 0 of N: the terminal shows the bench has started
  const int threads = std::max(1, std::min<int>(options_.jobs, int(s.tasks.size())));
  std::vector<std::thread> pool;
  int running = threads;
  std::condition_variable finished;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      work(s);
      std::lock_guard lock(s.log_mutex);
      --running;
      finished.notify_all();
    });
  // The calling thread only reports: a heartbeat every second, so that the elapsed time and
  // ETA move on a terminal while long runs are still going.
  {
    std::unique_lock lock(s.log_mutex);
    while (running > 0) {
      finished.wait_for(lock, std::chrono::seconds(1));
      if (running > 0 && progress) {
        s.state.elapsed_s = s.elapsed();
        s.state.eta_s = std::max(0.0, s.eta_base - (s.state.elapsed_s - s.eta_time));
        s.state.last = nullptr;
        progress(s.state);
      }
    }
  }
  for (auto& t : pool) t.join();
  s.results.wall_s = s.elapsed();
  if (s.writing)
    s.log << "# done: " << s.state.done << " runs (" << s.state.resumed << " resumed, "
          << s.state.errors << " errors) in " << s.results.wall_s << " s\n";
  return std::move(s.results);
}

}  // namespace gvdx
