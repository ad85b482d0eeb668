#pragma once
// runs.db: a bench as an SQLite database in the schema of OMPL's benchmark databases (the
// tables ompl_benchmark_statistics.py creates and Planner Arena reads): experiments,
// plannerConfigs, enums, runs and progress. A map is an experiment, a method with the bench's
// configuration a planner config, each run a row of runs (its metrics as columns, docs/bench.md)
// and its coverage curve rows of progress, at the precision curves.csv holds.

#include <string>

#include "gvdx/bench/benchmark.h"

namespace gvdx {

/// The termination values of runs.status, as the enums table lists them (OMPL keeps a planner's
/// status as such an enum).
inline constexpr const char* kTerminationEnum[] = {"finished", "early_stop", "timeout", "stuck",
                                                   "error"};

/// Writes the results as path (replacing it, through path.tmp and a rename). Throws
/// std::runtime_error naming the file when SQLite fails.
void writeBenchDatabase(const BenchResults& results, const std::string& path);

}  // namespace gvdx
