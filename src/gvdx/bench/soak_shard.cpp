#include "gvdx/bench/soak_shard.h"

#include <algorithm>

#include "gvdx/common/error.h"
#include "gvdx/explore/registry.h"

namespace gvdx {

nlohmann::json soakShardJson(const SoakReport& report, const std::string& config_hash) {
  nlohmann::json j = soakJson(report);
  j["config_hash"] = config_hash;
  return j;
}

namespace {

// What the shards of one soak agree on: the options but the worker threads, and the
// configuration.
nlohmann::json soakIdentity(const nlohmann::json& record) {
  nlohmann::json id = record.at("options");
  id.erase("jobs");
  id.erase("shard");
  id["shards"] = parseShard(record.at("options").at("shard").get<std::string>()).count;
  id["config_hash"] = record.at("config_hash");
  return id;
}

struct SoakShardRecord {
  std::string file;
  Shard shard;
  SoakReport report;
  nlohmann::json identity;
};

SoakShardRecord readSoakShard(const std::filesystem::path& path) {
  SoakShardRecord r{path.string(), {}, {}, {}};
  const nlohmann::json j = readJsonFile(r.file);
  try {
    r.identity = soakIdentity(j);
    r.report = soakReportFromJson(j);
  } catch (const std::exception& e) {
    throw InputError(r.file + ": not a gvdx soak shard record: " + e.what());
  }
  r.shard = r.report.options.shard;
  if (path.filename() != "soak-" + r.shard.fileStem() + ".json")
    throw InputError(r.file + ": the record says shard " + r.shard.text());
  return r;
}

}  // namespace

SoakMerge mergeSoakShards(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("soak merge: no shard folder given");
  std::vector<SoakShardRecord> shards;
  for (const std::string& dir : dirs)
    for (const auto& path : shardRecordFiles(dir, "soak-shard-")) {
      SoakShardRecord r = readSoakShard(path);
      for (const SoakShardRecord& seen : shards) {
        if (seen.identity != r.identity)
          throw InputError(r.file +
                           ": a shard of another soak (options, configuration or number "
                           "of shards differ from " +
                           seen.file + ")");
        if (seen.shard.index == r.shard.index)
          throw InputError("shard " + r.shard.text() + " is in both " + seen.file + " and " +
                           r.file + ": give the merge one of them");
      }
      shards.push_back(std::move(r));
    }
  SoakMerge out;
  out.report.options = shards.front().report.options;
  out.report.options.shard = {};
  const int count = shards.front().shard.count;
  for (int k = 0; k < count; ++k) {
    const auto it = std::find_if(shards.begin(), shards.end(),
                                 [&](const SoakShardRecord& s) { return s.shard.index == k; });
    if (it == shards.end()) {
      const Shard missing{k, count};
      out.problems.push_back("shard " + missing.text() + " missing (no soak-" + missing.fileStem() +
                             ".json in the folders given)");
    }
  }
  const SoakOptions& o = out.report.options;
  out.report.planned_runs = o.maps * o.seeds * int(o.sensors.size()) *
                            int(o.methods.empty() ? explorerNames().size() : o.methods.size());
  for (SoakShardRecord& s : shards) {
    SoakReport& r = s.report;
    out.report.budget_hit = out.report.budget_hit || r.budget_hit;
    out.report.wall_s = std::max(out.report.wall_s, r.wall_s);  // the shards ran side by side
    for (SoakRun& run : r.runs) out.report.runs.push_back(std::move(run));
  }
  std::sort(out.report.runs.begin(), out.report.runs.end(),
            [](const SoakRun& a, const SoakRun& b) { return a.index < b.index; });
  return out;
}

}  // namespace gvdx
