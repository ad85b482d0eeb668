// Benchmark::merge: a sharded bench read back from its shards' folders (bench_shard.h).

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "gvdx/bench/bench_shard.h"
#include "gvdx/bench/benchmark.h"

namespace gvdx {
namespace fs = std::filesystem;

namespace {

// The shard record's entry for a run folder; null when the shard does not list it.
const nlohmann::json* shardEntry(const BenchShardFolder& f, const std::string& dir) {
  for (const nlohmann::json& e : f.manifest["runs"])
    if (e.value("dir", "") == dir) return &e;
  return nullptr;
}

std::string missingShard(std::size_t index, int count) {
  const Shard s{int(index), count};
  return "shard " + s.text() + " missing (no " + s.fileStem() + ".json in the folders given)";
}

void markError(BenchRun& run, const std::string& error) {
  run.termination = "error";
  run.error = error;
}

bool sameFolder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

}  // namespace

// A run of the whole bench from its shard (owner; null: the shard is missing).
void Benchmark::mergeRun(BenchRun& run, const BenchMap& map, const BenchShardFolder* owner,
                         std::size_t shard, int count) const {
  const std::string dir = benchRunDir(run.map, run.method, run.trial);
  if (!map.load_error.empty()) return markError(run, map.load_error);
  if (!owner) return markError(run, "not run: " + missingShard(shard, count));
  const std::string where = "shard " + owner->shard.text() + ": " + owner->dir + "/" + dir;
  const nlohmann::json* entry = shardEntry(*owner, dir);
  if (!entry) return markError(run, where + ": not in the shard's record");
  if (!entry->value("error", "").empty()) return markError(run, entry->value("error", ""));
  if (!readBenchRun(owner->dir + "/" + dir, map, run, runConfigHash(map, run.method),
                    options_.deterministic))
    return markError(run, where + "/result.json: missing, broken or not this bench's run");
  run.resumed = entry->value("resumed", false);  // as the shard reported it, not the merge
}

// A map's planning experiment and reference tour from its owner (null: the shard is missing),
// whatever is missing named in problems.
void Benchmark::mergeMap(BenchMap& map, const BenchShardFolder* owner, const std::string& missing,
                         std::vector<std::string>& problems) const {
  const std::string file = safeFileName(map.name) + ".json";
  if (options_.planning.pairs > 0) {
    std::optional<PlanningMapResult> back;
    if (map.load_error.empty() && owner)
      back = planningFromRecord(readJsonFile(owner->dir + "/planning/" + file),
                                benchPlanningKey(options_, map, map.config_hash));
    if (back) {
      map.planning = std::move(*back);
      map.planning.resumed = false;
      for (const nlohmann::json& m : owner->manifest["maps"])
        if (m.value("name", "") == map.name)
          map.planning.resumed = m.value("planning_resumed", false);
    } else {
      const std::string error = !map.load_error.empty() ? map.load_error
                                : !owner
                                    ? "not run: " + missing
                                    : "shard " + owner->shard.text() + ": " + owner->dir +
                                          "/planning/" + file + ": missing or not this bench's";
      map.planning = planningErrorRows(map.name, options_.planning, error);
    }
  }
  if (!options_.reference_tour || !map.load_error.empty() || !owner) return;
  const std::string path = owner->dir + "/reference/" + file;
  const auto record =
      referenceFromRecord(readJsonFile(path), benchReferenceKey(options_, map, map.config_hash));
  if (!record)
    problems.push_back("reference tour of " + map.name + ": " + path +
                       ": missing or not this bench's");
  else
    map.reference = record->tour;  // a tour that failed stays off the tables, as unsharded
}

// Copies what the merge read into out_dir, so that it holds the whole bench as an unsharded
// one would (and can be merged or resumed again); error rows get their error.txt.
void Benchmark::copyFromShard(const BenchResults& results,
                              const std::vector<BenchShardFolder>& shards) const {
  const fs::path out = options_.out_dir;
  const int count = shards.front().shard.count;
  std::vector<const BenchShardFolder*> owner(std::size_t(count), nullptr);
  for (const BenchShardFolder& f : shards) owner[std::size_t(f.shard.index)] = &f;
  auto copy = [&](const BenchShardFolder* from, const std::string& rel) {
    if (!from || sameFolder(from->dir, out)) return;
    std::error_code ec;
    if (!fs::exists(fs::path(from->dir) / rel, ec)) return;
    fs::create_directories((out / rel).parent_path(), ec);
    fs::copy(fs::path(from->dir) / rel, out / rel,
             fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec) throw std::runtime_error((out / rel).string() + ": cannot copy: " + ec.message());
  };
  for (std::size_t i = 0; i < results.runs.size(); ++i) {
    const BenchRun& run = results.runs[i];
    const std::string rel = benchRunDir(run.map, run.method, run.trial);
    if (run.ok()) copy(owner[i % std::size_t(count)], rel);
    if (run.ok()) continue;
    std::error_code ec;
    fs::create_directories(out / rel, ec);
    std::ofstream(out / rel / "error.txt") << run.error << "\n";
  }
  for (std::size_t m = 0; m < maps_.size(); ++m) {
    const std::string file = safeFileName(maps_[m].name) + ".json";
    copy(owner[m % std::size_t(count)], "planning/" + file);
    copy(owner[m % std::size_t(count)], "reference/" + file);
  }
  for (const BenchShardFolder& f : shards) {
    copy(&f, f.shard.fileStem() + ".json");
    copy(&f, "bench-" + f.shard.fileStem() + ".log");
  }
}

BenchResults Benchmark::merge(const std::vector<BenchShardFolder>& shards) {
  BenchResults results = startResults();
  const std::size_t count = shards.empty() ? 1 : std::size_t(shards.front().shard.count);
  std::vector<const BenchShardFolder*> owner(count, nullptr);
  for (const BenchShardFolder& f : shards) owner[std::size_t(f.shard.index)] = &f;
  for (std::size_t k = 0; k < count; ++k)
    if (!owner[k]) results.merge_problems.push_back(missingShard(k, int(count)));
  const std::size_t per_map = methods_.size() * std::size_t(options_.trials);
  for (std::size_t i = 0; i < results.runs.size(); ++i)
    mergeRun(results.runs[i], maps_[i / per_map], owner[i % count], i % count, int(count));
  for (std::size_t m = 0; m < results.maps.size(); ++m)
    mergeMap(results.maps[m], owner[m % count], missingShard(m % count, int(count)),
             results.merge_problems);
  for (const BenchShardFolder& f : shards)
    results.wall_s = std::max(results.wall_s, f.manifest.value("wall_s", 0.0));
  if (options_.out_dir.empty() || shards.empty()) return results;
  copyFromShard(results, shards);
  std::ofstream log(fs::path(options_.out_dir) / "bench.log");
  log << "# gvdx bench log (merged)\n";
  for (const auto& [key, value] : results.header.items())
    if (key != "config" && key != "maps") log << "# " << key << ": " << value.dump() << "\n";
  for (std::size_t i = 0; i < results.runs.size(); ++i)
    log << "[" << i + 1 << "/" << results.runs.size() << "] " << benchRunLogLine(results.runs[i])
        << "\n";
  for (const std::string& p : results.merge_problems) log << "# " << p << "\n";
  return results;
}

}  // namespace gvdx
