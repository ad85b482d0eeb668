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

#include "gvdx/bench/seeding.h"
#include "gvdx/common/error.h"
#include "gvdx/explore/registry.h"
#include "gvdx/io/config.h"
#include "gvdx/io/environments.h"
#include "gvdx/io/map_io.h"
#include "gvdx/io/run_record.h"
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
  run.wall_s = r.at("wall_s").get<double>();
}

// A finished run's record read back for resume; false when it is missing, broken or belongs to
// another run or configuration.
bool readBack(const fs::path& dir, const BenchMap& map, BenchRun& run,
              const std::string& config_hash, bool deterministic) {
  const fs::path file = dir / "result.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return false;
  try {
    std::ifstream in(file);
    const nlohmann::json r = nlohmann::json::parse(in);
    if (r.value("schema", "") != kRunSchema || r.value("preset", "") != run.method ||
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
  run.wall_s = r.wall_s;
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

std::string runLogLine(const BenchRun& r) {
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

}  // namespace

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

Benchmark::Benchmark(BenchOptions options, RunConfig config)
    : options_(std::move(options)), config_(std::move(config)) {
  if (options_.trials < 1)
    throw InputError("--trials " + std::to_string(options_.trials) + ": must be at least 1");
  if (options_.trials > 10000)
    throw InputError("--trials " + std::to_string(options_.trials) + ": at most 10000");
  if (options_.jobs < 0)
    throw InputError("--jobs " + std::to_string(options_.jobs) + ": must be at least 1");
  if (options_.jobs == 0) options_.jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  if (options_.planning.pairs < 0)
    throw InputError("--planning-pairs " + std::to_string(options_.planning.pairs) +
                     ": must be at least 0 (0: no planning experiment)");
  if (options_.planning.pairs > 1000)
    throw InputError("--planning-pairs " + std::to_string(options_.planning.pairs) +
                     ": at most 1000");
  for (int s : options_.planning.rrt_samples)
    if (s < 1) throw InputError("planning: Informed RRT* samples must be at least 1");
  config_hash_ = gvdx::configHash(configToJson(config_));

  // Methods: given ones must all exist; the default list is whatever is registered.
  if (options_.methods.empty()) {
    methods_ = defaultBenchMethods();
  } else {
    methods_ = splitNames(options_.methods, "--methods");
    for (const std::string& m : methods_) {
      const auto& known = explorerNames();
      if (std::find(known.begin(), known.end(), m) == known.end()) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        throw InputError("--methods: unknown method '" + m + "' (known: " + list + ")");
      }
    }
  }
  if (methods_.empty()) throw InputError("--methods: no exploration method is registered");

  // Maps: built-in environments or every *.yaml of a folder.
  if (!options_.maps_dir.empty()) {
    if (!options_.envs.empty()) throw InputError("--envs and --maps exclude each other");
    const fs::path dir(options_.maps_dir);
    std::error_code ec;
    if (!fs::exists(dir, ec)) throw InputError("--maps " + options_.maps_dir + ": no such folder");
    if (!fs::is_directory(dir, ec))
      throw InputError("--maps " + options_.maps_dir + ": not a folder");
    std::vector<fs::path> files;
    fs::directory_iterator it(dir, ec);
    if (ec)
      throw InputError("--maps " + options_.maps_dir + ": cannot read the folder: " + ec.message());
    for (; it != fs::directory_iterator(); it.increment(ec)) {
      if (ec)
        throw InputError("--maps " + options_.maps_dir +
                         ": cannot read the folder: " + ec.message());
      if (it->path().extension() == ".yaml") files.push_back(it->path());
    }
    if (ec)
      throw InputError("--maps " + options_.maps_dir + ": cannot read the folder: " + ec.message());
    if (files.empty()) throw InputError("--maps " + options_.maps_dir + ": contains no *.yaml map");
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      BenchMap m;
      m.name = f.stem().string();
      m.map_file = f.string();
      try {
        m.choice = chooseMap("", m.map_file, std::size_t(config_.sim.max_map_cells));
        m.width_m = m.choice.grid.geometry().widthMetres();
        m.height_m = m.choice.grid.geometry().heightMetres();
      } catch (const std::exception& e) {
        m.load_error = e.what();
      }
      maps_.push_back(std::move(m));
    }
  } else {
    const auto envs = loadEnvironmentList(defaultMapsDirectory());
    std::vector<std::string> names;
    if (options_.envs.empty() || (options_.envs.size() == 1 && options_.envs[0] == "all")) {
      for (const auto& e : envs) names.push_back(e.name);
    } else {
      names = splitNames(options_.envs, "--envs");
      for (const std::string& n : names) {
        try {
          findEnvironment(envs, n);
        } catch (const InputError& e) {
          throw InputError(std::string("--envs: ") + e.what());
        }
      }
    }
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
        limits.max_cells = std::size_t(config_.sim.max_map_cells);
        m.choice.grid = loadMap(info.map_file, limits).grid;
        m.choice.map_file = info.map_file;
        m.choice.env = info.name;
        m.choice.default_start = info.start;
      } catch (const std::exception& e) {
        m.load_error = e.what();
      }
      maps_.push_back(std::move(m));
    }
  }
  for (BenchMap& m : maps_) {
    if (!m.load_error.empty()) continue;
    try {
      m.starts =
          trialStarts(m.choice.grid, m.choice.default_start, m.name, options_.seed, options_.trials,
                      options_.start_clearance_m, config_.nav, config_.robot);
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

BenchResults Benchmark::run(const std::function<void(const BenchProgress&)>& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  BenchResults results;
  results.options = options_;
  results.methods = methods_;
  results.maps = maps_;
  nlohmann::json config_json = configToJson(config_);
  results.header = benchHeader(options_, methods_, maps_, config_json, config_hash_);
  const fs::path out = options_.out_dir;
  const bool writing = !options_.out_dir.empty();

  // The plan, in output order.
  for (const BenchMap& m : maps_)
    for (const std::string& method : methods_)
      for (int k = 0; k < options_.trials; ++k) {
        BenchRun r;
        r.map = m.name;
        r.method = method;
        r.trial = k;
        r.seed = options_.seed + std::uint64_t(k);
        if (std::size_t(k) < m.starts.size()) r.start = m.starts[std::size_t(k)];
        results.runs.push_back(std::move(r));
      }

  std::mutex log_mutex;
  std::ofstream log;
  if (writing) {
    log.open(out / "bench.log");
    log << "# gvdx bench log\n";
    for (const auto& [key, value] : results.header.items())
      if (key != "config" && key != "maps") log << "# " << key << ": " << value.dump() << "\n";
    log << "# maps:";
    for (const BenchMap& m : maps_) log << " " << m.name;
    log << "\n# config: " << config_json.dump() << "\n";
    log.flush();
  }

  // Tasks: reference tours first, then runs, biggest maps first (better balance across threads).
  struct Task {
    int map;
    int run;  ///< -1: the map's reference tour, -2: its planning experiment
    std::size_t cells;
  };
  constexpr int kReferenceTask = -1, kPlanningTask = -2;
  std::vector<Task> tasks;
  for (std::size_t i = 0; i < maps_.size(); ++i)
    if (options_.reference_tour && maps_[i].load_error.empty())
      tasks.push_back({int(i), kReferenceTask, maps_[i].choice.grid.geometry().cellCount()});
  std::vector<Task> run_tasks;
  for (std::size_t r = 0; r < results.runs.size(); ++r) {
    const std::size_t m = r / (methods_.size() * std::size_t(options_.trials));
    run_tasks.push_back({int(m), int(r), maps_[m].choice.grid.geometry().cellCount()});
  }
  std::stable_sort(tasks.begin(), tasks.end(),
                   [](const Task& a, const Task& b) { return a.cells > b.cells; });
  std::stable_sort(run_tasks.begin(), run_tasks.end(),
                   [](const Task& a, const Task& b) { return a.cells > b.cells; });
  // Planning experiments spread evenly among the runs: OMPL queries are serialised
  // (informed_rrt.h), so two planning tasks side by side would leave a thread waiting.
  std::vector<Task> planning_tasks;
  for (std::size_t i = 0; i < maps_.size(); ++i) {
    if (options_.planning.pairs <= 0) break;
    if (maps_[i].load_error.empty())
      planning_tasks.push_back(
          {int(i), kPlanningTask, maps_[i].choice.grid.geometry().cellCount()});
    else
      results.maps[i].planning =
          planningErrorRows(maps_[i].name, options_.planning, maps_[i].load_error);
  }
  std::stable_sort(planning_tasks.begin(), planning_tasks.end(),
                   [](const Task& a, const Task& b) { return a.cells > b.cells; });
  const std::size_t stride =
      planning_tasks.empty() ? 0
                             : std::max<std::size_t>(1, run_tasks.size() / planning_tasks.size());
  for (std::size_t i = 0, p = 0; i < run_tasks.size() || p < planning_tasks.size(); ++i) {
    if (p < planning_tasks.size() && (i >= run_tasks.size() || i % stride == 0))
      tasks.push_back(planning_tasks[p++]);
    if (i < run_tasks.size()) tasks.push_back(run_tasks[i]);
  }

  BenchProgress state;
  state.total = int(results.runs.size());
  int executed = 0;
  double eta_base = 0.0, eta_time = 0.0;  // the ETA at the last completion, and when
  std::atomic<std::size_t> next{0};

  auto doRun = [&](const Task& task) {
    const BenchMap& map = maps_[std::size_t(task.map)];
    BenchRun& run = results.runs[std::size_t(task.run)];
    const fs::path dir = out / benchRunDir(run.map, run.method, run.trial);
    if (!map.load_error.empty()) {
      run.termination = "error";
      run.error = map.load_error;
    } else if (!(writing && options_.resume &&
                 readBack(dir, map, run, config_hash_, options_.deterministic))) {
      try {
        ExplorationRequest req;
        req.method = run.method;
        req.start = run.start;
        req.seed = run.seed;
        req.deterministic = options_.deterministic;
        req.gvdx_version = options_.gvdx_version;
        if (writing) {
          std::error_code ec;
          fs::remove(dir / "result.json", ec);  // a stale record of another configuration
          fs::remove(dir / "error.txt", ec);
          req.out_dir = dir.string();
        }
        fillFromResult(run, runExplorationOn(map.choice, req, config_).result);
      } catch (const std::exception& e) {
        run.termination = "error";
        run.error = e.what();
        if (run.error.empty()) run.error = "unknown error";
      } catch (...) {
        run.termination = "error";
        run.error = "unknown error";
      }
    }
    if (!run.ok() && writing) {
      std::error_code ec;
      fs::create_directories(dir, ec);
      std::ofstream(dir / "error.txt") << run.error << "\n";
    }
    std::lock_guard lock(log_mutex);
    ++state.done;
    state.resumed += run.resumed;
    state.errors += !run.ok();
    executed += !run.resumed && map.load_error.empty();
    state.elapsed_s = elapsed();
    state.eta_s = executed > 0 ? state.elapsed_s / executed * (state.total - state.done) : 0.0;
    eta_base = state.eta_s;
    eta_time = state.elapsed_s;
    state.last = &run;
    if (writing) {
      log << "[" << state.done << "/" << state.total << "] " << runLogLine(run) << "\n";
      log.flush();
    }
    if (progress) progress(state);
  };

  // A map's planning experiment: read back planning/MAP.json when it matches, else run and write
  // it (last and atomically, as result.json).
  auto doPlanning = [&](const Task& task) {
    BenchMap& map = results.maps[std::size_t(task.map)];
    const nlohmann::json key = {{"schema", "gvdx.bench.planning/1"},
                                {"name", map.name},
                                {"map", map.map_file},
                                {"seed", options_.seed},
                                {"pairs", options_.planning.pairs},
                                {"planners", planningPlanners(options_.planning)},
                                {"clearance_m", options_.planning.clearance_m},
                                {"min_distance_fraction", options_.planning.min_distance_fraction},
                                {"build_repeats", options_.planning.build_repeats},
                                {"config_hash", config_hash_}};
    const fs::path file = out / "planning" / (safeFileName(map.name) + ".json");
    std::optional<PlanningMapResult> back;
    std::string write_error;
    if (writing && options_.resume) {
      try {
        std::ifstream in(file);
        if (in) back = planningFromRecord(nlohmann::json::parse(in), key);
      } catch (const std::exception&) {
        back.reset();  // unparsable: rerun
      }
    }
    if (back) {
      map.planning = std::move(*back);
    } else {
      try {
        map.planning = runPlanningMap(map.choice.grid, map.choice.default_start.position(),
                                      map.name, options_.seed, config_, options_.planning);
      } catch (const std::exception& e) {
        map.planning = planningErrorRows(map.name, options_.planning, e.what());
      }
      if (writing) {
        std::error_code ec;
        fs::create_directories(file.parent_path(), ec);
        const std::string tmp = file.string() + ".tmp";
        try {
          writeTextFile(tmp, planningRecordJson(key, map.planning).dump(2) + "\n");
          fs::rename(tmp, file, ec);
        } catch (const std::exception& e) {
          write_error = e.what();  // the rows still reach planning.csv; only resume loses them
        }
      }
    }
    std::lock_guard lock(log_mutex);
    if (writing) {
      int ok = 0, errors = 0;
      for (const PlanningRow& r : map.planning.rows) ok += r.success, errors += !r.ok();
      log << "# planning " << map.name << ": " << map.planning.rows.size() << " queries, " << ok
          << " found a path, " << errors << " errors" << (map.planning.resumed ? " (resumed)" : "")
          << "\n";
      if (!write_error.empty()) log << "# planning " << map.name << ": " << write_error << "\n";
      log.flush();
    }
  };

  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= tasks.size()) return;
      const Task& task = tasks[i];
      if (task.run >= 0) {
        doRun(task);
        continue;
      }
      if (task.run == kPlanningTask) {
        doPlanning(task);
        continue;
      }
      BenchMap& map = results.maps[std::size_t(task.map)];
      try {
        map.reference =
            referenceTour(map.choice.grid, map.choice.default_start, config_, options_.reference);
      } catch (const std::exception& e) {
        std::lock_guard lock(log_mutex);
        if (writing) log << "# reference tour of " << map.name << " failed: " << e.what() << "\n";
      }
    }
  };
  if (progress) progress(state);  // 0 of N: the terminal shows the bench has started
  const int threads = std::max(1, std::min<int>(options_.jobs, int(tasks.size())));
  std::vector<std::thread> pool;
  std::atomic<int> running{threads};
  std::condition_variable finished;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      worker();
      std::lock_guard lock(log_mutex);
      --running;
      finished.notify_all();
    });
  // The calling thread only reports: a heartbeat every second, so that the elapsed time and
  // ETA move on a terminal while long runs are still going.
  {
    std::unique_lock lock(log_mutex);
    while (running > 0) {
      finished.wait_for(lock, std::chrono::seconds(1));
      if (running > 0 && progress) {
        state.elapsed_s = elapsed();
        state.eta_s = std::max(0.0, eta_base - (state.elapsed_s - eta_time));
        state.last = nullptr;
        progress(state);
      }
    }
  }
  for (auto& t : pool) t.join();

  results.wall_s = elapsed();
  if (writing) {
    log << "# done: " << state.done << " runs (" << state.resumed << " resumed, " << state.errors
        << " errors) in " << results.wall_s << " s\n";
  }
  return results;
}

}  // namespace gvdx
