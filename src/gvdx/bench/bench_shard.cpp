#include "gvdx/bench/bench_shard.h"

#include <algorithm>
#include <filesystem>

#include "gvdx/common/error.h"
#include "gvdx/io/config.h"

namespace gvdx {
namespace fs = std::filesystem;

namespace {

constexpr const char* kShardSchema = "gvdx.bench.shard/1";

// What every shard of one bench must agree on; the merge rebuilds the bench from it.
nlohmann::json benchIdentity(const BenchResults& r, const RunConfig& config) {
  const BenchOptions& o = r.options;
  RunConfig copy = config;
  return {{"gvdx_version", o.gvdx_version},
          {"git_revision", o.git_revision},
          {"envs", o.envs},
          {"maps_dir", o.maps_dir},
          {"methods", r.methods},
          {"trials", o.trials},
          {"seed", o.seed},
          {"deterministic", o.deterministic},
          {"reference_tour", o.reference_tour},
          {"start_clearance_m", o.start_clearance_m},
          {"planning",
           {{"pairs", o.planning.pairs},
            {"rrt_pairs", o.planning.rrt_pairs},
            {"rrt_samples", o.planning.rrt_samples},
            {"clearance_m", o.planning.clearance_m},
            {"min_distance_fraction", o.planning.min_distance_fraction},
            {"build_repeats", o.planning.build_repeats}}},
          {"shards", o.shard.count},
          {"config_hash", r.header.at("config_hash")},
          {"config_yaml", configToYaml(copy)}};
}

BenchOptions optionsFromIdentity(const nlohmann::json& b) {
  BenchOptions o;
  o.gvdx_version = b.at("gvdx_version").get<std::string>();
  o.git_revision = b.at("git_revision").get<std::string>();
  o.envs = b.at("envs").get<std::vector<std::string>>();
  o.maps_dir = b.at("maps_dir").get<std::string>();
  o.methods = b.at("methods").get<std::vector<std::string>>();
  o.trials = b.at("trials").get<int>();
  o.seed = b.at("seed").get<std::uint64_t>();
  o.deterministic = b.at("deterministic").get<bool>();
  o.reference_tour = b.at("reference_tour").get<bool>();
  o.start_clearance_m = b.at("start_clearance_m").get<double>();
  const nlohmann::json& p = b.at("planning");
  o.planning.pairs = p.at("pairs").get<int>();
  o.planning.rrt_pairs = p.at("rrt_pairs").get<int>();
  o.planning.rrt_samples = p.at("rrt_samples").get<std::vector<int>>();
  o.planning.clearance_m = p.at("clearance_m").get<double>();
  o.planning.min_distance_fraction = p.at("min_distance_fraction").get<double>();
  o.planning.build_repeats = p.at("build_repeats").get<int>();
  return o;
}

// One shard record, checked against the first one read (first: null when it is the first).
BenchShardFolder readShard(const std::string& dir, const fs::path& file,
                           const nlohmann::json& first) {
  const nlohmann::json m = readJsonFile(file.string());
  const std::string name = file.string();
  if (!m.is_object() || m.value("schema", "") != kShardSchema || !m.contains("bench") ||
      !m.contains("shard") || !m.contains("runs"))
    throw InputError(name + ": not a gvdx bench shard record (" + kShardSchema + ")");
  BenchShardFolder f{dir, parseShard(m["shard"].get<std::string>()), m};
  if (file.filename() != f.shard.fileStem() + ".json")
    throw InputError(name + ": the record says shard " + f.shard.text());
  if (!first.is_null() && m["bench"] != first["bench"])
    throw InputError(name +
                     ": a shard of another bench (options, configuration, number of "
                     "shards or gvdx build differ from " +
                     first["dir"].get<std::string>() + ")");
  return f;
}

}  // namespace

nlohmann::json benchShardManifest(const BenchResults& r, const RunConfig& config,
                                  const nlohmann::json& extra) {
  nlohmann::json runs = nlohmann::json::array();
  for (const BenchRun& run : r.runs)
    runs.push_back({{"dir", benchRunDir(run.map, run.method, run.trial)},
                    {"termination", run.termination},
                    {"error", run.error},
                    {"resumed", run.resumed}});
  nlohmann::json maps = nlohmann::json::array();
  for (std::size_t i = 0; i < r.maps.size(); ++i)
    if (r.options.shard.owns(i))
      maps.push_back({{"name", r.maps[i].name}, {"planning_resumed", r.maps[i].planning.resumed}});
  nlohmann::json j = {{"schema", kShardSchema},
                      {"shard", r.options.shard.text()},
                      {"bench", benchIdentity(r, config)},
                      {"command", r.header.value("command", "")},
                      {"host", r.header.value("host", "")},
                      {"date_utc", r.header.value("date_utc", "")},
                      {"jobs", r.options.jobs},
                      {"wall_s", r.wall_s},
                      {"runs", runs},
                      {"maps", maps}};
  for (const auto& [k, v] : extra.items()) j[k] = v;
  return j;
}

void writeBenchShard(const BenchResults& r, const RunConfig& config, const nlohmann::json& extra) {
  if (r.options.out_dir.empty()) return;
  writeFileAtomically(r.options.out_dir + "/" + r.options.shard.fileStem() + ".json",
                      benchShardManifest(r, config, extra).dump(1) + "\n");
}

BenchShardSet readBenchShards(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("bench merge: no shard folder given");
  BenchShardSet set;
  nlohmann::json first;
  for (const std::string& dir : dirs)
    for (const fs::path& file : shardRecordFiles(dir, "shard-")) {
      BenchShardFolder f = readShard(dir, file, first);
      if (first.is_null()) first = {{"bench", f.manifest["bench"]}, {"dir", dir}};
      for (const BenchShardFolder& seen : set.shards)
        if (seen.shard.index == f.shard.index)
          throw InputError("shard " + f.shard.text() + " is in both " + seen.dir + " and " + dir +
                           ": give the merge one of them");
      set.shards.push_back(std::move(f));
    }
  std::sort(set.shards.begin(), set.shards.end(),
            [](const auto& a, const auto& b) { return a.shard.index < b.shard.index; });
  const nlohmann::json& bench = first["bench"];
  const std::string source =
      set.shards.front().dir + "/" + set.shards.front().shard.fileStem() + ".json";
  try {
    set.options = optionsFromIdentity(bench);
  } catch (const std::exception& e) {
    throw InputError(source + ": a broken shard record: " + e.what());
  }
  set.count = set.shards.front().shard.count;
  applyConfigYaml(set.config, bench.at("config_yaml").get<std::string>(), source);
  if (configHash(configToJson(set.config)) != bench.at("config_hash").get<std::string>())
    throw InputError(source + ": its configuration does not read back to its hash");
  for (const BenchShardFolder& f : set.shards)  // the most threads any shard's timings shared
    set.options.jobs = std::max(set.options.jobs, f.manifest.value("jobs", 1));
  return set;
}

nlohmann::json mergedShardHeader(const BenchShardSet& set) {
  double cpu_s = 0.0, peak_rss_mb = 0.0;
  nlohmann::json shards = nlohmann::json::array();
  for (const BenchShardFolder& f : set.shards) {
    const nlohmann::json& m = f.manifest;
    cpu_s += m.value("cpu_s", 0.0);
    peak_rss_mb = std::max(peak_rss_mb, m.value("peak_rss_mb", 0.0));
    shards.push_back({{"shard", f.shard.text()},
                      {"dir", f.dir},
                      {"host", m.value("host", "")},
                      {"date_utc", m.value("date_utc", "")},
                      {"command", m.value("command", "")},
                      {"wall_s", m.value("wall_s", 0.0)}});
  }
  return {{"cpu_s", cpu_s}, {"peak_rss_mb", peak_rss_mb}, {"shards", shards}};
}

}  // namespace gvdx
