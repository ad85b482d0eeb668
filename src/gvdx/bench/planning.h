#pragma once
// The bench's path-planning experiment, the paper's Fig. 6: on each map, the GVD is built once
// (its build time measured), then seeded start/goal pairs are planned by the GVD planner, grid
// A* through free space (the shortest-path reference) and OMPL's Informed RRT* with 2000 and 5000
// samples (gvdx/ompl/informed_rrt.h), every planner on the same pairs.
//
// Pairs (docs/bench.md): cells 4-connected to the map's default start through traversable cells
// (free, clearance >= the robot radius: what every planner may use), with clearance at least
// clearance_m. Pair k draws its start and then up to 32 goals from SplitMix64 on
// seed ^ fnv1a("planning:" + map name) and k, keeping the first goal at least
// min_distance_fraction of the candidates' bounding-box diagonal away (else the farthest drawn):
// it depends only on the seed, the map and k. Informed RRT* of pair k runs with seed + k.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {

struct PlanningOptions {
  /// Start/goal pairs per map; 0: no planning experiment.
  int pairs = 10;
  /// Informed RRT* iteration budgets, one planner each (the paper's 2000 and 5000).
  std::vector<int> rrt_samples = {2000, 5000};
  double clearance_m = 0.5;
  double min_distance_fraction = 0.25;
  /// GVD builds per map; build_ms is their median (the first build also pays for its memory).
  int build_repeats = 3;
};

struct PlanningPair {
  int index = 0;
  std::uint64_t seed = 0;  ///< Informed RRT*'s seed for this pair
  Point2 start, goal;
  double straight_m = 0.0;  ///< straight-line distance: a lower bound on every path
};

/// One row of planning.csv: one planner on one pair.
struct PlanningRow {
  std::string map;
  int pair = 0;
  std::optional<PlanningPair> query;  ///< absent when no pair could be drawn
  std::string planner;                ///< gvd | astar | informed-rrt-N
  int samples = 0;                    ///< Informed RRT*'s iterations; 0 for the others
  bool success = false;
  double length_m = 0.0;
  double time_ms = 0.0;            ///< the query's wall clock
  std::optional<double> build_ms;  ///< gvd rows: the map's GVD build (median)
  bool via_free_space = false;     ///< gvd rows: the planner's free-space fallback answered
  std::string error;               ///< non-empty: the query could not run
  bool ok() const { return error.empty(); }
};

/// The planners run on every pair, in row order: gvd, astar, then informed-rrt-N per budget
/// (left out when gvdx was built without OMPL).
std::vector<std::string> planningPlanners(const PlanningOptions& options);

/// Everything the planning experiment did on one map.
struct PlanningMapResult {
  std::vector<PlanningPair> pairs;
  std::vector<PlanningRow> rows;  ///< pair order, then planningPlanners() order
  std::optional<double> build_ms;
  bool resumed = false;
};

/// Builds the map's GVD (config.explorer.gvd.gvd, robot radius config.robot.radius_m), draws the
/// pairs and runs every planner on each. A map without a single roomy reachable cell gives
/// error rows, as does a query that throws.
PlanningMapResult runPlanningMap(const OccupancyGrid& truth, Point2 default_start,
                                 const std::string& map_name, std::uint64_t seed,
                                 const RunConfig& config, const PlanningOptions& options);

/// Error rows for every pair and planner of a map that cannot be planned on (failed to load).
PlanningMapResult planningErrorRows(const std::string& map_name, const PlanningOptions& options,
                                    const std::string& error);

/// planning/MAP.json: what identifies the map's experiment (key) and its results.
nlohmann::json planningRecordJson(const nlohmann::json& key, const PlanningMapResult& result);
/// The result in a record, when the record parses and its key equals `key`.
std::optional<PlanningMapResult> planningFromRecord(const nlohmann::json& record,
                                                    const nlohmann::json& key);

}  // namespace gvdx
