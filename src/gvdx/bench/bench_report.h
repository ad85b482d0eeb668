#pragma once
// The reports of a bench: runs.csv, summary.json, table.md (the paper's Tables I and II),
// figures (the paper's Figs. 8, 9, 10 and coverage curves, PNG and SVG) and docs/results.md
// with the paper's own numbers side by side.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gvdx/bench/benchmark.h"

namespace gvdx {

/// The runs.csv columns, in order; wall_s is the only wall-clock column.
inline constexpr const char* kRunsCsvHeader =
    "env,method,trial,seed,start,termination,time_s,path_m,coverage,known_coverage,t90,t95,t99,"
    "decisions,"
    "goals_failed,collisions,wall_s,error";

/// One row per run, in plan order. start is "x y yaw"; t90/t95/t99 empty when never reached;
/// error CSV-quoted.
std::string runsCsv(const BenchResults& results);

/// The planning.csv columns (one row per map, pair and planner); time_ms and build_ms are the
/// only wall-clock columns. start and goal are "x y"; samples empty for gvd and astar.
inline constexpr const char* kPlanningCsvHeader =
    "env,pair,seed,start,goal,straight_m,planner,samples,success,length_m,time_ms,build_ms,"
    "via_free_space,error";

std::string planningCsv(const BenchResults& results);

/// One (map, planner) cell of the planning experiment.
struct PlanningCellStats {
  int queries = 0, errors = 0, successes = 0;
  std::optional<double> time_median_ms;   ///< over the queries that ran, failed ones included
  std::optional<double> length_mean_m;    ///< over the successes
  std::optional<double> length_over_gvd;  ///< mean of length / gvd's length on the same pair
  int compared = 0;                       ///< pairs both this planner and gvd solved
  std::optional<double> build_median_ms;  ///< gvd: the map's GVD build
};

PlanningCellStats planningStats(const BenchResults& results, const std::string& map,
                                const std::string& planner);

/// The planning experiment's section of table.md and docs/results.md (empty when it is off).
std::string planningMarkdown(const BenchResults& results, const char* heading);

/// Statistics of one (map, method) cell. The means are over the finished runs only: an early
/// stop, timeout or stuck run ends before the map is explored, so its time and path would
/// flatter the mean; those are counted by kind instead.
struct BenchCellStats {
  int runs = 0, errors = 0, finished = 0, early_stops = 0, timeouts = 0, stuck = 0;
  double time_mean = 0.0, time_std = 0.0, path_mean = 0.0, path_std = 0.0, coverage_mean = 0.0,
         known_coverage_mean = 0.0;
  std::optional<double> t90_mean, t95_mean, t99_mean;  ///< over the finished runs that reached it
  int t90_reached = 0, t95_reached = 0, t99_reached = 0;
  int failures() const { return runs - finished; }  ///< errors and unfinished runs
};

BenchCellStats cellStats(const BenchResults& results, const std::string& map,
                         const std::string& method);

/// The paper's percentage: how much less gvd needs than the method, (method - gvd) / method.
std::optional<double> improvementPct(double method_value, double gvd_value);

/// summary.json ("gvdx.bench/1"): header, reference tours, per-cell statistics, every run.
nlohmann::json benchSummaryJson(const BenchResults& results);

/// table.md: Table I (simulated environments) and Table II (env-a, env-b) layouts over every
/// method, then comparisons A and B (docs/bench.md) with 95 % intervals and paired differences.
std::string benchTableMarkdown(const BenchResults& results);

/// Writes the figures into dir (created); returns the file names written (relative to dir).
std::vector<std::string> writeBenchFigures(const BenchResults& results, const std::string& dir);

/// Writes runs.csv, summary.json, table.md, figures/ and runs.db (bench_db.h) into the bench's
/// out_dir.
void writeBenchReports(const BenchResults& results, const nlohmann::json& extra_header = {});

/// docs/results.md: the tables, the figures (copied to FILE's folder / FILE's stem /), and the
/// paper's Tables I and II improvements next to gvdx's, with the differences spelled out.
void writeResultsMarkdown(const BenchResults& results, const std::string& path,
                          const nlohmann::json& extra_header = {});

}  // namespace gvdx
