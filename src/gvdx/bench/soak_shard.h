#pragma once
// A sharded soak (`gvdx soak --shard K/N --out DIR`, shard.h) writes only
// soak-shard-K-of-N.json (its soak.json with the configuration's hash), so shards may share a
// folder; `gvdx soak merge OUT SHARD_DIR...` puts them together into the soak.json, soak.md,
// plans/ and rerun.sh the unsharded soak would have written.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gvdx/bench/soak.h"

namespace gvdx {

/// soak-shard-K-of-N.json: soakJson plus "config_hash" (the base configuration's).
nlohmann::json soakShardJson(const SoakReport& report, const std::string& config_hash);

struct SoakMerge {
  SoakReport report;                  ///< every shard's runs in plan order, unsharded options
  std::vector<std::string> problems;  ///< the shards missing, one line each
};

/// Reads every soak-shard-K-of-N.json of dirs. InputError (naming the file) for a folder that
/// is missing or holds none, a broken record, shards of different soaks (options but jobs,
/// configuration or N) or one shard found twice.
SoakMerge mergeSoakShards(const std::vector<std::string>& dirs);

}  // namespace gvdx
