#pragma once
// The bench's path-planning experiment, the paper's Fig. 6: on each map, the GVD is built once
// (its build time measured), then seeded start/goal pairs are planned by the GVD planner and grid
// A* through free space (the shortest-path reference), and the first rrt_pairs of them by OMPL's
// Informed RRT* with 2000 and 5000 samples (gvdx/ompl/informed_rrt.h). `gvdx plan
// --random-pairs` draws and plans its pairs with the same functions.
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
#include "gvdx/gvd/planner.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {

struct PlanningOptions {
  /// Start/goal pairs per map (gvd and astar plan every one); 0: no planning experiment.
  int pairs = 100;
  /// Informed RRT* plans only the first rrt_pairs pairs (a query takes 100 to 300 ms).
  int rrt_pairs = 10;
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

/// The planners, in row order: gvd, astar, then informed-rrt-N per budget (left out when gvdx
/// was built without OMPL).
std::vector<std::string> planningPlanners(const PlanningOptions& options);
/// The planners that run on pair k: all of planningPlanners() for k < rrt_pairs, else gvd, astar.
std::vector<std::string> planningPlannersFor(const PlanningOptions& options, int pair);

/// The seeded pairs of a map (see the top of this file): among the traversable cells 4-connected
/// to `from` with clearance_m. Empty when `from` is not traversable.
std::vector<PlanningPair> drawPlanningPairs(const Gvd& gvd, const GvdPlanner& planner, Point2 from,
                                            const std::string& map_name, std::uint64_t seed,
                                            const PlanningOptions& options);
/// One planner (a planningPlanners() name) on one pair; an exception becomes the row's error.
PlanningRow planPair(const GvdPlanner& planner, const GridGeometry& geometry,
                     const std::string& map_name, const PlanningPair& pair,
                     const std::string& planner_name);

/// GVD path quality over a map's rows: the gvd row of each pair against its astar row.
struct GvdPathQuality {
  int pairs = 0;     ///< pairs whose astar row found a path (the pair is connected)
  int success = 0;   ///< of those, gvd planned on the graph
  int fallback = 0;  ///< of those, gvd planned off the graph (free-space fallback)
  /// GVD length / A* length over the pairs both found (nearest-rank 95th percentile).
  double ratio_median = 0.0, ratio_p95 = 0.0, ratio_max = 0.0;
  double query_ms_median = 0.0;  ///< gvd queries that ran
  int worst_pair = -1;           ///< the pair of ratio_max
};
GvdPathQuality gvdPathQuality(const std::vector<PlanningRow>& rows);
/// Sets the keys pairs, success, fallback, ratio_median, ratio_p95, ratio_max, query_ms_median of
/// a JSON object (nlohmann::json or ordered_json), in that order.
template <class Json>
void putGvdPathQuality(Json& j, const GvdPathQuality& q) {
  j["pairs"] = q.pairs;
  j["success"] = q.success;
  j["fallback"] = q.fallback;
  j["ratio_median"] = q.ratio_median;
  j["ratio_p95"] = q.ratio_p95;
  j["ratio_max"] = q.ratio_max;
  j["query_ms_median"] = q.query_ms_median;
}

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
