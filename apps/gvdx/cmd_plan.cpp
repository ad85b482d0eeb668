// gvdx plan: one path query on a map with the GVD planner, grid A* or OMPL's Informed RRT*.

#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.h"
#include "commands.h"
#include "gvd_common.h"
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
  bool json = false;
  std::string out;
};

int runPlan(const PlanArgs& a) {
  if (a.samples < 1) throw InputError("--samples must be >= 1");
  if (a.repeat < 1) throw InputError("--repeat must be >= 1");
  if (!(a.robot_radius >= 0.0)) throw InputError("--robot-radius must be >= 0");
  if (a.planner == "informed-rrt" && !haveOmpl())
    throw InputError("--planner informed-rrt: this gvdx was built without OMPL (libompl-dev)");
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

  // success: every query found a path; length: the median over the queries that did.
  std::vector<double> times, lengths;
  bool success = true;
  double length = 0.0;
  std::vector<Point2> points;
  std::string failure;
  for (int r = 0; r < a.repeat; ++r) {
    if (a.planner == "informed-rrt") {
      // The query times itself (OMPL's setup and solve).
      const RrtResult res = planInformedRrt(planner, g, start, goal, a.samples, a.seed);
      times.push_back(res.time_ms);
      success = success && res.success;
      if (res.success) {
        lengths.push_back(res.length_m);
        points = res.points;
      } else {
        failure = "no path found within " + std::to_string(a.samples) + " samples";
      }
    } else {
      const auto t0 = Clock::now();
      const GvdPath p =
          a.planner == "gvd" ? planner.plan(start, goal) : planner.planFreeSpace(start, goal);
      times.push_back(ms(t0));
      success = success && p.success;
      if (p.success) {
        lengths.push_back(p.length_m);
        points = p.points;
      } else {
        failure = p.failure;
      }
    }
  }
  length = median(lengths);
  if (!a.out.empty()) {
    MapCanvas canvas(map, pictureScale(g));
    if (a.planner == "gvd") drawGvd(canvas, g, gvd.gvdMask(), gvd.graph());
    if (success) canvas.polyline(points, colors::kRed, 2.0);
    canvas.marker(start, 4.0, colors::kGreen);
    canvas.marker(goal, 4.0, colors::kPurple);
    writePng(canvas.image(), a.out);
  }
  if (a.json) {
    nlohmann::ordered_json j;
    j["map"] = a.map;
    j["planner"] = a.planner;
    j["success"] = success;
    j["length_m"] = length;
    j["time_ms"] = median(times);
    if (a.planner == "gvd") j["build_ms"] = build_ms;
    if (a.planner == "informed-rrt") j["samples"] = a.samples;
    j["robot_radius_m"] = a.robot_radius;
    j["waypoints"] = points.size();
    if (!success) j["failure"] = failure;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("planner: %s\nsuccess: %s\nlength_m: %.3f\ntime_ms: %.3f\n", a.planner.c_str(),
                success ? "true" : "false", length, median(times));
    if (a.planner == "gvd") std::printf("build_ms: %.3f\n", build_ms);
    if (!success) std::fprintf(stderr, "gvdx plan: %s\n", failure.c_str());
  }
  return success ? 0 : 1;
}

}  // namespace

void addPlanCommand(CLI::App& root, Action& action) {
  CLI::App* cmd = root.add_subcommand("plan", "plan one path on a map (gvd, astar, informed-rrt)");
  auto args = std::make_shared<PlanArgs>();
  cmd->add_option("--map", args->map, "map_server YAML file")->required();
  cmd->add_option("--from", args->from, "start X,Y in world metres")->required();
  cmd->add_option("--to", args->to, "goal X,Y in world metres")->required();
  cmd->add_option("--planner", args->planner, "gvd (default), astar or informed-rrt")
      ->check(CLI::IsMember({"gvd", "astar", "informed-rrt"}));
  cmd->add_option("--samples", args->samples, "Informed RRT* iterations (default 5000)");
  cmd->add_option("--repeat", args->repeat,
                  "builds and queries to take the median time over (default 5)");
  cmd->add_option("--robot-radius", args->robot_radius,
                  "clearance the path keeps, m (default 0.18)");
  cmd->add_option("--seed", args->seed, "random seed for informed-rrt (default 1)");
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->add_option("--out", args->out, "draw the path over the map (PNG)");
  cmd->callback([&action, args] { action = [args] { return runPlan(*args); }; });
}

}  // namespace gvdx::cli
