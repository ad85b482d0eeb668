#include "gvdx/explore/gvd_explorer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "gvdx/grid/ray.h"
#include "gvdx/gvd/planner.h"
#include "gvdx/tour/tour.h"

namespace gvdx {
namespace {

constexpr std::string_view kRealtime = "realtime_local";
constexpr std::string_view kLocal = "local";
constexpr std::string_view kGlobal = "global";
constexpr std::string_view kPocket = "pocket";
constexpr std::string_view kPassing = "passing";
constexpr std::string_view kFallback = "fallback";
constexpr std::string_view kLastLook = "last_look";
constexpr std::string_view kView = "view";

constexpr double kInf = std::numeric_limits<double>::infinity();
// The cost of a classic frontier the 8-connected search from the robot does not reach (the
// robot's cell may lie in an inflated corner): after every reachable one, nearest first.
constexpr double kUnreachableCost_m = 1e6;

// Whether a ray from the frontier's goal through one of its unknown 4-neighbours runs depth_m
// through unknown cells of the map from that cell on: an opening onto unmapped space, not a
// wall corner whose far side is mapped or the map's edge.
bool opensOntoUnknown(const OccupancyGrid& map, const HeuristicFrontier& f, double depth_m) {
  const GridGeometry& g = map.geometry();
  const double depth_cells = depth_m / g.resolution();
  constexpr Cell kSides[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (Cell c : f.cells)
    for (Cell d : kSides) {
      const Cell u = c + d;
      if (!g.contains(u) || !map.isUnknown(u)) continue;
      const Point2 from = g.toGrid(g.centerOf(u));
      const Point2 dir = from - g.toGrid(f.position);
      const double len = norm(dir);
      if (len < 1e-9) continue;
      const double run = traverseRay(from, (1.0 / len) * dir, depth_cells, [&](Cell p, double) {
        return g.contains(p) && map.isUnknown(p);
      });
      if (run >= depth_cells) return true;
    }
  return false;
}

AntColonyOptions seeded(AntColonyOptions o, std::uint64_t seed) {
  o.seed = int((std::uint64_t(o.seed) + seed * 7919ULL) % 2147483647ULL);
  return o;
}

// A cell's key in whole world cells: the same after the map's origin moves by whole cells.
std::int64_t worldCellKey(const GridGeometry& g, Cell c) {
  const Point2 p = g.centerOf(c);
  const auto ix = std::int64_t(std::floor(p.x / g.resolution()));
  const auto iy = std::int64_t(std::floor(p.y / g.resolution()));
  return (ix << 32) ^ (iy & 0xffffffff);
}

// C = G - t I, t = 0 while G < lambda, else gamma (paper, Eq. 1 and 2).
double assignmentCost(double g, double gain_m2, double lambda, double gamma) {
  return g < lambda ? g : g - gamma * gain_m2;
}

// Breadth-first step counts (every 8-neighbour step counts 1) from cell s through the cells
// is_free accepts, +inf elsewhere: a ranking, not an exact length, at a fraction of a
// Dijkstra's cost.
template <class IsFree>
std::vector<float> breadthFirstSteps(const GridGeometry& g, Cell s, IsFree&& is_free) {
  std::vector<float> dist(g.cellCount(), std::numeric_limits<float>::infinity());
  if (!g.contains(s)) return dist;
  std::vector<std::int32_t> queue;
  queue.reserve(g.cellCount() / 4);
  dist[g.index(s)] = 0.0f;
  queue.push_back(std::int32_t(g.index(s)));
  constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::int32_t i = queue[head];
    const Cell c = g.cellAt(std::size_t(i));
    const float nd = dist[std::size_t(i)] + 1.0f;
    for (int k = 0; k < 8; ++k) {
      const Cell n{c.x + kDx[k], c.y + kDy[k]};
      if (!g.contains(n) || !is_free(n)) continue;
      float& dn = dist[g.index(n)];
      if (nd < dn) {
        dn = nd;
        queue.push_back(std::int32_t(g.index(n)));
      }
    }
  }
  return dist;
}

/// The candidate whose frontier lies nearest p, within radius_m; null if none does.
const GvdExplorer::Candidate* nearestWithin(const std::vector<GvdExplorer::Candidate>& candidates,
                                            Point2 p, double radius_m) {
  const GvdExplorer::Candidate* nearest = nullptr;
  double nearest_m = radius_m;
  for (const GvdExplorer::Candidate& c : candidates) {
    const double d = distance(c.f.position, p);
    if (d <= nearest_m && (!nearest || d < nearest_m)) {
      nearest = &c;
      nearest_m = d;
    }
  }
  return nearest;
}

}  // namespace

void GvdExplorerOptions::visit(OptionVisitor& v) {
  v.field("delta", delta,
          "Algorithm 1: a GVD node is a frontier with more than delta unknown cells", {0, 1e6});
  v.field("disc_margin_cells", disc_margin_cells,
          "unknown cells (bordering free space) within node radius + this margin count [cells]",
          {0.0, 100.0});
  v.field("window_m", window_m, "M: side of the local window centred on the robot [m]", kPositive);
  v.field("info_radius_m", info_radius_m,
          "information gain I: unknown cells within this radius [m]", kPositive);
  v.field("gamma", gamma, "weight of the information gain (per m^2 of unknown area) in C = G - t I",
          kNonNegative);
  v.field("lambda_realtime_m", lambda_realtime_m,
          "real-time local strategy: gain ignored while G < lambda (paper: large) [m]",
          kNonNegative);
  v.field("lambda_local_m", lambda_local_m,
          "local strategy: gain ignored while G < lambda (paper: 0)", kNonNegative);
  v.field("lambda_global_m", lambda_global_m,
          "greedy global ordering (ablation): gain ignored while G < lambda [m]", kNonNegative);
  v.field("min_gain_cells", min_gain_cells,
          "frontiers with at most this many unknown cells in the gain radius have no gain",
          {0, 1e9});
  v.field("match_radius_m", match_radius_m,
          "a local frontier this close to a remembered one is the same frontier [m]", kPositive);
  v.field("cluster_radius_m", cluster_radius_m,
          "global frontiers within this of a seed form a cluster [m]", kNonNegative);
  v.field("max_clusters", max_clusters,
          "at most this many clusters (largest gain first) in the TSP", {1, 1000});
  v.field("realtime_frontiers", realtime_frontiers,
          "V_current: the whole current local extraction (window) or only the frontiers first "
          "extracted since the previous decision (new)",
          {"window", "new"});
  v.field("realtime_max_path_m", realtime_max_path_m,
          "a window frontier with a longer GVD path is reserved, not real-time local "
          "(0: no limit) [m]",
          kNonNegative);
  v.field("global_pockets", global_pockets,
          "the global strategy also orders the classic frontiers that no GVD frontier shows");
  v.field("local_max_path_m", local_max_path_m,
          "a reserved frontier with a longer GVD path is left to the global strategy, not the "
          "local one (0: no limit) [m]",
          kNonNegative);
  v.field("preempt", preempt, "new real-time local frontiers preempt local and global goals");
  v.field("observe_period_s", observe_period_s,
          "local extraction after scans at most this often (simulated time) [s]", kNonNegative);
  v.field("replan_on_target_explored", replan_on_target_explored,
          "choose a new goal as soon as the goal's frontier has been observed");
  v.field("approach_max_m", approach_max_m,
          "move the goal from the node towards its unknown cells by up to this, through standable "
          "known free cells (0: the node itself) [m]",
          kNonNegative);
  v.field(
      "explored_margin_m", explored_margin_m,
      "a goal is explored when its disc grown by this holds <= delta unknown boundary cells [m]",
      kNonNegative);
  v.field("blacklist_radius_m", blacklist_radius_m, "a failed goal blocks goals this close [m]",
          kPositive);
  v.field("blacklist_strikes", blacklist_strikes,
          "failures at one place before it is given up for good", {1, 1000});
  v.field("fallback_to_wavefront", fallback_to_wavefront,
          "when the GVD shows no frontier, use reachable classic frontiers before finishing");
  v.field("pocket_window_m", pocket_window_m,
          "with no real-time local frontier, visit the classic frontiers in this square around "
          "the robot before the local and global strategies (0: off) [m]",
          kNonNegative);
  v.field("pass_radius_m", pass_radius_m,
          "classic frontiers the GVD does not show within this free-space path of the robot "
          "join the real-time local frontiers (0: off) [m]",
          kNonNegative);
  v.field("switch_margin_m", switch_margin_m,
          "asked again on the way, another real-time or local frontier takes over from the "
          "target only when it costs this much less [m]",
          kNonNegative);
  v.field("keep_global_goal", keep_global_goal,
          "asked again on the way to a global goal, keep it while its frontier is a global "
          "candidate instead of solving the tour again");
  v.field("fallback_order", fallback_order,
          "order of the fallback's classic frontiers: an ant-colony open tour from the robot "
          "(tsp) or the nearest first (nearest)",
          {"tsp", "nearest"});
  v.field("fallback_idle_goals", fallback_idle_goals,
          "the fallback finishes after this many goals in a row that mapped no cell (0: never)",
          {0, 1000000});
  v.field("fallback_finish_on_return", fallback_finish_on_return,
          "the fallback finishes rather than send the robot back where it was before its last "
          "goal while the map gained no cell");
  v.field("last_look", last_look,
          "before finishing, visit the classic frontiers shorter than wavefront.min_size_m (from "
          "last_look_min_size_m) that open onto unknown space");
  v.field("last_look_min_size_m", last_look_min_size_m, "the last look's shortest frontier [m]",
          kNonNegative);
  v.field("fallback_min_new_cells", fallback_min_new_cells,
          "a fallback goal that maps no more cells than this counts as idle", {0, 1000000});
  v.field("last_look_min_new_cells", last_look_min_new_cells,
          "a last-look goal that maps no more cells than this counts as idle", {0, 1000000});
  v.field("last_look_depth_m", last_look_depth_m,
          "a last-look frontier opens onto unknown space when a ray from its goal through it runs "
          "this far through unknown cells [m]",
          kPositive);
  v.field("view_poses", view_poses,
          "before finishing, look at the frontiers with nowhere to stand beside them (a room "
          "behind a door narrower than the robot) from the standing cell that sees most of them");
  v.field("view_min_distance_m", view_min_distance_m,
          "a view pose nearer the robot than this is not a goal (the navigator's goal tolerance) "
          "[m]",
          kNonNegative);
  v.field("path_cost", path_cost, "ablation: frontier path cost", {"gvd", "euclidean"});
  v.field("global_order", global_order, "ablation: order of global clusters", {"tsp", "greedy"});
  v.field("local_strategies", local_strategies, "ablation: false runs the global strategy only");
  v.field("frontiers", frontiers,
          "ablation: GVD heuristic frontiers or classic wavefront frontiers", {"gvd", "wavefront"});
  v.section("gvd", gvd, "the incremental GVD");
  v.section("ant_colony", ant_colony, "the ant colony that orders global clusters");
  v.section("wavefront", wavefront, "classic frontiers (fallback and ablation)");
  v.section("view", view, "view poses of frontiers with nowhere to stand (view_poses)");
}

GvdExplorer::GvdExplorer(Footprint footprint, GvdExplorerOptions options, std::uint64_t seed)
    : footprint_(footprint),
      options_(options),
      hf_{options.delta, options.disc_margin_cells},
      gvd_(options.gvd),
      detector_(footprint, options.wavefront),
      last_look_detector_(footprint, FrontierOptions{options.last_look_min_size_m,
                                                     options.wavefront.goal_search_radius_m}),
      blacklist_(options.blacklist_radius_m, options.blacklist_strikes),
      colony_(seeded(options.ant_colony, seed)) {}

void GvdExplorer::syncGvd(const OccupancyGrid& map, const MapChange* change, Profiler* profiler) {
  ScopedStage stage(profiler, "gvd_update");
  if (!gvd_valid_ || gvd_.geometry() != map.geometry() || !change || change->geometry_changed) {
    gvd_.build(map);
    gvd_valid_ = true;
  } else if (!change->box.empty()) {
    gvd_.update(map, change->box);
  }
  gvd_.graph();  // the lazy graph is brought up to date here, not inside decide()
}

std::vector<HeuristicFrontier> GvdExplorer::wavefrontFrontiers(WavefrontFrontierDetector& detector,
                                                               const OccupancyGrid& map,
                                                               Point2 robot, double window_m,
                                                               std::vector<double>* path_m,
                                                               std::vector<float>* steps_out) {
  std::vector<HeuristicFrontier> out;
  const GridGeometry& g = map.geometry();
  const double res = g.resolution();
  // The window: a copy of the map's cells there (same resolution, origin moved), so the
  // wavefront costs the window's area, not the map's. Cells beyond its edge do not exist for
  // the detector, so the edge makes no frontier; reachability is judged inside the window.
  CellBox box = CellBox::of(g);
  OccupancyGrid crop;
  const OccupancyGrid* searched = &map;
  if (window_m > 0.0) {
    const Cell c = g.cellOf(robot);
    const int half = std::max(1, int(std::lround(0.5 * window_m / res)));
    box = CellBox{c.x - half, c.y - half, c.x + half + 1, c.y + half + 1}.clippedTo(g);
    if (box.empty()) return out;
    crop = OccupancyGrid(GridGeometry(box.width(), box.height(), res,
                                      g.origin() + res * Point2{double(box.x0), double(box.y0)}));
    for (int y = box.y0; y < box.y1; ++y)
      for (int x = box.x0; x < box.x1; ++x) crop.at({x - box.x0, y - box.y0}) = map.at({x, y});
    searched = &crop;
  }
  const Cell shift{box.x0, box.y0};
  const GridGeometry& sg = searched->geometry();
  std::vector<float> steps;
  if (path_m) {
    path_m->clear();
    steps = breadthFirstSteps(sg, sg.cellOf(robot), [&](Cell c) { return searched->isFree(c); });
  }
  const auto blacklisted = [&](Point2 goal) { return blacklist_.contains(map, goal); };
  for (Frontier& f : detector.detect(*searched, robot, blacklisted)) {
    if (path_m) path_m->push_back(double(steps[sg.index(f.goal)]) * res);
    for (Cell& c : f.cells) c = c + shift;
    HeuristicFrontier h;
    h.cell = f.goal + shift;
    h.position = f.goal_m;
    h.look_at = f.centroid_m;
    h.unknown = int(f.cells.size());
    h.cells = f.cells;
    // The disc that reaches the frontier's cells from the goal: used to see it explored.
    double reach = 0.0;
    for (Cell c : f.cells) reach = std::max(reach, distance(map.geometry().centerOf(c), f.goal_m));
    h.radius_m = std::max(footprint_.inflation_m, reach) + res;
    out.push_back(h);
  }
  if (steps_out) *steps_out = std::move(steps);
  return out;
}

std::vector<HeuristicFrontier> GvdExplorer::extractLocal(const OccupancyGrid& map, Point2 robot) {
  if (options_.frontiers == "gvd")
    return localHeuristicFrontiers(gvd_, robot, options_.window_m, hf_);
  std::vector<HeuristicFrontier> out;
  const double h = 0.5 * options_.window_m;
  for (const HeuristicFrontier& f : wavefrontFrontiers(detector_, map, robot))
    if (std::abs(f.position.x - robot.x) <= h && std::abs(f.position.y - robot.y) <= h)
      out.push_back(f);
  return out;
}

std::vector<HeuristicFrontier> GvdExplorer::extractGlobal(const OccupancyGrid& map, Point2 robot) {
  if (options_.frontiers == "gvd") return globalHeuristicFrontiers(gvd_, hf_);
  return wavefrontFrontiers(detector_, map, robot);
}

int GvdExplorer::stampLocal(const std::vector<HeuristicFrontier>& local, double time_s) {
  int created = 0;
  const double r2 = options_.match_radius_m * options_.match_radius_m;
  for (const HeuristicFrontier& f : local) {
    int best = -1;
    double best_d2 = r2;
    for (std::size_t i = 0; i < records_.size(); ++i) {
      const Point2 d = records_[i].position - f.position;
      const double d2 = d.x * d.x + d.y * d.y;
      if (d2 <= best_d2) {
        best_d2 = d2;
        best = int(i);
      }
    }
    if (best >= 0) {
      records_[std::size_t(best)].position = f.position;
    } else {
      records_.push_back({f.position, time_s, false});
      ++created;
    }
  }
  return created;
}

GvdPlanner GvdExplorer::pathPlanner() const {
  GvdPlannerOptions po;
  po.robot_radius_m = footprint_.radius_m;
  return GvdPlanner(gvd_, po);
}

std::vector<double> GvdExplorer::pathCosts(Point2 robot,
                                           const std::vector<HeuristicFrontier>& fs) const {
  std::vector<double> out(fs.size(), kInf);
  if (options_.path_cost == "euclidean") {
    for (std::size_t i = 0; i < fs.size(); ++i) out[i] = distance(robot, fs[i].position);
    return out;
  }
  if (gvd_.empty()) return out;
  const GvdPlanner planner = pathPlanner();
  // The robot's own cell may lack clearance (unknown cells right behind it at the start, or a
  // wall it brushes): start from the nearest traversable cell within a metre instead.
  const GridGeometry& g = gvd_.geometry();
  Point2 anchor = robot;
  double offset = 0.0;
  const Cell rc = g.cellOf(robot);
  if (g.contains(rc) && !planner.traversable(rc)) {
    const int r = g.cellsCeil(1.0);
    double best = kInf;
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const Cell c{rc.x + dx, rc.y + dy};
        const double d2 = double(dx * dx + dy * dy);
        if (d2 > double(r * r) || d2 >= best || !planner.traversable(c)) continue;
        best = d2;
        anchor = g.centerOf(c);
      }
    if (std::isfinite(best)) offset = distance(robot, anchor);
  }
  bool all_nodes = true;
  for (const HeuristicFrontier& f : fs) all_nodes = all_nodes && f.node >= 0;
  if (all_nodes) {
    const std::vector<double> d = planner.distancesToNodes(anchor);
    for (std::size_t i = 0; i < fs.size(); ++i)
      if (std::size_t(fs[i].node) < d.size()) out[i] = d[std::size_t(fs[i].node)] + offset;
  } else {
    std::vector<Point2> pts;
    for (const HeuristicFrontier& f : fs) pts.push_back(f.position);
    out = planner.distances(anchor, pts);
    for (double& x : out) x += offset;
  }
  return out;
}

bool GvdExplorer::targetExplored() const {
  if (!target_ || gvd_.empty() || !gvd_.geometry().contains(target_->cell)) return false;
  if (!target_->cells.empty()) {  // a classic frontier: as Nearest, until its cells are seen
    for (Cell c : target_->cells)
      if (gvd_.geometry().contains(c) && gvd_.isFree(c))
        for (Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
          const Cell n = c + d;
          if (gvd_.geometry().contains(n) && gvd_.isUnknown(n)) return false;
        }
    return true;
  }
  const double margin = std::max(options_.disc_margin_cells,
                                 options_.explored_margin_m / gvd_.geometry().resolution());
  return countBoundaryUnknown(gvd_, target_->cell, target_->radius_cells, margin, nullptr,
                              target_->gvd_node) <= options_.delta;
}

bool GvdExplorer::observe(const OccupancyGrid& map, const MapChange& change, Pose2 robot,
                          double time_s, Profiler* profiler) {
  syncGvd(map, &change, profiler);
  if (!target_) return false;
  if (options_.replan_on_target_explored && targetExplored()) return true;
  if (!options_.preempt || !options_.local_strategies || target_->strategy == kRealtime)
    return false;
  if (time_s - last_observe_extract_s_ < options_.observe_period_s) return false;
  last_observe_extract_s_ = time_s;
  ScopedStage stage(profiler, "observe_frontiers");
  const std::size_t before = records_.size();
  stampLocal(extractLocal(map, robot.position()), time_s);
  bool ask = false;
  for (std::size_t i = before; i < records_.size(); ++i) {
    Record& r = records_[i];
    if (distance(r.position, target_->goal) <= options_.match_radius_m) continue;
    if (blacklist_.contains(map, r.position)) continue;
    r.preempted = true;
    ask = true;
  }
  return ask;
}

bool GvdExplorer::standable(Cell c) const {
  const GridGeometry& g = gvd_.geometry();
  if (!g.contains(c) || !gvd_.isFree(c)) return false;
  const double r = footprint_.inflation_m / g.resolution() + 1.0;
  const int ri = int(std::ceil(r));
  for (int dy = -ri; dy <= ri; ++dy)
    for (int dx = -ri; dx <= ri; ++dx) {
      if (double(dx * dx + dy * dy) > r * r) continue;
      const Cell n{c.x + dx, c.y + dy};
      if (!g.contains(n)) return false;
      if (gvd_.isObstacle(n) && !gvd_.isUnknown(n)) return false;  // occupied
    }
  return true;
}

Point2 GvdExplorer::approach(const HeuristicFrontier& f) const {
  if (options_.approach_max_m <= 0.0 || f.node < 0 || gvd_.empty()) return f.position;
  const GridGeometry& g = gvd_.geometry();
  const Point2 d = f.look_at - f.position;
  const double len = norm(d);
  if (len < 1e-6) return f.position;
  const double step = 0.5 * g.resolution();
  const double reach = std::min(options_.approach_max_m, len - g.resolution());
  Point2 best = f.position;
  for (double s = step; s <= reach; s += step) {
    const Point2 p = f.position + (s / len) * d;
    if (!standable(g.cellOf(p))) break;
    best = g.centerOf(g.cellOf(p));
  }
  return best;
}

Decision GvdExplorer::goTo(const Candidate& c, std::string_view strategy) {
  const double res = gvd_.empty() ? 0.1 : gvd_.geometry().resolution();
  const Point2 goal = approach(c.f);
  target_ =
      Target{goal, c.f.position, c.f.cell, c.f.radius_m / res, c.f.node >= 0, c.f.cells, strategy};
  return Decision::goTo(goal, headingTowards(goal, c.f.look_at), strategy);
}

void GvdExplorer::addClassicFrontiers(const OccupancyGrid& map, Point2 robot) {
  const std::size_t gvd_frontiers = sets_.global.size();
  for (const Candidate& c : classicCandidates(detector_, map, robot, nullptr)) {
    if (c.cost_m >= kUnreachableCost_m) continue;
    bool shown = false;
    for (std::size_t k = 0; k < gvd_frontiers && !shown; ++k)
      shown = distance(sets_.global[k].f.look_at, c.f.look_at) <= options_.match_radius_m;
    if (!shown) sets_.global.push_back(c);
  }
}

Decision GvdExplorer::globalStrategy(const std::vector<Candidate>& candidates, Point2 robot,
                                     std::string_view strategy) {
  // Cluster: seeds in decreasing gain, each absorbing the unassigned frontiers within the radius.
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (candidates[a].gain_m2 != candidates[b].gain_m2)
      return candidates[a].gain_m2 > candidates[b].gain_m2;
    return candidates[a].cost_m < candidates[b].cost_m;
  });
  std::vector<std::uint8_t> taken(candidates.size(), 0);
  std::vector<std::size_t> reps;
  for (std::size_t k : order) {
    if (taken[k]) continue;
    taken[k] = 1;
    reps.push_back(k);
    for (std::size_t j = 0; j < candidates.size(); ++j)
      if (!taken[j] &&
          distance(candidates[j].f.position, candidates[k].f.position) <= options_.cluster_radius_m)
        taken[j] = 1;
    if (int(reps.size()) >= options_.max_clusters) break;
  }
  tour_.clear();
  std::size_t first = reps.front();
  if (options_.global_order == "greedy" || reps.size() == 1) {
    double best = kInf;
    for (std::size_t k : reps) {
      const double c = assignmentCost(candidates[k].cost_m, candidates[k].gain_m2,
                                      options_.lambda_global_m, options_.gamma);
      if (c < best) {
        best = c;
        first = k;
      }
    }
    tour_ = {robot, candidates[first].f.position};
  } else {
    const int n = int(reps.size()) + 1;
    CostMatrix costs(n);
    std::vector<Point2> pts;
    for (std::size_t k : reps) pts.push_back(candidates[k].f.position);
    for (int j = 1; j < n; ++j) costs.set(0, j, candidates[reps[std::size_t(j - 1)]].cost_m);
    if (options_.path_cost == "euclidean") {
      for (int i = 1; i < n; ++i)
        for (int j = 1; j < n; ++j)
          if (i != j) costs.set(i, j, distance(pts[std::size_t(i - 1)], pts[std::size_t(j - 1)]));
    } else {
      const GvdPlanner planner = pathPlanner();
      const auto m = planner.distanceMatrix(pts);
      for (int i = 1; i < n; ++i)
        for (int j = 1; j < n; ++j)
          if (i != j) {
            double d = m[std::size_t(i - 1)][std::size_t(j - 1)];
            // Unreachable on the diagram (another component): the straight line, scaled, keeps the
            // order sensible; the robot's own row decides reachability.
            if (!std::isfinite(d))
              d = 2.0 * distance(pts[std::size_t(i - 1)], pts[std::size_t(j - 1)]);
            costs.set(i, j, d);
          }
    }
    const Tour tour = colony_.solve(costs);
    first = reps[std::size_t(tour.order[1] - 1)];
    tour_.push_back(robot);
    for (std::size_t k = 1; k < tour.order.size(); ++k)
      tour_.push_back(pts[std::size_t(tour.order[k] - 1)]);
  }
  return goTo(candidates[first], strategy);
}

std::vector<GvdExplorer::Candidate> GvdExplorer::classicCandidates(
    WavefrontFrontierDetector& detector, const OccupancyGrid& map, Point2 robot,
    Leftovers* leftovers) {
  // Ranked by the 8-connected path length through known free space from the robot (the
  // wavefront's own reachability; the GVD often has no edge beside such a frontier).
  std::vector<double> path_m;
  const std::vector<HeuristicFrontier> classic = wavefrontFrontiers(
      detector, map, robot, 0.0, &path_m, leftovers ? &leftovers->steps : nullptr);
  const double res = map.geometry().resolution();
  std::vector<Candidate> out;
  for (std::size_t i = 0; i < classic.size(); ++i) {
    const HeuristicFrontier& f = classic[i];
    const double d =
        std::isfinite(path_m[i]) ? path_m[i] : kUnreachableCost_m + distance(robot, f.position);
    const Candidate c{f, d, double(f.cells.size()) * res * res, -1};
    if (!blacklist_.contains(map, f.position))
      out.push_back(c);
    else if (leftovers)
      (blacklist_.permanentlyContains(f.position) ? leftovers->given_up : leftovers->retry)
          .push_back(c);
  }
  return out;
}

std::vector<GvdExplorer::Candidate> GvdExplorer::viewCandidates(const OccupancyGrid& map,
                                                                Point2 robot,
                                                                const Leftovers& leftovers) {
  const GridGeometry& g = map.geometry();
  const double res = g.resolution();
  // Each pose is tried once (the blacklist's radius would rule out every other pose by a door
  // after one look; the robot stops within the goal tolerance, and through a door 2 cells wide
  // the pose next to it may see what it did not). The idle rule bounds the series.
  // A pose within the goal tolerance would be reached where the robot stands.
  const auto rejected = [&](Cell c) {
    return distance(g.centerOf(c), robot) < options_.view_min_distance_m ||
           tried_view_poses_.contains(worldCellKey(g, c));
  };
  // Long frontiers in tiles of twice the range: the targets are thinned per tile, and a pose
  // can be credited with all of a tile's.
  const int tile_cells = std::max(1, int(std::lround(2.0 * options_.view.range_m / res)));
  std::vector<const std::vector<Cell>*> frontiers;
  for (const auto* set : {&leftovers.given_up, &leftovers.retry})
    for (const Candidate& c : *set) frontiers.push_back(&c.f.cells);
  for (const std::vector<Cell>& cells : detector_.unstandable()) frontiers.push_back(&cells);
  std::vector<Candidate> out;
  for (const std::vector<Cell>* cells : frontiers)
    for (std::vector<Cell>& tile : splitIntoTiles(*cells, tile_cells)) {
      const auto pose = bestViewPose(map, detector_.standing(), tile, options_.view, rejected);
      if (!pose) continue;
      HeuristicFrontier f;
      f.cell = pose->cell;
      f.position = g.centerOf(pose->cell);
      f.radius_m = footprint_.inflation_m;
      f.unknown = pose->visible;
      f.look_at = pose->look_at_m;
      f.cells = std::move(tile);  // explored when none of them is a frontier cell any more
      const double step_m = double(leftovers.steps[g.index(pose->cell)]) * res;
      const double cost_m =
          std::isfinite(step_m) ? step_m : kUnreachableCost_m + distance(robot, f.position);
      out.push_back({std::move(f), cost_m, double(pose->visible) * res * res, -1});
    }
  return out;
}

void GvdExplorer::countIdleFallbackGoals(const DecisionContext& context) {
  if (!target_) return;
  if (target_->strategy != kFallback && target_->strategy != kLastLook &&
      target_->strategy != kView) {
    idle_fallback_goals_ = 0;  // the GVD or the pockets showed something: not leftovers
    fallback_known_cells_.reset();
    fallback_goals_unchanged_.clear();
    return;
  }
  const bool ended = context.reason == DecisionReason::kGoalReached ||
                     context.reason == DecisionReason::kGoalFailed;
  if (!ended || !fallback_known_cells_) return;
  const int needed = target_->strategy == kLastLook   ? options_.last_look_min_new_cells
                     : target_->strategy == kFallback ? options_.fallback_min_new_cells
                                                      : 0;
  const bool mapped = context.map.knownCellCount() > *fallback_known_cells_ + std::size_t(needed);
  idle_fallback_goals_ = mapped ? 0 : idle_fallback_goals_ + 1;
  fallback_known_cells_.reset();
}

bool GvdExplorer::fallbackGoesBack(const DecisionContext& context, const Decision& d) {
  if (!options_.fallback_finish_on_return || d.kind != Decision::Kind::kGoal) return false;
  // A return is a drive back. View poses beside the robot are each tried once, and the next
  // pose beside a door may see what one did not; a view pose across the map, back where the
  // robot looked before, ends as the last look there did (noisy soak plans 346 and 386 swung
  // 22 and 35 m between two such places until the stuck rule ended them).
  const double radius_m = 2.0 * options_.blacklist_radius_m;
  if (d.strategy == kView && distance(context.robot.position(), d.goal) <= radius_m) return false;
  // Asked again on the way to the same goal, the robot keeps on; it does not go back.
  if (context.reason == DecisionReason::kRequested && context.previous_goal &&
      distance(*context.previous_goal, d.goal) <= options_.blacklist_radius_m)
    return false;
  // A gain of no more than fallback_min_new_cells (noise, a few cells through a gap) leaves
  // the robot where it was: noisy soak plan 386 swung 35 m between two doors for 1400 s, a
  // handful of cells a trip.
  const std::size_t known = context.map.knownCellCount();
  const std::size_t slack = std::size_t(options_.fallback_min_new_cells);
  if (known > fallback_goals_known_cells_ + slack || known + slack < fallback_goals_known_cells_) {
    fallback_goals_unchanged_.clear();
    fallback_goals_known_cells_ = known;
  }
  // A leftover's goal moves by about the blacklist radius at each failure; the goal just
  // before is where the robot comes from, not a place it goes back to.
  for (std::size_t i = 0; i + 1 < fallback_goals_unchanged_.size(); ++i)
    if (distance(fallback_goals_unchanged_[i], d.goal) <= radius_m) return true;
  fallback_goals_unchanged_.push_back(d.goal);
  return false;
}

Decision GvdExplorer::decide(const DecisionContext& context, Profiler* profiler) {
  const OccupancyGrid& map = context.map;
  const Point2 robot = context.robot.position();
  const double t = context.time_s;
  if (!gvd_valid_ || gvd_.geometry() != map.geometry()) syncGvd(map, nullptr, profiler);

  // Failed, or reached while its frontier is still there (the goal cannot observe it): do not
  // come back until the map around it changed.
  const bool give_up =
      context.previous_goal &&
      (context.reason == DecisionReason::kGoalFailed ||
       (context.reason == DecisionReason::kGoalReached && target_ && !targetExplored()));
  if (give_up) {
    const Point2 goal = *context.previous_goal;
    blacklist_.add(map, goal);
    // Frontiers are checked by their position, and a GVD frontier's goal stands up to
    // approach_max_m from it: with the goal alone the same frontier was chosen again and failed
    // at once, thousands of times (turtlebot3_house_native, 9009 failed goals). Where the
    // goal's strike already covers the frontier, a second add would count a second strike.
    if (target_ && !blacklist_.contains(map, target_->frontier))
      blacklist_.add(map, target_->frontier);
  }
  countIdleFallbackGoals(context);
  // The frontier the robot was heading for when asked again on the way (hysteresis below).
  std::optional<Point2> heading_for;
  if (context.reason == DecisionReason::kRequested && target_) heading_for = target_->frontier;
  const bool keep_global =
      options_.keep_global_goal && heading_for && target_->strategy == kGlobal && !targetExplored();
  target_.reset();

  std::vector<HeuristicFrontier> local, global;
  {
    ScopedStage stage(profiler, "frontiers");
    if (options_.local_strategies) local = extractLocal(map, robot);
    global = extractGlobal(map, robot);
    stampLocal(local, t);
  }
  ScopedStage stage(profiler, "assignment");

  // Every frontier once: the local ones, then the global ones not already among them. A global
  // frontier near a remembered (reserved) local record is that local frontier.
  struct Item {
    HeuristicFrontier f;
    int record;
    bool in_window;
  };
  std::vector<Item> items;
  const double mr = options_.match_radius_m;
  auto nearestRecord = [&](Point2 p) {
    int best = -1;
    double bd = mr;
    for (std::size_t i = 0; i < records_.size(); ++i) {
      const double d = distance(records_[i].position, p);
      if (d <= bd) {
        bd = d;
        best = int(i);
      }
    }
    return best;
  };
  for (const HeuristicFrontier& f : local) items.push_back({f, nearestRecord(f.position), true});
  for (const HeuristicFrontier& f : global) {
    bool dup = false;
    for (const HeuristicFrontier& l : local) dup = dup || distance(l.position, f.position) <= mr;
    if (dup) continue;
    items.push_back({f, options_.local_strategies ? nearestRecord(f.position) : -1, false});
  }
  // Records without a frontier left are forgotten (no information gain: explored).
  {
    std::vector<int> remap(records_.size(), -1);
    std::vector<Record> kept;
    for (Item& it : items)
      if (it.record >= 0) {
        int& m = remap[std::size_t(it.record)];
        if (m < 0) {
          m = int(kept.size());
          kept.push_back(records_[std::size_t(it.record)]);
        }
        it.record = m;
      }
    records_ = std::move(kept);
  }

  std::vector<HeuristicFrontier> fs;
  for (const Item& it : items) fs.push_back(it.f);
  const std::vector<double> g = pathCosts(robot, fs);
  const double res = map.geometry().resolution();
  sets_ = {};
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Item& it = items[i];
    if (!std::isfinite(g[i])) continue;  // not reachable on the GVD
    if (it.f.node >= 0 && it.f.radius_m < footprint_.inflation_m) continue;  // cannot stand there
    if (blacklist_.contains(map, it.f.position)) continue;
    Candidate c{it.f, g[i],
                unknownCellsWithin(gvd_, it.f.look_at, options_.info_radius_m) * res * res,
                it.record};
    const bool is_new =
        it.record >= 0 && records_[std::size_t(it.record)].first_seen > last_decision_s_;
    const bool near_by_path =
        options_.realtime_max_path_m <= 0.0 || g[i] <= options_.realtime_max_path_m;
    if (it.in_window && near_by_path && (is_new || options_.realtime_frontiers == "window")) {
      sets_.current.push_back(c);  // just extracted: > delta unknown cells, no pruning
      continue;
    }
    const bool has_gain = c.gain_m2 > options_.min_gain_cells * res * res;
    if (!has_gain) continue;  // pruned before the local and global strategies (paper)
    // A reserved frontier far away by path belongs to another sub-area: the global strategy
    // orders it with the rest (see local_max_path_m).
    const bool local_by_path =
        options_.local_max_path_m <= 0.0 || g[i] <= options_.local_max_path_m;
    if (it.record >= 0 && local_by_path)
      sets_.local.push_back(c);
    else
      sets_.global.push_back(c);
  }
  last_decision_s_ = t;

  // The current target, asked again on the way: another must cost switch_margin_m less.
  auto isHeadingFor = [&](const Candidate& c) {
    return heading_for && distance(c.f.position, *heading_for) <= mr;
  };
  auto headingForBonus = [&](const Candidate& c) {
    return isHeadingFor(c) ? options_.switch_margin_m : 0.0;
  };
  auto best = [&](const std::vector<Candidate>& set, double lambda) {
    std::size_t b = 0;
    double bc = kInf;
    for (std::size_t i = 0; i < set.size(); ++i) {
      const double c = assignmentCost(set[i].cost_m, set[i].gain_m2, lambda, options_.gamma) -
                       headingForBonus(set[i]);
      if (c < bc) {
        bc = c;
        b = i;
      }
    }
    return b;
  };
  // The classic frontiers of the pocket window (see the header), searched at most once.
  const bool pockets_on = options_.pocket_window_m > 0.0 && options_.frontiers == "gvd";
  std::optional<std::vector<Candidate>> window_pockets;
  auto pockets = [&]() -> const std::vector<Candidate>& {
    if (window_pockets) return *window_pockets;
    ScopedStage s(profiler, "pockets");
    window_pockets.emplace();
    std::vector<double> path_m;
    const std::vector<HeuristicFrontier> fs =
        wavefrontFrontiers(detector_, map, robot, options_.pocket_window_m, &path_m);
    for (std::size_t i = 0; i < fs.size(); ++i)
      if (!blacklist_.contains(map, fs[i].position))
        window_pockets->push_back({fs[i], path_m[i], 0.0, -1});
    return *window_pockets;
  };
  // Pockets the robot passes (see the header): the nearest within pass_radius_m of path joins
  // V_current, unless a real-time GVD frontier shows the same opening.
  if (pockets_on && options_.pass_radius_m > 0.0) {
    const Candidate* nearest = nullptr;
    double nearest_cost = kInf;
    for (const Candidate& c : pockets()) {
      if (!(c.cost_m <= options_.pass_radius_m)) continue;
      // The pocket the robot heads for stays a candidate even where a GVD frontier now shows
      // it: the switch margin keeps only a target that is still a candidate, and the frontier
      // that shows a pocket may stand beyond its opening, metres of path further. Dropped, it
      // lost to another pocket; on the way there the same befell that one (soak plan 47: two
      // pockets 1.2 m away in turn, 2.3 m apart, swapped every 4.6 s for 420 s, neither
      // reached, stuck at coverage 0.10).
      bool shown = false;
      for (const Candidate& r : sets_.current)
        shown = shown || distance(r.f.look_at, c.f.look_at) <= options_.match_radius_m;
      const double cost = c.cost_m - headingForBonus(c);
      if ((!shown || isHeadingFor(c)) && cost < nearest_cost) {
        nearest = &c;
        nearest_cost = cost;
      }
    }
    if (nearest) sets_.current.push_back(*nearest);
  }
  if (!sets_.current.empty()) {
    tour_.clear();
    const Candidate& c = sets_.current[best(sets_.current, options_.lambda_realtime_m)];
    return goTo(c, c.f.node < 0 ? kPassing : kRealtime);
  }
  // Pockets in the window the GVD does not show (see the header): before leaving the area.
  if (pockets_on) {
    const Candidate* nearest = nullptr;
    for (const Candidate& c : pockets()) {
      const double d = distance(robot, c.f.position);
      if (!nearest || d < distance(robot, nearest->f.position)) nearest = &c;
    }
    if (nearest) {
      tour_.clear();
      sets_.local.push_back(*nearest);
      return goTo(sets_.local.back(), kPocket);
    }
  }
  if (!sets_.local.empty()) {
    tour_.clear();
    return goTo(sets_.local[best(sets_.local, options_.lambda_local_m)], kLocal);
  }
  if (!sets_.global.empty()) {
    if (options_.global_pockets && options_.frontiers == "gvd") addClassicFrontiers(map, robot);
    const Candidate* kept = keep_global ? nearestWithin(sets_.global, *heading_for, mr) : nullptr;
    if (kept) {
      if (!tour_.empty()) tour_.front() = robot;  // the rest of the tour solved before holds
      return goTo(*kept, kGlobal);
    }
    return globalStrategy(sets_.global, robot, kGlobal);
  }

  // Fallback: classic frontiers the GVD does not show (narrow passages, low clearance).
  tour_.clear();
  if (options_.fallback_to_wavefront) {
    Leftovers leftovers;
    sets_.global = classicCandidates(detector_, map, robot, &leftovers);
    std::string_view strategy = kFallback;
    // Then a frontier whose goal could not see it (blacklisted), or with nowhere to stand near
    // it, is looked at from where the robot sees it (view_poses).
    if (sets_.global.empty() && options_.view_poses) {
      sets_.global = viewCandidates(map, robot, leftovers);
      strategy = kView;
    }
    // Before finishing, as Nearest does: a blacklisted frontier not given up for good is tried
    // again (the entry may have come from a goal beside it that could not see it, and nothing
    // around that goal changes any more); every retry that fails again is one more strike.
    if (sets_.global.empty()) {
      sets_.global = std::move(leftovers.retry);
      strategy = kFallback;
    }
    if (sets_.global.empty() && options_.last_look) {
      for (const Candidate& c : classicCandidates(last_look_detector_, map, robot, nullptr))
        if (opensOntoUnknown(map, c.f, options_.last_look_depth_m)) sets_.global.push_back(c);
      strategy = kLastLook;
    }
    if (!sets_.global.empty()) {
      if (options_.fallback_idle_goals > 0) {
        if (idle_fallback_goals_ >= options_.fallback_idle_goals) return Decision::finished();
        if (!fallback_known_cells_) fallback_known_cells_ = map.knownCellCount();  // one pass
      }
      // The pockets left at the end lie scattered over the map: ordered as the global
      // strategy orders clusters (an open-path tour from the robot), or the nearest first.
      std::size_t b = 0;
      for (std::size_t i = 1; i < sets_.global.size(); ++i)
        if (sets_.global[i].cost_m < sets_.global[b].cost_m) b = i;
      const Decision d = options_.fallback_order == "tsp"
                             ? globalStrategy(sets_.global, robot, strategy)
                             : goTo(sets_.global[b], strategy);
      if (fallbackGoesBack(context, d)) return Decision::finished();
      if (strategy == kView)
        tried_view_poses_.insert(worldCellKey(map.geometry(), map.geometry().cellOf(d.goal)));
      return d;
    }
  }
  return Decision::finished();
}

ExplorerPicture GvdExplorer::picture() const {
  ExplorerPicture p;
  if (!gvd_.empty()) {
    const auto& mask = gvd_.gvdMask();
    for (std::size_t i = 0; i < mask.size(); ++i)
      if (mask[i]) p.gvd_cells.push_back(gvd_.geometry().cellAt(i));
  }
  for (const Candidate& c : sets_.current) p.local_frontiers.push_back(c.f.position);
  for (const Candidate& c : sets_.local) p.local_frontiers.push_back(c.f.position);
  for (const Candidate& c : sets_.global) p.global_frontiers.push_back(c.f.position);
  p.tour = tour_;
  return p;
}

}  // namespace gvdx
