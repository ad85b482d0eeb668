#pragma once
// Sharding a sweep (`gvdx bench --shard K/N`, `gvdx soak --shard K/N`): run i of the plan, in
// plan order and counted from 0, belongs to shard i mod N, so every run is in exactly one shard,
// the shards differ by at most one run, and each shard gets about the same share of every map
// (runs of one map are adjacent in plan order). K counts from 0, as Slurm's
// SLURM_ARRAY_TASK_ID of `--array=0-(N-1)` and Kubernetes' JOB_COMPLETION_INDEX do.

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gvdx {

struct Shard {
  int index = 0;
  int count = 0;  ///< 0: not sharded, every run is this process's
  bool on() const { return count > 0; }
  bool owns(std::size_t plan_index) const {
    return !on() || int(plan_index % std::size_t(count)) == index;
  }
  /// "K/N", as --shard takes it.
  std::string text() const;
  /// "shard-K-of-N": the stem of the shard's own files, so that shards can share a folder.
  std::string fileStem() const;
};

/// The most shards a sweep may have: more than a Slurm array allows by default (1001) and few
/// enough that a merge's listing of the missing ones stays readable.
inline constexpr int kMaxShards = 100000;

/// Parses "K/N" with 0 <= K < N <= kMaxShards; anything else is an InputError naming --shard.
Shard parseShard(const std::string& text);

/// The shard records PREFIXK-of-N.json in dir (prefix "shard-" for the bench, "soak-shard-" for
/// the soak), sorted. InputError naming the folder when it is missing, unreadable or holds none.
std::vector<std::filesystem::path> shardRecordFiles(const std::string& dir,
                                                    const std::string& prefix);

/// Writes text to path through path.tmp and a rename, so that a reader (the merge, a resume)
/// sees the whole file or none. Throws std::runtime_error naming the file.
void writeFileAtomically(const std::string& path, const std::string& text);

/// The JSON of a file; null when the file is missing or not JSON.
nlohmann::json readJsonFile(const std::string& path);

}  // namespace gvdx
