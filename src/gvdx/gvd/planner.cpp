#include "gvdx/gvd/planner.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "gvdx/common/parallel.h"
#include "gvdx/gvd/synthetic.h"

namespace gvdx {

namespace {

constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr double kSqrt2 = 1.4142135623730951;

using HeapItem = std::pair<double, std::int32_t>;
using MinHeap = std::priority_queue<HeapItem, std::vector<HeapItem>, std::greater<HeapItem>>;

// The graph searches start at the nodes an attachment (GvdPlanner::Attachment) reached, at its
// costs (cells) in metres.
template <class Attachment>
void seedNodes(const Attachment& from, double res, std::vector<double>& dist, MinHeap& heap) {
  for (const auto& [node, cost] : from.nodes) {
    const double d = cost * res;
    if (d < dist[std::size_t(node)]) {
      dist[std::size_t(node)] = d;
      heap.push({d, node});
    }
  }
}

}  // namespace

struct GvdPlanner::Attachment {
  bool valid = false;
  CellBox window;
  std::vector<float> dist;                    // cells, per window cell
  std::vector<std::int32_t> parent;           // window index, -1 at the source
  std::vector<std::pair<int, double>> nodes;  // (graph node, cost in cells)
  double target_cost = kUnreachable;          // cells, when the target cell was reached directly
  std::int32_t local(Cell c) const {
    return (c.y - window.y0) * window.width() + (c.x - window.x0);
  }
  Cell global(std::int32_t li) const {
    return {window.x0 + li % window.width(), window.y0 + li / window.width()};
  }
  /// Cells from the source to c (inclusive).
  std::vector<Cell> cellsTo(Cell c) const {
    std::vector<Cell> out;
    for (std::int32_t li = local(c); li >= 0; li = parent[std::size_t(li)])
      out.push_back(global(li));
    std::reverse(out.begin(), out.end());
    return out;
  }
};

GvdPlanner::GvdPlanner(const Gvd& gvd, GvdPlannerOptions options) : gvd_(gvd), options_(options) {
  const double r =
      std::max(0.0, options_.robot_radius_m) / (gvd.empty() ? 1.0 : gvd.geometry().resolution());
  min_sq_ = std::int64_t(std::ceil(r * r - 1e-9));
}

bool GvdPlanner::traversable(Cell c) const {
  if (gvd_.empty() || !gvd_.geometry().contains(c) || gvd_.isObstacle(c)) return false;
  const std::int32_t s = gvd_.sqDistance(c);
  return s == kInfiniteSqDistance || std::int64_t(s) >= min_sq_;
}

bool GvdPlanner::segmentClear(Point2 a, Point2 b) const {
  const GridGeometry& g = gvd_.geometry();
  const Point2 ga = g.toGrid(a), gb = g.toGrid(b);
  int x = int(std::floor(ga.x)), y = int(std::floor(ga.y));
  const int ex = int(std::floor(gb.x)), ey = int(std::floor(gb.y));
  const double dx = gb.x - ga.x, dy = gb.y - ga.y;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double tdx = dx != 0 ? std::abs(1.0 / dx) : inf, tdy = dy != 0 ? std::abs(1.0 / dy) : inf;
  double tx = dx != 0 ? (sx > 0 ? (x + 1 - ga.x) : (ga.x - x)) * tdx : inf;
  double ty = dy != 0 ? (sy > 0 ? (y + 1 - ga.y) : (ga.y - y)) * tdy : inf;
  for (int guard = 0; guard < 4 * (g.width() + g.height()) + 8; ++guard) {
    if (!traversable({x, y})) return false;
    if (x == ex && y == ey) return true;
    if (std::abs(tx - ty) < 1e-12) {  // through a corner: both side cells count
      if (!traversable({x + sx, y}) || !traversable({x, y + sy})) return false;
      x += sx;
      y += sy;
      tx += tdx;
      ty += tdy;
    } else if (tx < ty) {
      x += sx;
      tx += tdx;
    } else {
      y += sy;
      ty += tdy;
    }
    if (tx > 1.0 + tdx && ty > 1.0 + tdy) break;
  }
  return traversable({ex, ey}) && x == ex && y == ey;
}

GvdPlanner::Attachment GvdPlanner::attach(Cell c, const Cell* target) const {
  Attachment a;
  const GridGeometry& g = gvd_.geometry();
  if (!traversable(c)) return a;
  const GvdGraph& graph = gvd_.graph();
  const int r = std::max(1, g.cellsCeil(options_.connect_radius_m));
  a.window = CellBox{c.x, c.y, c.x + 1, c.y + 1}.grown(r).clippedTo(g);
  const std::size_t n = a.window.area();
  a.dist.assign(n, std::numeric_limits<float>::infinity());
  a.parent.assign(n, -1);
  a.valid = true;
  // The window's cells and a ring around it (a diagonal move's side cells may lie in the
  // ring), traversable() and inside the window as two bits, read by offset in the search.
  constexpr std::uint8_t kTraversable = 1, kInWindow = 2;
  const int pw = a.window.width() + 2;
  std::vector<std::uint8_t> cells(std::size_t(pw) * std::size_t(a.window.height() + 2));
  for (int y = a.window.y0 - 1, i = 0; y <= a.window.y1; ++y)
    for (int x = a.window.x0 - 1; x <= a.window.x1; ++x, ++i)
      cells[std::size_t(i)] = std::uint8_t((traversable({x, y}) ? kTraversable : 0) |
                                           (a.window.contains({x, y}) ? kInWindow : 0));
  const auto padded = [&](Cell q) {
    return std::size_t(q.y - a.window.y0 + 1) * std::size_t(pw) +
           std::size_t(q.x - a.window.x0 + 1);
  };
  MinHeap heap;
  a.dist[std::size_t(a.local(c))] = 0.0f;
  heap.push({0.0, a.local(c)});
  const double radius_cells = double(r);
  const double robot_r = options_.robot_radius_m;
  while (!heap.empty()) {
    const auto [d, li] = heap.top();
    heap.pop();
    if (d > a.dist[std::size_t(li)]) continue;
    if (d > radius_cells) break;
    const Cell cell = a.global(li);
    const int node = graph.nodeAtIndex(std::int32_t(g.index(cell)));
    if (node >= 0 && graph.nodes()[std::size_t(node)].radius_m >= robot_r - 1e-12)
      a.nodes.emplace_back(node, d);
    if (target && cell == *target) a.target_cost = d;
    const std::uint8_t* at = cells.data() + padded(cell);
    for (int k = 0; k < 8; ++k) {
      if (at[kDy[k] * pw + kDx[k]] != (kTraversable | kInWindow)) continue;
      if (k % 2 == 1 && !(at[kDx[k]] & at[kDy[k] * pw] & kTraversable))
        continue;  // no corner cutting
      const Cell nb{cell.x + kDx[k], cell.y + kDy[k]};
      const double nd = d + (k % 2 ? kSqrt2 : 1.0);
      const std::int32_t nl = a.local(nb);
      if (nd < a.dist[std::size_t(nl)]) {
        a.dist[std::size_t(nl)] = float(nd);
        a.parent[std::size_t(nl)] = li;
        heap.push({float(nd), nl});
      }
    }
  }
  return a;
}

template <class Visit>
void GvdPlanner::forPassableEdges(int u, Visit&& visit) const {
  const GvdGraph& graph = gvd_.graph();
  const double robot_r = options_.robot_radius_m - 1e-12;
  for (std::uint32_t ei : graph.incident(u)) {
    const GvdEdge& e = graph.edges()[ei];
    if (e.min_clearance_m >= robot_r) visit(ei, graph.other(e, u), e.length_m);
  }
}

template <class Settle>
std::vector<double> GvdPlanner::dijkstra(const Attachment& from, std::vector<int>* pred_edge,
                                         Settle&& settle) const {
  const std::size_t nn = gvd_.graph().nodeCount();
  std::vector<double> dist(nn, kUnreachable);
  if (pred_edge) pred_edge->assign(nn, -1);
  MinHeap heap;
  seedNodes(from, gvd_.geometry().resolution(), dist, heap);
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > dist[std::size_t(u)]) continue;
    if (!settle(u, d)) break;
    forPassableEdges(u, [&, d = d](std::uint32_t ei, int v, double length_m) {
      const double nd = d + length_m;
      if (nd < dist[std::size_t(v)]) {
        dist[std::size_t(v)] = nd;
        if (pred_edge) (*pred_edge)[std::size_t(v)] = int(ei);
        heap.push({nd, v});
      }
    });
  }
  return dist;
}

std::vector<double> GvdPlanner::graphDijkstra(const Attachment& from, std::vector<int>* pred_edge,
                                              const std::vector<double>* goal_cost,
                                              int* best_node) const {
  double best = kUnreachable;
  if (best_node) *best_node = -1;
  return dijkstra(from, pred_edge, [&](int u, double d) {
    if (!goal_cost) return true;
    if (d >= best) return false;
    const double gc = (*goal_cost)[std::size_t(u)];
    if (d + gc < best) {
      best = d + gc;
      *best_node = u;
    }
    return true;
  });
}

const ChainGraph& GvdPlanner::chains() const {
  return gvd_.chains(options_.robot_radius_m - 1e-12);
}

std::vector<std::pair<int, double>> GvdPlanner::seeds(const Attachment& from) const {
  const double res = gvd_.geometry().resolution();
  std::vector<std::pair<int, double>> out;
  out.reserve(from.nodes.size());
  for (const auto& [node, cost] : from.nodes) out.push_back({node, cost * res});
  return out;
}

// Keeps, from each point, only the farthest point ahead it sees (bounded look-ahead, searched
// from the far end: a blocked segment stops at its first blocked cell, so this is cheap).
void GvdPlanner::shortcutVisible(std::vector<Point2>& pts) const {
  std::vector<Point2> out{pts.front()};
  std::size_t i = 0;
  const std::size_t n = pts.size();
  while (i + 1 < n) {
    std::size_t j = i + 1;
    for (std::size_t k = std::min(n - 1, i + 400); k >= i + 2; --k)
      if (segmentClear(pts[i], pts[k])) {
        j = k;
        break;
      }
    out.push_back(pts[j]);
    i = j;
  }
  pts = std::move(out);
}

// Pulls each corner towards the chord of its neighbours as far as both segments stay clear: the
// GVD runs mid-way between obstacles, the shortest path hugs the inner corners.
void GvdPlanner::pullCorners(std::vector<Point2>& pts) const {
  for (int iter = 0; iter < 12 && pts.size() > 2; ++iter) {
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      const Point2 a = pts[i - 1], b = pts[i + 1], v = pts[i];
      const Point2 ab = b - a;
      const double l2 = ab.x * ab.x + ab.y * ab.y;
      double u = l2 > 0 ? ((v.x - a.x) * ab.x + (v.y - a.y) * ab.y) / l2 : 0.0;
      u = std::clamp(u, 0.0, 1.0);
      const Point2 target = a + u * ab;
      double lo = 0.0, hi = 1.0;
      if (segmentClear(a, target) && segmentClear(target, b)) {
        lo = 1.0;
      } else {
        for (int k = 0; k < 6; ++k) {
          const double mid = 0.5 * (lo + hi);
          const Point2 q = v + mid * (target - v);
          if (segmentClear(a, q) && segmentClear(q, b))
            lo = mid;
          else
            hi = mid;
        }
      }
      pts[i] = v + lo * (target - v);
    }
    shortcutVisible(pts);
  }
}

// Partial shortcuts between points anywhere on the path (deterministic sampling): removes the
// detours the corner moves cannot, e.g. a GVD junction off the straight way to a door.
void GvdPlanner::sampledShortcuts(std::vector<Point2>& pts) const {
  SeededRng rng(0x5eedu);
  std::vector<double> cum;
  for (int k = 0; k < 300 && pts.size() > 2; ++k) {
    cum.assign(pts.size(), 0.0);
    for (std::size_t i = 1; i < pts.size(); ++i) cum[i] = cum[i - 1] + distance(pts[i - 1], pts[i]);
    const double total = cum.back();
    double s1 = rng.uniform01() * total, s2 = rng.uniform01() * total;
    if (s1 > s2) std::swap(s1, s2);
    auto seg = [&](double sv) {
      const std::size_t i = std::size_t(std::upper_bound(cum.begin(), cum.end(), sv) - cum.begin());
      return std::min(std::max<std::size_t>(i, 1), pts.size() - 1);  // segment (i-1, i)
    };
    const std::size_t i1 = seg(s1), i2 = seg(s2);
    if (i1 == i2) continue;
    auto at = [&](double sv, std::size_t i) {
      const double l = cum[i] - cum[i - 1];
      const double t = l > 0 ? (sv - cum[i - 1]) / l : 0.0;
      return pts[i - 1] + t * (pts[i] - pts[i - 1]);
    };
    const Point2 p1 = at(s1, i1), p2 = at(s2, i2);
    if (!segmentClear(p1, p2)) continue;
    std::vector<Point2> out(pts.begin(), pts.begin() + std::ptrdiff_t(i1));
    out.push_back(p1);
    out.push_back(p2);
    out.insert(out.end(), pts.begin() + std::ptrdiff_t(i2), pts.end());
    pts = std::move(out);
  }
}

void GvdPlanner::finish(GvdPath& path) const {
  if (options_.smooth && path.points.size() > 2) {
    shortcutVisible(path.points);
    pullCorners(path.points);
    sampledShortcuts(path.points);
  }
  path.length_m = 0.0;
  for (std::size_t i = 1; i < path.points.size(); ++i)
    path.length_m += distance(path.points[i - 1], path.points[i]);
  path.success = true;
}

GvdPath GvdPlanner::freeSpacePath(Cell s, Cell goal, Point2 start, Point2 goal_pt) const {
  GvdPath path;
  const GridGeometry& g = gvd_.geometry();
  const std::size_t n = g.cellCount();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::int32_t> parent(n, -1);
  MinHeap heap;
  auto h = [&](Cell c) {
    const double dx = std::abs(c.x - goal.x), dy = std::abs(c.y - goal.y);
    return std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
  };
  const std::int32_t si = std::int32_t(g.index(s)), gi = std::int32_t(g.index(goal));
  dist[std::size_t(si)] = 0.0f;
  heap.push({h(s), si});
  bool found = false;
  while (!heap.empty()) {
    const auto [f, ci] = heap.top();
    heap.pop();
    const Cell c = g.cellAt(std::size_t(ci));
    const double d = dist[std::size_t(ci)];
    if (f > d + h(c) + 1e-9) continue;  // stale entry
    if (ci == gi) {
      found = true;
      break;
    }
    for (int k = 0; k < 8; ++k) {
      const Cell nb{c.x + kDx[k], c.y + kDy[k]};
      if (!traversable(nb)) continue;
      if (k % 2 == 1 && (!traversable({c.x + kDx[k], c.y}) || !traversable({c.x, c.y + kDy[k]})))
        continue;
      const double nd = d + (k % 2 ? kSqrt2 : 1.0);
      const std::size_t ni = g.index(nb);
      if (nd < dist[ni] - 1e-9) {
        dist[ni] = nd;
        parent[ni] = ci;
        heap.push({nd + h(nb), std::int32_t(ni)});
      }
    }
  }
  if (!found) {
    path.failure = "no path: the goal is not reachable from the start";
    return path;
  }
  std::vector<Point2> pts;
  for (std::int32_t ci = gi; ci >= 0; ci = parent[std::size_t(ci)])
    pts.push_back(g.centerOf(g.cellAt(std::size_t(ci))));
  std::reverse(pts.begin(), pts.end());
  if (pts.size() == 1) pts.push_back(goal_pt);
  pts.front() = start;
  pts.back() = goal_pt;
  path.points = std::move(pts);
  path.via_free_space = true;
  finish(path);
  return path;
}

bool GvdPlanner::validate(Point2 start, Point2 goal, GvdPath& path) const {
  if (gvd_.empty()) {
    path.failure = "no path: the map is empty";
    return false;
  }
  const GridGeometry& g = gvd_.geometry();
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || !g.contains(start)) {
    path.failure = "no path: the start lies outside the map";
    return false;
  }
  if (!std::isfinite(goal.x) || !std::isfinite(goal.y) || !g.contains(goal)) {
    path.failure = "no path: the goal lies outside the map";
    return false;
  }
  if (!traversable(g.cellOf(start))) {
    path.failure =
        "no path: the start is in an obstacle, unknown space or closer than the robot radius to "
        "one";
    return false;
  }
  if (!traversable(g.cellOf(goal))) {
    path.failure =
        "no path: the goal is in an obstacle, unknown space or closer than the robot radius to one";
    return false;
  }
  return true;
}

GvdPath GvdPlanner::planFreeSpace(Point2 start, Point2 goal) const {
  GvdPath path;
  if (!validate(start, goal, path)) return path;
  const GridGeometry& g = gvd_.geometry();
  path = freeSpacePath(g.cellOf(start), g.cellOf(goal), start, goal);
  path.via_free_space = false;
  return path;
}

GvdPath GvdPlanner::plan(Point2 start, Point2 goal) const {
  GvdPath path;
  if (!validate(start, goal, path)) return path;
  const GridGeometry& g = gvd_.geometry();
  const Cell s = g.cellOf(start), t = g.cellOf(goal);
  const Attachment as = attach(s, &t);
  const Attachment ag = attach(t, nullptr);
  const GvdGraph& graph = gvd_.graph();
  std::vector<double> goal_cost(graph.nodeCount(), kUnreachable);
  const double res = g.resolution();
  for (const auto& [node, cost] : ag.nodes)
    goal_cost[std::size_t(node)] = std::min(goal_cost[std::size_t(node)], cost * res);
  std::vector<int> pred;
  int best_node = -1;
  const std::vector<double> dist = graphDijkstra(as, &pred, &goal_cost, &best_node);
  const double graph_cost = best_node >= 0
                                ? dist[std::size_t(best_node)] + goal_cost[std::size_t(best_node)]
                                : kUnreachable;
  const double direct_cost = as.target_cost * res;
  if (direct_cost <= graph_cost && std::isfinite(direct_cost)) {
    std::vector<Cell> cells = as.cellsTo(t);
    for (const Cell& c : cells) path.points.push_back(g.centerOf(c));
  } else if (std::isfinite(graph_cost)) {
    // Graph nodes from best_node back to an attached start node.
    std::vector<int> edges_back;
    int u = best_node;
    while (pred[std::size_t(u)] >= 0) {
      const int ei = pred[std::size_t(u)];
      edges_back.push_back(ei);
      u = graph.other(graph.edges()[std::size_t(ei)], u);
    }
    const int first_node = u;
    for (const Cell& c : as.cellsTo(graph.nodes()[std::size_t(first_node)].cell))
      path.points.push_back(g.centerOf(c));
    int cur = first_node;
    for (auto it = edges_back.rbegin(); it != edges_back.rend(); ++it) {
      const GvdEdge& e = graph.edges()[std::size_t(*it)];
      const auto cells = graph.edgeCells(e);
      if (e.a == cur) {
        for (std::int32_t ci : cells) path.points.push_back(g.centerOf(g.cellAt(std::size_t(ci))));
      } else {
        for (auto ci = cells.rbegin(); ci != cells.rend(); ++ci)
          path.points.push_back(g.centerOf(g.cellAt(std::size_t(*ci))));
      }
      cur = graph.other(e, cur);
      path.points.push_back(graph.nodes()[std::size_t(cur)].position);
    }
    std::vector<Cell> tail = ag.cellsTo(graph.nodes()[std::size_t(best_node)].cell);
    for (auto c = tail.rbegin() + 1; c < tail.rend(); ++c) path.points.push_back(g.centerOf(*c));
    if (tail.size() <= 1) {
      // best_node is the goal cell itself: nothing to add.
    }
  } else if (options_.free_space_fallback) {
    return freeSpacePath(s, t, start, goal);
  } else {
    path.failure = "no path on the GVD between start and goal";
    return path;
  }
  if (path.points.empty()) path.points.push_back(g.centerOf(s));
  path.points.front() = start;
  if (path.points.size() == 1)
    path.points.push_back(goal);
  else
    path.points.back() = goal;
  finish(path);
  return path;
}

std::vector<double> GvdPlanner::distancesToNodes(Point2 from) const {
  const std::size_t nn = gvd_.empty() ? 0 : gvd_.graph().nodeCount();
  if (nn == 0 || !gvd_.geometry().contains(from)) return std::vector<double>(nn, kUnreachable);
  const Attachment a = attach(gvd_.geometry().cellOf(from), nullptr);
  if (!a.valid) return std::vector<double>(nn, kUnreachable);
  return chains().distances(seeds(a));
}

std::vector<double> GvdPlanner::distancesToNodes(Point2 from, const std::vector<int>& nodes) const {
  std::vector<double> out(nodes.size(), kUnreachable);
  if (gvd_.empty() || nodes.empty() || !gvd_.geometry().contains(from)) return out;
  const Attachment a = attach(gvd_.geometry().cellOf(from), nullptr);
  if (!a.valid) return out;
  return chains().distancesTo(seeds(a), nodes);
}

std::vector<double> GvdPlanner::distancesToNodesWithin(Point2 from, const std::vector<int>& nodes,
                                                       double radius_m) const {
  std::vector<double> out(nodes.size(), kUnreachable);
  if (gvd_.empty() || nodes.empty() || !gvd_.geometry().contains(from)) return out;
  const Attachment a = attach(gvd_.geometry().cellOf(from), nullptr);
  if (!a.valid) return out;
  // Dijkstra over the graph's nodes as the chains' search adds the lengths (d + l, node by
  // node), so the distances are the same to the bit; it stops at the radius, or once every
  // listed node is settled.
  std::vector<std::uint8_t> wanted(gvd_.graph().nodeCount(), 0);
  std::size_t left = 0;
  for (int node : nodes) {
    left += wanted[std::size_t(node)] ? 0 : 1;
    wanted[std::size_t(node)] = 1;
  }
  const std::vector<double> dist = dijkstra(a, nullptr, [&](int u, double d) {
    return d <= radius_m && !(wanted[std::size_t(u)] && --left == 0);
  });
  // A node whose distance is at most the radius was settled: every node that near is popped
  // before the search stops, and a tentative distance is never below the final one.
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const double d = dist[std::size_t(nodes[k])];
    out[k] = d <= radius_m ? d : kBeyond;
  }
  return out;
}

std::vector<double> GvdPlanner::distances(Point2 from, const std::vector<Point2>& to) const {
  std::vector<double> out(to.size(), kUnreachable);
  if (gvd_.empty() || !gvd_.geometry().contains(from)) return out;
  const GridGeometry& g = gvd_.geometry();
  const Cell s = g.cellOf(from);
  const Attachment a = attach(s, nullptr);
  if (!a.valid) return out;
  const std::vector<double> d = chains().distances(seeds(a));
  for (std::size_t i = 0; i < to.size(); ++i) {
    if (!g.contains(to[i])) continue;
    const Cell t = g.cellOf(to[i]);
    if (a.window.contains(t) && std::isfinite(a.dist[std::size_t(a.local(t))]))
      out[i] = a.dist[std::size_t(a.local(t))] * g.resolution();
    const Attachment at = attach(t, nullptr);
    for (const auto& [node, cost] : at.nodes)
      out[i] = std::min(out[i], d[std::size_t(node)] + cost * g.resolution());
  }
  return out;
}

std::vector<std::vector<double>> GvdPlanner::distanceMatrix(const std::vector<Point2>& points,
                                                            int threads) const {
  const std::size_t m = points.size();
  std::vector<std::vector<double>> out(m, std::vector<double>(m, kUnreachable));
  if (gvd_.empty()) return out;
  const GridGeometry& g = gvd_.geometry();
  const ChainGraph& graph = chains();  // built here, before the threads read it
  std::vector<Attachment> att(m);
  forEachOnThreads(m, threads, [&](std::size_t i) {
    if (g.contains(points[i])) att[i] = attach(g.cellOf(points[i]), nullptr);
  });
  // Each row needs the distances of the nodes the points attach to, no others: point j's
  // nodes are wanted[first[j]...].
  std::vector<int> wanted;
  std::vector<std::size_t> first;
  for (const Attachment& a : att) {
    first.push_back(wanted.size());
    for (const auto& [node, cost] : a.nodes) wanted.push_back(node);
  }
  forEachOnThreads(m, threads, [&](std::size_t i) {
    if (!att[i].valid) return;
    out[i][i] = 0.0;
    const std::vector<double> d = graph.distancesTo(seeds(att[i]), wanted);
    for (std::size_t j = 0; j < m; ++j) {
      if (j == i || !att[j].valid) continue;
      const Cell t = g.cellOf(points[j]);
      double best = kUnreachable;
      if (att[i].window.contains(t) && std::isfinite(att[i].dist[std::size_t(att[i].local(t))]))
        best = att[i].dist[std::size_t(att[i].local(t))] * g.resolution();
      for (std::size_t k = 0; k < att[j].nodes.size(); ++k)
        best = std::min(best, d[first[j] + k] + att[j].nodes[k].second * g.resolution());
      out[i][j] = best;
    }
  });
  // Symmetrize (both directions are valid paths; keep the shorter).
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j) out[i][j] = out[j][i] = std::min(out[i][j], out[j][i]);
  return out;
}

}  // namespace gvdx
