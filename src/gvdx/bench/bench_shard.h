#pragma once
// A sharded bench (`gvdx bench --shard K/N`, shard.h) and its merge (`gvdx bench merge OUT
// SHARD_DIR...`). Each shard writes, beside its run folders and planning/ and reference/
// records, shard-K-of-N.json: the bench it is a part of (options, resolved methods, the
// effective configuration and its hash, version and revision), where and how long it ran, and
// one entry per run it owns (its folder, termination, error). The merge reads every
// shard-*-of-*.json of the folders it is given, rebuilds the bench from them and reads each
// run back from its shard's folder (Benchmark::merge), so its reports are the unsharded
// bench's: the same rows in the same order from the same result.json files.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gvdx/bench/benchmark.h"

namespace gvdx {

/// shard-K-of-N.json of a shard's results; extra (peak_rss_mb, cpu_s) is added as it is.
nlohmann::json benchShardManifest(const BenchResults& results, const RunConfig& config,
                                  const nlohmann::json& extra = {});

/// Writes shard-K-of-N.json into the shard's out_dir, atomically and last: the merge takes a
/// shard whose record is missing for a shard that did not finish.
void writeBenchShard(const BenchResults& results, const RunConfig& config,
                     const nlohmann::json& extra = {});

/// The bench a set of shard folders makes up.
struct BenchShardSet {
  BenchOptions options;  ///< the shards' bench, unsharded, without out_dir and command line
  RunConfig config;
  int count = 0;                         ///< N
  std::vector<BenchShardFolder> shards;  ///< those found, by K
};

/// Reads every shard-K-of-N.json in dirs. InputError (naming the folder or file) for a folder
/// that is missing or holds no shard record, records of different benches (options,
/// configuration, N, gvdx version or revision) or one shard found twice. Missing shards are no
/// error here: Benchmark::merge names them.
BenchShardSet readBenchShards(const std::vector<std::string>& dirs);

/// The merged header's extras: cpu_s summed and peak_rss_mb the largest over the shards, and
/// "shards" (per shard: K/N, folder, host, date, command, wall_s).
nlohmann::json mergedShardHeader(const BenchShardSet& set);

}  // namespace gvdx
