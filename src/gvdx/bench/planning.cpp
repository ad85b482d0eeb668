#include "gvdx/bench/planning.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>

#include "gvdx/bench/seeding.h"
#include "gvdx/gvd/gvd.h"
#include "gvdx/gvd/planner.h"
#include "gvdx/ompl/informed_rrt.h"

namespace gvdx {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int rrtSamples(const std::string& planner) {
  constexpr std::string_view prefix = "informed-rrt-";
  return planner.starts_with(prefix) ? std::stoi(planner.substr(prefix.size())) : 0;
}

// Cells 4-connected to `from` through traversable cells with clearance >= clearance_m.
// 4-connected paths are valid for every planner (no corner is cut).
std::vector<Cell> pairCandidates(const Gvd& gvd, const GvdPlanner& planner, Point2 from,
                                 double clearance_m) {
  const GridGeometry& g = gvd.geometry();
  std::vector<Cell> out;
  if (!g.contains(from) || !planner.traversable(g.cellOf(from))) return out;
  std::vector<std::uint8_t> seen(g.cellCount(), 0);
  std::deque<Cell> queue{g.cellOf(from)};
  seen[g.index(queue.front())] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    if (gvd.clearance(c) >= clearance_m) out.push_back(c);
    for (const Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
      const Cell n{c.x + d.x, c.y + d.y};
      if (!g.contains(n) || seen[g.index(n)] || !planner.traversable(n)) continue;
      seen[g.index(n)] = 1;
      queue.push_back(n);
    }
  }
  // Breadth-first order depends only on the map; sorting by index makes it explicit.
  std::sort(out.begin(), out.end(),
            [&](const Cell& a, const Cell& b) { return g.index(a) < g.index(b); });
  return out;
}

std::vector<PlanningPair> drawPairs(const GridGeometry& g, const std::vector<Cell>& cells,
                                    const std::string& map_name, std::uint64_t seed,
                                    const PlanningOptions& o) {
  std::vector<PlanningPair> pairs;
  if (cells.empty()) return pairs;
  int x0 = cells.front().x, x1 = x0, y0 = cells.front().y, y1 = y0;
  for (const Cell& c : cells) {
    x0 = std::min(x0, c.x), x1 = std::max(x1, c.x);
    y0 = std::min(y0, c.y), y1 = std::max(y1, c.y);
  }
  const double min_m = o.min_distance_fraction * std::hypot(x1 - x0, y1 - y0) * g.resolution();
  const std::uint64_t base = seed ^ fnv1a("planning:" + map_name);
  for (int k = 0; k < o.pairs; ++k) {
    std::uint64_t state = base + 0x632BE59BD9B4E019ull * std::uint64_t(k + 1);
    const Point2 start = g.centerOf(cells[splitMix64(state) % cells.size()]);
    Point2 goal = start;
    for (int attempt = 0; attempt < 32; ++attempt) {
      const Point2 p = g.centerOf(cells[splitMix64(state) % cells.size()]);
      if (distance(start, p) > distance(start, goal)) goal = p;
      if (distance(start, goal) >= min_m) break;
    }
    pairs.push_back({k, seed + std::uint64_t(k), start, goal, distance(start, goal)});
  }
  return pairs;
}

PlanningRow rowFor(const std::string& map, const PlanningPair& pair, const std::string& planner) {
  PlanningRow r;
  r.map = map;
  r.pair = pair.index;
  r.query = pair;
  r.planner = planner;
  r.samples = rrtSamples(planner);
  return r;
}

nlohmann::json pointJson(Point2 p) {
  return {p.x, p.y};
}
Point2 pointFrom(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>()};
}

}  // namespace

std::vector<std::string> planningPlanners(const PlanningOptions& o) {
  std::vector<std::string> out = {"gvd", "astar"};
  if (haveOmpl())
    for (int s : o.rrt_samples) out.push_back("informed-rrt-" + std::to_string(s));
  return out;
}

std::vector<std::string> planningPlannersFor(const PlanningOptions& o, int pair) {
  if (pair < o.rrt_pairs) return planningPlanners(o);
  return {"gvd", "astar"};
}

std::vector<PlanningPair> drawPlanningPairs(const Gvd& gvd, const GvdPlanner& planner, Point2 from,
                                            const std::string& map_name, std::uint64_t seed,
                                            const PlanningOptions& o) {
  return drawPairs(gvd.geometry(), pairCandidates(gvd, planner, from, o.clearance_m), map_name,
                   seed, o);
}

PlanningRow planPair(const GvdPlanner& planner, const GridGeometry& g, const std::string& map_name,
                     const PlanningPair& pair, const std::string& name) {
  PlanningRow row = rowFor(map_name, pair, name);
  try {
    if (row.samples > 0) {
      const RrtResult r =
          planInformedRrt(planner, g, pair.start, pair.goal, row.samples, pair.seed);
      row.success = r.success;
      row.length_m = r.length_m;
      row.time_ms = r.time_ms;
    } else {
      const auto t0 = Clock::now();
      const GvdPath p = name == "gvd" ? planner.plan(pair.start, pair.goal)
                                      : planner.planFreeSpace(pair.start, pair.goal);
      row.time_ms = msSince(t0);
      row.success = p.success;
      row.length_m = p.success ? p.length_m : 0.0;
      row.via_free_space = name == "gvd" && p.via_free_space;
    }
  } catch (const std::exception& e) {
    row.error = e.what();
    if (row.error.empty()) row.error = "unknown error";
  }
  return row;
}

GvdPathQuality gvdPathQuality(const std::vector<PlanningRow>& rows) {
  std::map<int, const PlanningRow*> gvd_rows, astar_rows;
  for (const PlanningRow& r : rows)
    if (r.ok() && (r.planner == "gvd" || r.planner == "astar"))
      (r.planner == "gvd" ? gvd_rows : astar_rows)[r.pair] = &r;
  GvdPathQuality q;
  std::vector<double> ratios, times;
  for (const auto& [pair, gvd] : gvd_rows) times.push_back(gvd->time_ms);
  for (const auto& [pair, astar] : astar_rows) {
    if (!astar->success) continue;
    ++q.pairs;
    const auto it = gvd_rows.find(pair);
    if (it == gvd_rows.end() || !it->second->success) continue;
    ++(it->second->via_free_space ? q.fallback : q.success);
    if (!(astar->length_m > 0)) continue;
    ratios.push_back(it->second->length_m / astar->length_m);
    if (ratios.back() >= *std::max_element(ratios.begin(), ratios.end())) q.worst_pair = pair;
  }
  std::sort(ratios.begin(), ratios.end());
  if (!ratios.empty()) {
    q.ratio_median = median(ratios);
    const std::size_t rank = std::size_t(std::ceil(0.95 * double(ratios.size())));
    q.ratio_p95 = ratios[std::max<std::size_t>(rank, 1) - 1];
    q.ratio_max = ratios.back();
  }
  q.query_ms_median = median(times);
  return q;
}

PlanningMapResult runPlanningMap(const OccupancyGrid& truth, Point2 default_start,
                                 const std::string& map_name, std::uint64_t seed,
                                 const RunConfig& config, const PlanningOptions& o) {
  PlanningMapResult result;
  Gvd gvd(config.explorer.gvd.gvd);
  std::vector<double> builds;
  for (int i = 0; i < std::max(1, o.build_repeats); ++i) {
    const auto t0 = Clock::now();
    gvd.build(truth);
    (void)gvd.graph();  // the graph is part of what the planner needs: built lazily, timed here
    builds.push_back(msSince(t0));
  }
  result.build_ms = median(builds);
  GvdPlannerOptions po;
  po.robot_radius_m = config.robot.radius_m;
  const GvdPlanner planner(gvd, po);
  result.pairs = drawPlanningPairs(gvd, planner, default_start, map_name, seed, o);
  if (result.pairs.empty()) {
    PlanningMapResult err =
        planningErrorRows(map_name, o,
                          "no free cell with " + std::to_string(o.clearance_m) +
                              " m clearance reachable from the default start for the robot radius");
    err.build_ms = result.build_ms;
    return err;
  }
  for (const PlanningPair& pair : result.pairs)
    for (const std::string& name : planningPlannersFor(o, pair.index)) {
      PlanningRow row = planPair(planner, truth.geometry(), map_name, pair, name);
      if (name == "gvd") row.build_ms = result.build_ms;
      result.rows.push_back(std::move(row));
    }
  return result;
}

PlanningMapResult planningErrorRows(const std::string& map_name, const PlanningOptions& o,
                                    const std::string& error) {
  PlanningMapResult result;
  for (int k = 0; k < o.pairs; ++k)
    for (const std::string& name : planningPlannersFor(o, k)) {
      PlanningRow r;
      r.map = map_name;
      r.pair = k;
      r.planner = name;
      r.samples = rrtSamples(name);
      r.error = error;
      result.rows.push_back(std::move(r));
    }
  return result;
}

nlohmann::json planningRecordJson(const nlohmann::json& key, const PlanningMapResult& result) {
  nlohmann::json pairs = nlohmann::json::array(), rows = nlohmann::json::array();
  for (const PlanningPair& p : result.pairs)
    pairs.push_back({{"pair", p.index},
                     {"seed", p.seed},
                     {"start", pointJson(p.start)},
                     {"goal", pointJson(p.goal)},
                     {"straight_m", p.straight_m}});
  for (const PlanningRow& r : result.rows) {
    nlohmann::json j = {{"pair", r.pair},       {"planner", r.planner},
                        {"success", r.success}, {"length_m", r.length_m},
                        {"time_ms", r.time_ms}, {"via_free_space", r.via_free_space},
                        {"error", r.error}};
    if (r.build_ms) j["build_ms"] = *r.build_ms;
    rows.push_back(std::move(j));
  }
  nlohmann::json j = {{"key", key}, {"pairs", pairs}, {"rows", rows}};
  j["build_ms"] = result.build_ms ? nlohmann::json(*result.build_ms) : nlohmann::json(nullptr);
  return j;
}

std::optional<PlanningMapResult> planningFromRecord(const nlohmann::json& record,
                                                    const nlohmann::json& key) {
  try {
    if (record.at("key") != key) return std::nullopt;
    PlanningMapResult result;
    const std::string map = key.at("name").get<std::string>();
    for (const auto& p : record.at("pairs"))
      result.pairs.push_back({p.at("pair").get<int>(), p.at("seed").get<std::uint64_t>(),
                              pointFrom(p.at("start")), pointFrom(p.at("goal")),
                              p.at("straight_m").get<double>()});
    for (const auto& j : record.at("rows")) {
      PlanningRow r;
      r.map = map;
      r.pair = j.at("pair").get<int>();
      r.planner = j.at("planner").get<std::string>();
      r.samples = rrtSamples(r.planner);
      for (const PlanningPair& p : result.pairs)
        if (p.index == r.pair) r.query = p;
      r.success = j.at("success").get<bool>();
      r.length_m = j.at("length_m").get<double>();
      r.time_ms = j.at("time_ms").get<double>();
      r.via_free_space = j.at("via_free_space").get<bool>();
      r.error = j.at("error").get<std::string>();
      if (j.contains("build_ms")) r.build_ms = j["build_ms"].get<double>();
      result.rows.push_back(std::move(r));
    }
    if (record.at("build_ms").is_number()) result.build_ms = record["build_ms"].get<double>();
    result.resumed = true;
    return result;
  } catch (const std::exception&) {
    return std::nullopt;  // truncated or from another gvdx: rerun
  }
}

}  // namespace gvdx
