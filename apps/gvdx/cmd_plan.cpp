// gvdx plan: one path query on a map with the GVD planner, grid A* or OMPL's Informed RRT*; or,
// with --random-pairs, the GVD planner's path quality against A* on seeded pairs.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.h"
#include "commands.h"
#include "gvd_common.h"
#include "gvdx/bench/planning.h"
#include "gvdx/common/error.h"
#include "gvdx/gvd/planner.h"
#include "gvdx/ompl/informed_rrt.h"
#include "gvdx/viz/png.h"

namespace gvdx::cli {

namespace {

struct PlanArgs {
  std::string map;
  std::string from, to;
  std::string planner = "gvd";
  int samples = 5000;
  int repeat = 5;
  double robot_radius = 0.18;
  std::uint64_t seed = 1;
  int random_pairs = 0;
  bool json = false;
  std::string out;
};

// The free cell of largest clearance (lowest index among ties): the default region of the pairs.
Point2 roomiestCell(const Gvd& gvd) {
  const GridGeometry& g = gvd.geometry();
  std::size_t best = 0;
  for (std::size_t i = 0; i < g.cellCount(); ++i)
    if (!gvd.obstacleMask()[i] &&
        (gvd.obstacleMask()[best] || gvd.sqDistances()[i] > gvd.sqDistances()[best]))
      best = i;
  return g.centerOf(g.cellAt(best));
}

// --random-pairs N: N seeded pairs (the bench's rule, planning.h) in the region 4-connected to
// --from (default: the roomiest cell), each planned by gvd and astar; prints gvdPathQuality.
int runRandomPairs(const PlanArgs& a) {
  if (a.random_pairs > 100000) throw InputError("--random-pairs: at most 100000");
  if (!a.to.empty()) throw InputError("--to: not with --random-pairs (the pairs are drawn)");
  if (a.planner != "gvd") throw InputError("--random-pairs: only with --planner gvd");
  const LoadedMap loaded = loadMap(a.map);
  Gvd gvd;
  gvd.build(loaded.grid);
  (void)gvd.graph();
  GvdPlannerOptions po;
  po.robot_radius_m = a.robot_radius;
  const GvdPlanner planner(gvd, po);
  const GridGeometry& g = loaded.grid.geometry();
  Point2 from = roomiestCell(gvd);
  if (!a.from.empty()) {
    const auto f = parseNumbers(a.from, 2, "--from");
    from = {f[0], f[1]};
    if (!g.contains(from)) throw InputError("--from " + a.from + " lies outside the map " + a.map);
  }
  if (!planner.traversable(g.cellOf(from)))
    throw InputError(a.from.empty() ? "--map " + a.map + ": no cell fits the robot radius"
                                    : "--from " + a.from +
                                          " is in an obstacle, unknown space or within the robot "
                                          "radius of one");
  PlanningOptions o;
  o.pairs = a.random_pairs;
  // Named as the bench names the map (its file's stem), so that a seed draws the bench's pairs.
  const std::string name = std::filesystem::path(a.map).stem().string();
  const std::vector<PlanningPair> pairs = drawPlanningPairs(gvd, planner, from, name, a.seed, o);
  std::vector<PlanningRow> rows;
  for (const PlanningPair& pair : pairs)
    for (const char* planner_name : {"gvd", "astar"})
      rows.push_back(planPair(planner, g, name, pair, planner_name));
  const GvdPathQuality q = gvdPathQuality(rows);
  nlohmann::ordered_json j;
  j["map"] = a.map;
  j["seed"] = a.seed;
  j["robot_radius_m"] = a.robot_radius;
  putGvdPathQuality(j, q);
  for (const PlanningPair& p : pairs)
    if (p.index == q.worst_pair) {
      j["worst_from"] = std::to_string(p.start.x) + "," + std::to_string(p.start.y);
      j["worst_to"] = std::to_string(p.goal.x) + "," + std::to_string(p.goal.y);
    }
  if (a.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    for (const char* key : {"pairs", "success", "fallback", "ratio_median", "ratio_p95",
                            "ratio_max", "query_ms_median"})
      std::printf("%s: %s\n", key, j[key].dump().c_str());
  }
  return q.success + q.fallback == q.pairs ? 0 : 1;
}

// The --repeat queries of one planner: success when every one found a path; the lengths of
// those that did; the last path and failure.
struct Queries {
  std::vector<double> times, lengths;
  bool success = true;
  std::vector<Point2> points;
  std::string failure;
};
Queries runQueries(const PlanArgs& a, const GvdPlanner& planner, const GridGeometry& g,
                   Point2 start, Point2 goal) {
  using Clock = std::chrono::steady_clock;
  Queries q;
  for (int r = 0; r < a.repeat; ++r) {
    if (a.planner == "informed-rrt") {
      // The query times itself (OMPL's setup and solve).
      const RrtResult res = planInformedRrt(planner, g, start, goal, a.samples, a.seed);
      q.times.push_back(res.time_ms);
      q.success = q.success && res.success;
      if (res.success) {
        q.lengths.push_back(res.length_m);
        q.points = res.points;
      } else {
        q.failure = "no path found within " + std::to_string(a.samples) + " samples";
      }
    } else {
      const auto t0 = Clock::now();
      const GvdPath p =
          a.planner == "gvd" ? planner.plan(start, goal) : planner.planFreeSpace(start, goal);
      q.times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      q.success = q.success && p.success;
      if (p.success) {
        q.lengths.push_back(p.length_m);
        q.points = p.points;
      } else {
        q.failure = p.failure;
      }
    }
  }
  return q;
}

// The result of one planner's queries, as JSON or text.
void printPlan(const PlanArgs& a, const Queries& q, double build_ms) {
  const double length = median(q.lengths);
  if (a.json) {
    nlohmann::ordered_json j;
    j["map"] = a.map;
    j["planner"] = a.planner;
    j["success"] = q.success;
    j["length_m"] = length;
    j["time_ms"] = median(q.times);
    if (a.planner == "gvd") j["build_ms"] = build_ms;
    if (a.planner == "informed-rrt") j["samples"] = a.samples;
    j["robot_radius_m"] = a.robot_radius;
    j["waypoints"] = q.points.size();
    if (!q.success) j["failure"] = q.failure;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("planner: %s\nsuccess: %s\nlength_m: %.3f\ntime_ms: %.3f\n", a.planner.c_str(),
                q.success ? "true" : "false", length, median(q.times));
    if (a.planner == "gvd") std::printf("build_ms: %.3f\n", build_ms);
    if (!q.success) std::fprintf(stderr, "gvdx plan: %s\n", q.failure.c_str());
  }
}

int runPlan(const PlanArgs& a) {
  if (a.samples < 1) throw InputError("--samples must be >= 1");
  if (a.repeat < 1) throw InputError("--repeat must be >= 1");
  if (!(a.robot_radius >= 0.0)) throw InputError("--robot-radius must be >= 0");
  if (a.planner == "informed-rrt" && !haveOmpl())
    throw InputError("--planner informed-rrt: this gvdx was built without OMPL (libompl-dev)");
  if (a.random_pairs < 0) throw InputError("--random-pairs must be >= 1");
  if (a.random_pairs > 0) return runRandomPairs(a);
  if (a.from.empty() || a.to.empty())
    throw InputError("--from and --to are required (or --random-pairs N)");
  const auto f = parseNumbers(a.from, 2, "--from");
  const auto t = parseNumbers(a.to, 2, "--to");
  const Point2 start{f[0], f[1]}, goal{t[0], t[1]};
  const LoadedMap loaded = loadMap(a.map);
  const OccupancyGrid& map = loaded.grid;
  const GridGeometry& g = map.geometry();
  if (!g.contains(start)) throw InputError("--from " + a.from + " lies outside the map " + a.map);
  if (!g.contains(goal)) throw InputError("--to " + a.to + " lies outside the map " + a.map);

  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  // The diagram (or, for the other planners, the clearance map) is built --repeat times; build_ms
  // is the median (the first build of a process also pays for its memory).
  Gvd gvd;
  std::vector<double> builds;
  for (int r = 0; r < a.repeat; ++r) {
    const auto tb = Clock::now();
    gvd.build(map);
    if (a.planner == "gvd") (void)gvd.graph();
    builds.push_back(ms(tb));
  }
  const double build_ms = median(builds);
  GvdPlannerOptions po;
  po.robot_radius_m = a.robot_radius;
  GvdPlanner planner(gvd, po);
  if (!planner.traversable(g.cellOf(start)))
    throw InputError("--from " + a.from +
                     " is in an obstacle, unknown space or within the robot radius of one");
  if (!planner.traversable(g.cellOf(goal)))
    throw InputError("--to " + a.to +
                     " is in an obstacle, unknown space or within the robot radius of one");

  const Queries q = runQueries(a, planner, g, start, goal);
  if (!a.out.empty()) {
    MapCanvas canvas(map, pictureScale(g));
    if (a.planner == "gvd") drawGvd(canvas, g, gvd.gvdMask(), gvd.graph());
    if (q.success) canvas.polyline(q.points, colors::kRed, 2.0);
    canvas.marker(start, 4.0, colors::kGreen);
    canvas.marker(goal, 4.0, colors::kPurple);
    writePng(canvas.image(), a.out);
  }
  printPlan(a, q, build_ms);
  return q.success ? 0 : 1;
}

}  // namespace

void addPlanCommand(CLI::App& root, Action& action) {
  CLI::App* cmd = root.add_subcommand("plan", "plan one path on a map (gvd, astar, informed-rrt)");
  auto args = std::make_shared<PlanArgs>();
  cmd->add_option("--map", args->map, "map_server YAML file")->required();
  cmd->add_option("--from", args->from,
                  "start X,Y in world metres (with --random-pairs: a cell of the pairs' region)");
  cmd->add_option("--to", args->to, "goal X,Y in world metres");
  cmd->add_option("--planner", args->planner, "gvd (default), astar or informed-rrt")
      ->check(CLI::IsMember({"gvd", "astar", "informed-rrt"}));
  cmd->add_option("--samples", args->samples, "Informed RRT* iterations (default 5000)");
  cmd->add_option("--repeat", args->repeat,
                  "builds and queries to take the median time over (default 5)");
  cmd->add_option("--robot-radius", args->robot_radius,
                  "clearance the path keeps, m (default 0.18)");
  cmd->add_option("--seed", args->seed,
                  "random seed for informed-rrt and --random-pairs (default 1)");
  cmd->add_option("--random-pairs", args->random_pairs,
                  "plan N seeded pairs with gvd and astar; print pairs, success, fallback, "
                  "ratio_median, ratio_p95, ratio_max (gvd / astar length), query_ms_median");
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->add_option("--out", args->out, "draw the path over the map (PNG)");
  cmd->callback([&action, args] { action = [args] { return runPlan(*args); }; });
}

}  // namespace gvdx::cli
