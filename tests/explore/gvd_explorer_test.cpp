#include "gvdx/explore/gvd/gvd_explorer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "../sim/test_maps.h"
#include "gvdx/explore/disc_count_cache.h"
#include "gvdx/explore/gvd/path_costs.h"
#include "gvdx/explore/heuristic_frontiers.h"
#include "gvdx/gvd/synthetic.h"
#include "gvdx/sim/simulation.h"

namespace gvdx {
namespace {

// A 20 m x 2.8 m corridor (rows 21..48 free, walls in rows 20 and 49, columns 0 and 199) with
// unknown space above and below. A gap in a wall row (cells made unknown) is an opening onto
// unknown space: a frontier. Closing it (cells made occupied) explores it.
struct Corridor {
  OccupancyGrid map{GridGeometry(200, 70, 0.1), kUnknown};
  Corridor() {
    for (int y = 20; y <= 49; ++y)
      for (int x = 0; x < 200; ++x)
        map.at({x, y}) = (y == 20 || y == 49 || x == 0 || x == 199) ? kOccupied : kFree;
  }
  void setGap(int x0, bool top, std::int8_t value) {
    for (int x = x0; x < x0 + 10; ++x) map.at({x, top ? 49 : 20}) = value;
  }
  void open(int x0, bool top) { setGap(x0, top, kUnknown); }
  // A 0.6 m gap in the top wall at x = 3.0 m: 6 unknown boundary cells, so no GVD frontier with
  // delta 8, but a classic frontier (>= 0.5 m): a pocket.
  void openPocket() {
    for (int x = 30; x < 36; ++x) map.at({x, 49}) = kUnknown;
  }
  void close(int x0, bool top) { setGap(x0, top, kOccupied); }
};

constexpr int kP1 = 28, kP2 = 45, kP3 = 150, kP4 = 10;  // gap starts (cells)

GvdExplorerOptions sceneOptions() {
  GvdExplorerOptions o;
  o.frontiers.delta = 3;
  o.frontiers.window_m = 8.0;
  o.fallback.enabled = true;
  return o;
}

Footprint footprint() {
  return {0.18, 0.28};
}

MapChange everything(const OccupancyGrid& map) {
  return {CellBox::of(map.geometry()), nullptr, false};
}

Decision decideAt(GvdExplorer& e, const OccupancyGrid& map, Point2 robot, double t,
                  DecisionReason reason, std::optional<Point2> previous = {}) {
  e.observe(map, everything(map), {robot.x, robot.y, 0.0}, t, nullptr);
  DecisionContext ctx{map, {robot.x, robot.y, 0.0}, t, reason, previous};
  return e.decide(ctx, nullptr);
}

// decideAt, with the decision's stages timed into profiler.
Decision decideProfiledAt(GvdExplorer& e, const OccupancyGrid& map, Point2 robot, double t,
                          DecisionReason reason, std::optional<Point2> previous,
                          Profiler& profiler) {
  e.observe(map, everything(map), {robot.x, robot.y, 0.0}, t, nullptr);
  DecisionContext ctx{map, {robot.x, robot.y, 0.0}, t, reason, previous};
  return e.decide(ctx, &profiler);
}

// --- Algorithm 1 ---------------------------------------------------------------------------

TEST(HeuristicFrontiers, NodesNearOneBoundaryFuseIntoOneFrontier) {
  Corridor c;
  c.open(kP1, true);
  Gvd gvd;
  gvd.build(c.map);
  HeuristicFrontierOptions o{3, 2.0};
  // Several nodes see the opening on their own...
  int seeing = 0;
  for (const GvdNode& n : gvd.graph().nodes())
    if (countBoundaryUnknown(gvd, n.cell, n.radius_m / 0.1, o.disc_margin_cells) > o.delta)
      ++seeing;
  EXPECT_GE(seeing, 2);
  // ...and fuse into one frontier, beside the opening.
  const auto fs = globalHeuristicFrontiers(gvd, o);
  ASSERT_EQ(fs.size(), 1u);
  EXPECT_NEAR(fs[0].position.x, (kP1 + 5) * 0.1, 1.5);
  EXPECT_GT(fs[0].look_at.y, fs[0].position.y);  // it faces the opening
}

TEST(HeuristicFrontiers, NodeWithDeltaOrFewerUnknownCellsIsDropped) {
  Corridor c;
  for (int x = kP1; x < kP1 + 3; ++x) c.map.at({x, 49}) = kUnknown;  // 3 unknown boundary cells
  Gvd gvd;
  gvd.build(c.map);
  EXPECT_TRUE(globalHeuristicFrontiers(gvd, {3, 2.0}).empty());   // 3 <= delta
  EXPECT_EQ(globalHeuristicFrontiers(gvd, {2, 2.0}).size(), 1u);  // 3 > delta
}

TEST(HeuristicFrontiers, UnknownBehindAWallDoesNotCount) {
  Corridor c;  // everything beyond the walls is unknown, but only walls border the free space
  Gvd gvd;
  gvd.build(c.map);
  EXPECT_TRUE(globalHeuristicFrontiers(gvd, {0, 2.0}).empty());
}

TEST(HeuristicFrontiers, LocalVersionSeesOnlyTheWindow) {
  Corridor c;
  c.open(kP1, true);
  c.open(kP3, true);
  Gvd gvd;
  gvd.build(c.map);
  HeuristicFrontierOptions o{3, 2.0};
  EXPECT_EQ(globalHeuristicFrontiers(gvd, o).size(), 2u);
  const auto local = localHeuristicFrontiers(gvd, {2.0, 3.5}, 8.0, o);
  ASSERT_EQ(local.size(), 1u);
  EXPECT_LT(local[0].position.x, 6.0);
}

void expectSameFrontiers(const std::vector<HeuristicFrontier>& a,
                         const std::vector<HeuristicFrontier>& b, int scan) {
  ASSERT_EQ(a.size(), b.size()) << "scan " << scan;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].node, b[i].node) << "scan " << scan;
    EXPECT_EQ(a[i].cell, b[i].cell) << "scan " << scan;
    EXPECT_EQ(a[i].unknown, b[i].unknown) << "scan " << scan;
    EXPECT_EQ(a[i].look_at.x, b[i].look_at.x) << "scan " << scan;  // exactly: the same sums
    EXPECT_EQ(a[i].look_at.y, b[i].look_at.y) << "scan " << scan;
  }
}

// Algorithm 1 as the paper states it, every pair compared: the nodes seeing more than delta
// unknown boundary cells, by decreasing radius (then unknown count, then cell index), each not
// yet fused giving a frontier and fusing every later node within its radius.
std::vector<int> fusedByEveryPair(const Gvd& gvd, const HeuristicFrontierOptions& o) {
  const auto& nodes = gvd.graph().nodes();
  std::vector<std::pair<int, int>> order;  // node, unknown count
  for (int i = 0; i < int(nodes.size()); ++i) {
    const GvdNode& n = nodes[std::size_t(i)];
    if (!std::isfinite(n.radius_m)) continue;
    const int unknown = countBoundaryUnknown(gvd, n.cell, n.radius_m / 0.1, o.disc_margin_cells);
    if (unknown > o.delta) order.emplace_back(i, unknown);
  }
  std::sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
    const GvdNode &na = nodes[std::size_t(a.first)], &nb = nodes[std::size_t(b.first)];
    if (na.radius_m != nb.radius_m) return na.radius_m > nb.radius_m;
    if (a.second != b.second) return a.second > b.second;
    return gvd.geometry().index(na.cell) < gvd.geometry().index(nb.cell);
  });
  std::vector<int> out;
  std::vector<bool> fused(order.size(), false);
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (fused[k]) continue;
    const GvdNode& n = nodes[std::size_t(order[k].first)];
    out.push_back(order[k].first);
    for (std::size_t j = k + 1; j < order.size(); ++j) {
      const Point2 d = nodes[std::size_t(order[j].first)].position - n.position;
      fused[j] = fused[j] || d.x * d.x + d.y * d.y <= n.radius_m * n.radius_m + 1e-12;
    }
  }
  return out;
}

// Over an exploration (a room map revealed scan by scan), Algorithm 1 through the cache, which
// reads a disc again only where cell states changed, gives exactly the frontiers of reading
// every disc, globally and in a window around the replay's robot; and the fusion, which looks
// for the nodes within a radius in buckets of the map, fuses the nodes comparing every pair does.
TEST(HeuristicFrontiers, DiscCountCacheGivesTheFrontiersOfReadingEveryDisc) {
  DiscCountCache cache;
  const HeuristicFrontierOptions o{8, 2.0};
  const OccupancyGrid truth = makeRoomMap(240, 160, 9);
  ExplorationReplay replay(truth, 50, 4);
  Gvd gvd;
  gvd.build(replay.known());
  CellBox changed;
  int scans = 0, with_frontiers = 0;
  while (replay.step(&changed) && scans < 300) {
    gvd.update(replay.known(), changed);
    cache.changed(gvd.geometry(), changed);
    const auto fresh = globalHeuristicFrontiers(gvd, o);
    expectSameFrontiers(globalHeuristicFrontiers(gvd, o, cache), fresh, scans);
    std::vector<int> fresh_nodes;
    for (const HeuristicFrontier& f : fresh) fresh_nodes.push_back(f.node);
    EXPECT_EQ(fresh_nodes, fusedByEveryPair(gvd, o)) << "scan " << scans;
    const Point2 at = truth.geometry().centerOf(replay.path()[replay.position() - 1]);
    expectSameFrontiers(localHeuristicFrontiers(gvd, at, 6.0, o, cache),
                        localHeuristicFrontiers(gvd, at, 6.0, o), scans);
    with_frontiers += !fresh.empty();
    ++scans;
  }
  EXPECT_GT(scans, 50);
  EXPECT_GT(with_frontiers, 25);  // the comparison saw frontiers, not only empty lists
  EXPECT_GT(cache.size(), 0u);    // and counted through the cache
}

// The global extraction through the cache looks again only at the nodes the graph wrote and
// those whose discs the map changed in since it last ran. Read every few scans, with window
// extractions (which count through the same cache) between, on an exploration with rooms
// revealed and, now and then, cells hidden again (so that counts fall as well as rise), it
// gives the frontiers of reading every disc.
TEST(HeuristicFrontiers, GlobalExtractionsReadEveryFewScansStayExact) {
  const HeuristicFrontierOptions o{4, 2.0};
  const OccupancyGrid truth = makeRoomMap(240, 160, 11);
  ExplorationReplay replay(truth, 40, 3);
  OccupancyGrid known = replay.known();
  Gvd gvd;
  gvd.build(known);
  DiscCountCache cache;
  SeededRng rng(5);
  CellBox changed;
  int scans = 0, compared = 0, with_frontiers = 0;
  while (replay.step(&changed) && scans < 240) {
    known = replay.known();
    if (scans % 7 == 3) {  // a patch of known cells hidden again for a scan
      const int x = rng.uniform(0, 230), y = rng.uniform(0, 150);
      const CellBox hidden{x, y, x + 10, y + 10};
      for (int cy = hidden.y0; cy < hidden.y1; ++cy)
        for (int cx = hidden.x0; cx < hidden.x1; ++cx) known.at({cx, cy}) = kUnknown;
      changed.unite(hidden);
    }
    if (scans % 7 == 4) changed = CellBox::of(known.geometry());  // the patch back
    gvd.update(known, changed);
    cache.changed(gvd.geometry(), changed);
    const Point2 at = truth.geometry().centerOf(replay.path()[replay.position() - 1]);
    expectSameFrontiers(localHeuristicFrontiers(gvd, at, 6.0, o, cache),
                        localHeuristicFrontiers(gvd, at, 6.0, o), scans);
    if (scans % 3 == 2) {
      const auto fresh = globalHeuristicFrontiers(gvd, o);
      expectSameFrontiers(globalHeuristicFrontiers(gvd, o, cache), fresh, scans);
      with_frontiers += !fresh.empty();
      ++compared;
    }
    ++scans;
  }
  EXPECT_GT(compared, 40);
  EXPECT_GT(with_frontiers, 20);
}

// A room map's exploration replayed for 40 scans, and the Gvd of what they saw.
struct RoomsAfter40Scans {
  OccupancyGrid truth = makeRoomMap(240, 160, 9);
  ExplorationReplay replay{truth, 50, 4};
  Gvd gvd;
  RoomsAfter40Scans() {
    for (int i = 0; i < 40 && replay.step(nullptr); ++i) {
    }
    gvd.build(replay.known());
  }
};

// The cache's counts for other inputs between two global extractions (a window read with
// another margin, a slot asked for another cell) and a negative delta leave the global
// extraction exactly that of reading every disc.
TEST(HeuristicFrontiers, GlobalExtractionsStayExactWhateverTheCacheWasAskedBetween) {
  RoomsAfter40Scans scene;
  const Gvd& gvd = scene.gvd;
  DiscCountCache cache;
  const HeuristicFrontierOptions o{4, 2.0};
  const auto fresh = globalHeuristicFrontiers(gvd, o);
  ASSERT_FALSE(fresh.empty());
  expectSameFrontiers(globalHeuristicFrontiers(gvd, o, cache), fresh, 0);
  for (const HeuristicFrontier& f : fresh)  // the windows round the frontiers, margin 4
    (void)localHeuristicFrontiers(gvd, f.position, 6.0, HeuristicFrontierOptions{4, 4.0}, cache);
  expectSameFrontiers(globalHeuristicFrontiers(gvd, o, cache), fresh, 1);
  for (std::size_t i = 0; i < gvd.graph().nodeCount(); i += 3)  // slots asked for other cells
    (void)cache.count(gvd, int(i), gvd.graph().nodes()[(i + 7) % gvd.graph().nodeCount()].cell, 3.0,
                      2.0, nullptr);
  expectSameFrontiers(globalHeuristicFrontiers(gvd, o, cache), fresh, 2);
  const HeuristicFrontierOptions every{-1, 2.0};
  expectSameFrontiers(globalHeuristicFrontiers(gvd, every, cache),
                      globalHeuristicFrontiers(gvd, every), 3);
}

// A slot keeps the count of the cell it was last asked for: asked for another cell (the graph
// gave the node's index to another node), a new radius, or a cell whose disc the map changed
// in, it counts again, and the counts it gives are countBoundaryUnknown's all along.
TEST(HeuristicFrontiers, DiscCountCacheCountsStayExactWhenItsSlotsChangeHands) {
  RoomsAfter40Scans scene;
  Gvd& gvd = scene.gvd;
  ExplorationReplay& replay = scene.replay;
  std::vector<Cell> cells;
  for (int y = 2; y < 158; y += 2)
    for (int x = 2; x < 238; x += 2) cells.push_back({x, y});
  const auto expectExact = [&](DiscCountCache& cache, std::size_t slots, double grow) {
    int with_unknown = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const double radius_cells = grow + double(i % 7);
      Point2 cached{}, fresh{};
      const int n = cache.count(gvd, int(i % slots), cells[i], radius_cells, 2.0, &cached);
      ASSERT_EQ(n, countBoundaryUnknown(gvd, cells[i], radius_cells, 2.0, &fresh)) << i;
      EXPECT_EQ(cached.x, fresh.x);
      EXPECT_EQ(cached.y, fresh.y);
      with_unknown += n > 0;
    }
    EXPECT_GT(with_unknown, 100);  // the comparison saw discs with unknown cells
  };
  DiscCountCache cache;
  expectExact(cache, cells.size(), 1.0);  // counted, a slot per cell
  EXPECT_EQ(cache.size(), cells.size());
  expectExact(cache, cells.size(), 1.0);  // read back
  expectExact(cache, cells.size(), 2.0);  // new radii
  expectExact(cache, 97, 1.0);            // 97 slots change hands over and over
  // The map changes: discs that read the changed cells are counted again.
  CellBox changed;
  for (int i = 0; i < 30 && replay.step(&changed); ++i) {
    gvd.update(replay.known(), changed);
    cache.changed(gvd.geometry(), changed);
  }
  expectExact(cache, cells.size(), 1.0);
}

// --- The strategies (paper, Fig. 5) ----------------------------------------------------------

// The paper's Fig. 5 read literally: V_current holds only the frontiers first extracted since the
// previous decision, and no pocket step.
GvdExplorerOptions papersFig5Options() {
  GvdExplorerOptions o = sceneOptions();
  o.sets.realtime = "new";
  o.pockets.enabled = false;
  o.passing_pockets.enabled = false;
  return o;
}

TEST(GvdExplorer, StrategiesRunInThePapersOrderAndEndFinished) {
  Corridor c;
  c.open(kP1, true);   // f_p1: near, in the window
  c.open(kP2, false);  // f_p2: in the window, farther
  c.open(kP3, true);   // f_p3: outside the window: global
  GvdExplorer e(footprint(), papersFig5Options(), 1);
  const Point2 start{2.0, 3.5};

  // (a) f_p1 and f_p2 are real-time local frontiers, f_p3 global: the nearest real-time one wins.
  Decision d = decideAt(e, c.map, start, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_EQ(d.strategy, "realtime_local");
  EXPECT_NEAR(d.goal.x, (kP1 + 5) * 0.1, 1.0);
  EXPECT_EQ(e.lastSets().current.size(), 2u);
  EXPECT_EQ(e.lastSets().global.size(), 1u);

  // (b) f_p1 explored, a new f_p4 appeared: f_p4 (real-time) before f_p2 (reserved).
  c.close(kP1, true);
  c.open(kP4, false);
  const Point2 at_p1{(kP1 + 5) * 0.1, 3.5};
  d = decideAt(e, c.map, at_p1, 2.0, DecisionReason::kGoalReached, d.goal);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_EQ(d.strategy, "realtime_local");
  EXPECT_NEAR(d.goal.x, (kP4 + 5) * 0.1, 1.0);
  EXPECT_EQ(e.lastSets().current.size(), 1u);
  EXPECT_EQ(e.lastSets().local.size(), 1u);

  // No real-time frontier left: the reserved local one, f_p2.
  c.close(kP4, false);
  d = decideAt(e, c.map, {(kP4 + 5) * 0.1, 3.5}, 3.0, DecisionReason::kGoalReached, d.goal);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_EQ(d.strategy, "local");
  EXPECT_NEAR(d.goal.x, (kP2 + 5) * 0.1, 1.0);

  // No local frontier left: the global one, f_p3, with a tour from the robot.
  c.close(kP2, false);
  d = decideAt(e, c.map, {(kP2 + 5) * 0.1, 3.5}, 4.0, DecisionReason::kGoalReached, d.goal);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_EQ(d.strategy, "global");
  EXPECT_NEAR(d.goal.x, (kP3 + 5) * 0.1, 1.0);
  EXPECT_FALSE(e.picture().tour.empty());

  // All three sets empty (and no classic frontier either): finished.
  c.close(kP3, true);
  d = decideAt(e, c.map, {(kP3 + 5) * 0.1, 3.5}, 5.0, DecisionReason::kGoalReached, d.goal);
  EXPECT_EQ(d.kind, Decision::Kind::kFinished);
}

TEST(GvdExplorer, WindowModeTakesTheNearestFrontierOfTheCurrentExtraction) {
  // realtime_frontiers = window (the default): every frontier of the current local extraction
  // is real-time, so an older one nearby wins over a new one farther away.
  Corridor c;
  c.open(kP1, true);
  GvdExplorer e(footprint(), sceneOptions(), 1);
  Decision d = decideAt(e, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.strategy, "realtime_local");
  // Asked again at x = 5 m (1.7 m past it), a new opening has appeared at x = 8.5 m (3.5 m on).
  c.open(80, false);
  d = decideAt(e, c.map, {5.0, 3.5}, 2.0, DecisionReason::kRequested, d.goal);
  ASSERT_EQ(d.strategy, "realtime_local");
  EXPECT_EQ(e.lastSets().current.size(), 2u);
  EXPECT_NEAR(d.goal.x, (kP1 + 5) * 0.1, 1.0);
  // Read literally ("new"), the new opening wins although it is no nearer.
  GvdExplorer literal(footprint(), papersFig5Options(), 1);
  c.close(80, false);
  d = decideAt(literal, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
  c.open(80, false);
  d = decideAt(literal, c.map, {5.0, 3.5}, 2.0, DecisionReason::kRequested, d.goal);
  EXPECT_EQ(d.strategy, "realtime_local");
  EXPECT_NEAR(d.goal.x, 8.5, 1.0);
}

TEST(GvdExplorer, AFrontierInTheWindowBehindAWallIsNotRealTime) {
  // Two parallel corridors (y 0.1-2.5 m and 3.0-5.9 m) joined only at their far end (x > 18.5 m),
  // an opening onto unknown space in the upper one's top wall at x = 2-3 m. The robot stands in
  // the lower corridor at x = 2 m: the opening is 4 m away and inside the 8 m window, but about
  // 36 m away by path. It is reserved, not real-time: it must not preempt everything on the way.
  OccupancyGrid map{GridGeometry(200, 70, 0.1), kUnknown};
  for (int y = 0; y <= 59; ++y)
    for (int x = 0; x < 200; ++x) {
      const bool outer = y == 0 || y == 59 || x == 0 || x == 199;
      const bool divider = y >= 25 && y <= 29 && x < 185;
      map.at({x, y}) = outer || divider ? kOccupied : kFree;
    }
  for (int x = 20; x < 30; ++x) map.at({x, 59}) = kUnknown;
  GvdExplorerOptions options = sceneOptions();
  options.pockets.enabled = false;
  options.passing_pockets.enabled = false;  // the GVD frontier alone
  GvdExplorer limited(footprint(), options, 1);
  const Decision d = decideAt(limited, map, {2.0, 1.2}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_NE(d.strategy, "realtime_local");
  EXPECT_TRUE(limited.lastSets().current.empty());
  EXPECT_NEAR(d.goal.x, 2.5, 1.0);  // still the only frontier
  EXPECT_GT(d.goal.y, 3.0);
  options.path_limits.realtime_max_path_m =
      0.0;  // the paper's rule: every window frontier is real-time
  GvdExplorer literal(footprint(), options, 1);
  EXPECT_EQ(decideAt(literal, map, {2.0, 1.2}, 1.0, DecisionReason::kStart).strategy,
            "realtime_local");
}

TEST(GvdExplorer, AReservedFrontierFarAwayByPathIsLeftToTheGlobalStrategy) {
  // The opening at x = 4.5-5.5 m is seen from the start (a real-time frontier, then a reserved
  // one). From x = 18.5 m it is outside the window and about 13.5 m away by path: beyond
  // local_max_path_m (12 m) it is ordered by the global strategy, not taken as the nearest
  // reserved frontier.
  Corridor c;
  c.open(kP2, false);
  GvdExplorerOptions o = sceneOptions();
  GvdExplorer e(footprint(), o, 1);
  Decision d = decideAt(e, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.strategy, "realtime_local");
  // Asked again far down the corridor (a failed or reached goal would blacklist the opening).
  d = decideAt(e, c.map, {18.5, 3.5}, 2.0, DecisionReason::kRequested, d.goal);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_EQ(d.strategy, "global");
  EXPECT_TRUE(e.lastSets().local.empty());
  EXPECT_NEAR(d.goal.x, (kP2 + 5) * 0.1, 1.0);
  // Without the limit (the paper's rule) it stays a reserved local frontier.
  o.path_limits.local_max_path_m = 0.0;
  GvdExplorer literal(footprint(), o, 1);
  d = decideAt(literal, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
  d = decideAt(literal, c.map, {18.5, 3.5}, 2.0, DecisionReason::kRequested, d.goal);
  EXPECT_EQ(d.strategy, "local");
  EXPECT_NEAR(d.goal.x, (kP2 + 5) * 0.1, 1.0);
}

TEST(GvdExplorer, PocketInTheWindowIsVisitedBeforeLeaving) {
  // A 0.6 m gap holds 6 unknown boundary cells: no GVD frontier with delta 8, but a classic
  // frontier (>= 0.5 m). The only GVD frontier is 12 m away (global).
  Corridor c;
  c.openPocket();
  c.open(kP3, true);
  GvdExplorerOptions o = sceneOptions();
  o.frontiers.delta = 8;              // the paper's default: the pocket shows no GVD frontier
  o.passing_pockets.enabled = false;  // the pocket step alone (the passing step is tested below)
  GvdExplorer e(footprint(), o, 1);
  Decision d = decideAt(e, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_EQ(d.strategy, "pocket");
  EXPECT_NEAR(d.goal.x, 3.3, 0.6);
  // Without the pocket step (nor the global tour's pockets) the robot leaves for the far
  // frontier first.
  o.pockets.enabled = false;
  o.passing_pockets.enabled = false;
  o.global_pockets.enabled = false;
  GvdExplorer no_pockets(footprint(), o, 1);
  d = decideAt(no_pockets, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
  EXPECT_EQ(d.strategy, "global");
  EXPECT_NEAR(d.goal.x, (kP3 + 5) * 0.1, 1.5);
}

TEST(GvdExplorer, EnclosedPocketsRuleOutAFrontierOntoASmallClosedRegionOnly) {
  // The 0.6 m gap at x = 3.0 m (a classic frontier only, delta 8) and a GVD frontier, the
  // 1 m opening at x = 15 m. Behind the gap, a closed outline leaves 0.06 m^2 unknown (the
  // inside of a box the laser saw but for its near side): with the policy the robot does not
  // go there but to the opening; without, it clears the pocket first. Behind the opening the
  // unknown runs to the map's edge, so the policy never rules it out.
  Corridor c;
  c.openPocket();
  c.open(kP3, true);
  for (int x = 29; x <= 36; ++x) c.map.at({x, 50}) = kOccupied;
  GvdExplorerOptions o = sceneOptions();
  o.frontiers.delta = 8;
  GvdExplorer plain(footprint(), o, 1);
  Decision d = decideAt(plain, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_NEAR(d.goal.x, 3.3, 0.6);
  o.classic.max_enclosed_unknown_m2 = 0.5;
  GvdExplorer e(footprint(), o, 1);
  d = decideAt(e, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_NEAR(d.goal.x, (kP3 + 5) * 0.1, 1.5);
  // The opening explored, nothing is left: finished, the pocket unvisited.
  c.close(kP3, true);
  EXPECT_EQ(decideAt(e, c.map, d.goal, 60.0, DecisionReason::kGoalReached, d.goal).kind,
            Decision::Kind::kFinished);
  // A closed region larger than max_enclosed_unknown_m2 (1.3 m^2 here) may hold space worth
  // the trip.
  for (int x = 29; x <= 36; ++x) c.map.at({x, 50}) = kUnknown;
  for (int x = 24; x <= 41; ++x) c.map.at({x, 58}) = kOccupied;
  for (int y = 50; y <= 58; ++y) c.map.at({24, y}) = c.map.at({41, y}) = kOccupied;
  GvdExplorer large(footprint(), o, 1);
  d = decideAt(large, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_NEAR(d.goal.x, 3.3, 0.6);
}

TEST(GvdExplorer, TheGlobalTourTakesAPocketLeftBehind) {
  // The 0.6 m gap at x = 3.0 m (no GVD frontier with delta 8) and an opening at x = 15-16 m
  // (a global GVD frontier); the robot at x = 8 m has neither in its window nor its pocket
  // window. The open tour from the robot is shorter through the pocket (4.7 + 12 m against
  // 7.5 + 12 m), so with global_pockets the global strategy goes there first; without, the
  // pocket waits for the fallback after the opening, 12 m back.
  Corridor c;
  c.openPocket();
  c.open(kP3, true);
  GvdExplorerOptions o = sceneOptions();
  o.frontiers.delta = 8;  // the paper's default: the pocket shows no GVD frontier
  GvdExplorer e(footprint(), o, 1);
  Decision d = decideAt(e, c.map, {8.0, 3.5}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_EQ(d.strategy, "global");
  EXPECT_EQ(e.lastSets().global.size(), 2u);
  EXPECT_NEAR(d.goal.x, 3.3, 0.6);
  o.global_pockets.enabled = false;
  GvdExplorer gvd_only(footprint(), o, 1);
  d = decideAt(gvd_only, c.map, {8.0, 3.5}, 1.0, DecisionReason::kStart);
  EXPECT_EQ(d.strategy, "global");
  EXPECT_EQ(gvd_only.lastSets().global.size(), 1u);
  EXPECT_NEAR(d.goal.x, (kP3 + 5) * 0.1, 1.0);
}

// The path costs are searched out to the path limits (16 m) only: a frontier farther along the
// GVD is global whatever its cost, and until the global strategy orders it its cost is left
// unmeasured; a global decision measures it, to the bit as a search over the whole graph does.
TEST(GvdExplorer, MeasuresTheCostsOfFarFrontiersForTheGlobalStrategyOnly) {
  Corridor c;
  c.open(180, true);  // 18-19 m: beyond both path limits of a robot at 1 m
  c.open(kP1, true);  // 2.8-3.8 m: real-time
  GvdExplorer e(footprint(), sceneOptions(), 1);
  const Point2 robot{1.0, 3.5};
  Decision d = decideAt(e, c.map, robot, 1.0, DecisionReason::kStart);
  EXPECT_EQ(d.strategy, "realtime_local");
  ASSERT_EQ(e.lastSets().global.size(), 1u);
  EXPECT_EQ(e.lastSets().global[0].cost_m, kFartherCost_m);
  c.close(kP1, true);
  d = decideAt(e, c.map, robot, 2.0, DecisionReason::kGoalReached, d.goal);
  EXPECT_EQ(d.strategy, "global");
  ASSERT_EQ(e.lastSets().global.size(), 1u);
  const GvdCandidate& far = e.lastSets().global[0];
  const std::vector<double> full = gvdPathCosts(e.gvd(), footprint(), robot, {far.f});
  EXPECT_EQ(far.cost_m, full[0]);
  EXPECT_GT(far.cost_m, 16.0);
  EXPECT_LT(far.cost_m, 19.0);
}

// A frontier beyond both path limits waits in V_global unmeasured while a nearer strategy
// decides. When the decision comes to V_global, the frontier behind a gap narrower than the robot
// (0.2 m: no diagram through it) leaves the set and the run is finished (the fallback off); the
// same frontier behind a 1.2 m gap is the global goal, its cost and gain measured.
TEST(GvdExplorer, AFarFrontierTheGvdDoesNotReachIsNoGlobalGoal) {
  for (const int gap_cells : {2, 12}) {
    Corridor c;
    for (int y = 21; y < 49; ++y)
      c.map.at({100, y}) = y >= 34 && y < 34 + gap_cells ? kFree : kOccupied;
    c.open(180, true);
    c.open(kP1, true);
    GvdExplorerOptions o = sceneOptions();
    o.fallback.enabled = false;
    GvdExplorer e(footprint(), o, 1);
    const Point2 robot{1.0, 3.5};
    Decision d = decideAt(e, c.map, robot, 1.0, DecisionReason::kStart);
    EXPECT_EQ(d.strategy, "realtime_local") << gap_cells;
    ASSERT_EQ(e.lastSets().global.size(), 1u) << gap_cells;
    EXPECT_EQ(e.lastSets().global[0].cost_m, kFartherCost_m) << gap_cells;
    c.close(kP1, true);
    d = decideAt(e, c.map, robot, 2.0, DecisionReason::kGoalReached, d.goal);
    if (gap_cells == 2) {
      EXPECT_EQ(d.kind, Decision::Kind::kFinished);
      EXPECT_TRUE(e.lastSets().global.empty());
      continue;
    }
    EXPECT_EQ(d.strategy, "global");
    ASSERT_EQ(e.lastSets().global.size(), 1u);
    EXPECT_GT(e.lastSets().global[0].cost_m, 16.0);
    EXPECT_LT(e.lastSets().global[0].cost_m, 20.0);
    EXPECT_GT(e.lastSets().global[0].gain_m2, 0.0);
  }
}

// A frontier in the window whose path runs longer than the local limit (12 m) but within the
// real-time one (16 m) is real-time, its cost measured: a wall along the corridor's middle from
// its west end to x = 7 m, the robot west in the southern lane, the opening north of the
// northern lane beside it, 2 m away in a straight line and about 13 m round the wall's end.
TEST(GvdExplorer, MeasuresTheCostsOfWindowFrontiersOutToTheRealTimeLimit) {
  Corridor c;
  for (int x = 0; x < 70; ++x) c.map.at({x, 35}) = kOccupied;
  c.open(20, true);  // 2.0-3.0 m
  GvdExplorer e(footprint(), sceneOptions(), 1);
  const Point2 robot{1.5, 2.8};
  const Decision d = decideAt(e, c.map, robot, 1.0, DecisionReason::kStart);
  EXPECT_EQ(d.strategy, "realtime_local");
  ASSERT_EQ(e.lastSets().current.size(), 1u);
  const GvdCandidate& round = e.lastSets().current[0];
  EXPECT_GT(round.cost_m, 12.0);
  EXPECT_LT(round.cost_m, 16.0);
  EXPECT_EQ(round.cost_m, gvdPathCosts(e.gvd(), footprint(), robot, {round.f})[0]);
}

TEST(GvdExplorer, PocketBesideTheRobotJoinsTheRealTimeFrontiers) {
  // The 0.6 m gap (no GVD frontier with delta 8) about 1.3 m from the robot, and a real opening
  // (a GVD frontier) 3 m on, both in the window: the pocket is the nearer real-time candidate.
  Corridor c;
  c.openPocket();
  c.open(kP2, false);
  GvdExplorerOptions o = sceneOptions();
  o.frontiers.delta = 8;  // the paper's default: the pocket shows no GVD frontier
  GvdExplorer e(footprint(), o, 1);
  Decision d = decideAt(e, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_EQ(d.strategy, "passing");
  EXPECT_NEAR(d.goal.x, 3.3, 0.6);
  EXPECT_EQ(e.lastSets().current.size(), 2u);
  // Beyond passing_pockets.radius_m (or with the policy off) the pocket waits and the opening is
  // taken.
  for (double radius_m : {0.0, 0.8}) {
    o.passing_pockets.enabled = radius_m > 0.0;
    o.passing_pockets.radius_m = radius_m > 0.0 ? radius_m : 1.0;
    GvdExplorer far(footprint(), o, 1);
    d = decideAt(far, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
    EXPECT_EQ(d.strategy, "realtime_local") << radius_m;
    EXPECT_NEAR(d.goal.x, (kP2 + 5) * 0.1, 1.0) << radius_m;
  }
}

TEST(GvdExplorer, APocketIsClearedBeforeAGoalTakesTheRobotAway) {
  // The 0.6 m gap (no GVD frontier with delta 8) about 3.5 m of path behind the robot, beyond
  // the passing radius, and a real opening 9 m ahead. The other steps that take pockets (pockets,
  // global_pockets) and the path limits are off: the opening is the only candidate of the
  // sets, and leaving for it would leave the pocket for the end of the run.
  Corridor c;
  c.openPocket();
  c.open(kP3, true);
  GvdExplorerOptions o = sceneOptions();
  o.frontiers.delta = 8;
  o.frontiers.window_m = 16.0;
  for (bool* off : {&o.pockets.enabled, &o.global_pockets.enabled, &o.path_limits.enabled})
    *off = false;
  o.departure_pockets.enabled = true;
  GvdExplorer e(footprint(), o, 1);
  Decision d = decideAt(e, c.map, {6.5, 3.5}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_EQ(d.strategy, "departure");
  EXPECT_NEAR(d.goal.x, 3.3, 0.6);
  // Off, with the goal less than leave_m from the pocket, or the pocket beyond radius_m: the
  // opening.
  for (int variant = 0; variant < 3; ++variant) {
    GvdExplorerOptions v = o;
    if (variant == 0) v.departure_pockets.enabled = false;
    if (variant == 1) v.departure_pockets.leave_m = 14.0;
    if (variant == 2) v.departure_pockets.radius_m = 2.0;
    GvdExplorer stays(footprint(), v, 1);
    d = decideAt(stays, c.map, {6.5, 3.5}, 1.0, DecisionReason::kStart);
    EXPECT_NE(d.strategy, "departure") << variant;
    EXPECT_NEAR(d.goal.x, (kP3 + 5) * 0.1, 1.0) << variant;
  }
}

TEST(GvdExplorer, NewRealTimeFrontierPreemptsAGlobalGoal) {
  Corridor c;
  c.open(kP3, true);
  GvdExplorer e(footprint(), sceneOptions(), 1);
  Decision d = decideAt(e, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.strategy, "global");
  // Driving on, the robot discovers an opening beside it.
  Pose2 robot{6.0, 3.5, 0.0};
  c.open(60, false);
  EXPECT_TRUE(e.observe(c.map, everything(c.map), robot, 2.0, nullptr));
  DecisionContext ctx{c.map, robot, 2.0, DecisionReason::kRequested, d.goal};
  d = e.decide(ctx, nullptr);
  EXPECT_EQ(d.strategy, "realtime_local");
  EXPECT_NEAR(d.goal.x, 6.5, 1.0);
}

TEST(GvdExplorer, FinishedOnAFullyKnownMap) {
  Corridor c;
  GvdExplorer e(footprint(), sceneOptions(), 1);
  EXPECT_EQ(decideAt(e, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart).kind,
            Decision::Kind::kFinished);
}

TEST(GvdExplorer, FailedGoalIsNotChosenAgainUntilTheMapAroundItChanges) {
  Corridor c;
  c.open(kP1, true);
  c.open(kP2, false);
  GvdExplorer e(footprint(), sceneOptions(), 1);
  const Point2 start{2.0, 3.5};
  const Decision first = decideAt(e, c.map, start, 1.0, DecisionReason::kStart);
  ASSERT_EQ(first.kind, Decision::Kind::kGoal);
  // It failed: the other frontier is chosen, however often the explorer is asked.
  Decision d = decideAt(e, c.map, start, 2.0, DecisionReason::kGoalFailed, first.goal);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_GT(distance(d.goal, first.goal), 1.0);
  d = decideAt(e, c.map, start, 3.0, DecisionReason::kRequested, d.goal);
  EXPECT_GT(distance(d.goal, first.goal), 1.0);
  // The map around the failed goal changes (the opening widens): it may be chosen again.
  for (int x = kP1 - 4; x < kP1; ++x) c.map.at({x, 49}) = kUnknown;
  for (int x = kP1 - 4; x < kP1 + 14; ++x) c.map.at({x, 48}) = kUnknown;
  d = decideAt(e, c.map, start, 4.0, DecisionReason::kRequested, d.goal);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_LT(distance(d.goal, first.goal), 1.0);
}

TEST(GvdExplorer, WithTheBlacklistOffAFailedGoalIsChosenAgain) {
  // The paper has no blacklist: the same scene as above, the lowest-cost frontier again.
  Corridor c;
  c.open(kP1, true);
  c.open(kP2, false);
  GvdExplorerOptions o = sceneOptions();
  o.blacklist.enabled = false;
  GvdExplorer e(footprint(), o, 1);
  const Point2 start{2.0, 3.5};
  const Decision first = decideAt(e, c.map, start, 1.0, DecisionReason::kStart);
  ASSERT_EQ(first.kind, Decision::Kind::kGoal);
  const Decision d = decideAt(e, c.map, start, 2.0, DecisionReason::kGoalFailed, first.goal);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_LT(distance(d.goal, first.goal), 0.2);
}

TEST(GvdExplorer, WithTheApproachOffTheGoalIsTheFrontiersNode) {
  Corridor c;
  c.open(kP2, false);
  GvdExplorerOptions o = sceneOptions();
  o.pockets.enabled = false;
  o.passing_pockets.enabled = false;
  for (bool approach : {true, false}) {
    o.approach.enabled = approach;
    GvdExplorer e(footprint(), o, 1);
    const Decision d = decideAt(e, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
    ASSERT_EQ(d.kind, Decision::Kind::kGoal);
    bool on_node = false;
    for (const GvdNode& n : e.gvd().graph().nodes())
      on_node = on_node || distance(n.position, d.goal) < 1e-9;
    // The opening is in the bottom wall: the approach moves the goal down, towards it.
    EXPECT_EQ(on_node, !approach) << approach;
    if (approach) {
      EXPECT_LT(d.goal.y, 3.3);
    }
  }
}

TEST(GvdExplorer, WithTheObservedGoalPolicyOffAnObservedGoalIsKeptUntilReached) {
  Corridor c;
  c.open(kP3, true);
  GvdExplorerOptions o = sceneOptions();
  for (bool policy : {true, false}) {
    o.observed_goal.enabled = policy;
    GvdExplorer e(footprint(), o, 1);
    const Decision d = decideAt(e, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
    ASSERT_EQ(d.kind, Decision::Kind::kGoal);
    c.close(kP3, true);  // observed on the way: no frontier is left there
    EXPECT_EQ(e.observe(c.map, everything(c.map), {4.0, 3.5, 0.0}, 2.0, nullptr), policy);
    c.open(kP3, true);
  }
}

TEST(GvdExplorer, WithPreemptionOffANewFrontierDoesNotAskForADecision) {
  Corridor c;
  c.open(kP3, true);
  GvdExplorerOptions o = sceneOptions();
  o.preempt.enabled = false;
  GvdExplorer e(footprint(), o, 1);
  ASSERT_EQ(decideAt(e, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart).strategy, "global");
  c.open(60, false);  // the opening that preempts the global goal when preemption is on
  EXPECT_FALSE(e.observe(c.map, everything(c.map), {6.0, 3.5, 0.0}, 2.0, nullptr));
}

// The goal stands up to approach_max_m from its frontier's node, further than the blacklist
// radius here: the failed frontier must still not be chosen again (it was, at every step, on
// turtlebot3_house_native).
TEST(GvdExplorer, FailedGoalFarFromItsFrontierIsNotChosenAgain) {
  Corridor c;
  c.open(kP1, true);
  c.open(kP2, false);
  GvdExplorerOptions options = sceneOptions();
  options.approach.max_m = 2.0;
  options.blacklist.radius_m = 0.5;
  // GVD frontiers only: the classic pocket at the same opening is another candidate, with its
  // own goal and blacklist entries.
  options.pockets.enabled = false;
  options.passing_pockets.enabled = false;
  GvdExplorer e(footprint(), options, 1);
  const Point2 start{2.0, 3.5};
  const Decision first = decideAt(e, c.map, start, 1.0, DecisionReason::kStart);
  ASSERT_EQ(first.kind, Decision::Kind::kGoal);
  Decision d = decideAt(e, c.map, start, 2.0, DecisionReason::kGoalFailed, first.goal);
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(d.kind, Decision::Kind::kGoal);
    EXPECT_GT(distance(d.goal, first.goal), 1.0) << "decision " << k;
    d = decideAt(e, c.map, start, 3.0 + k, DecisionReason::kRequested, d.goal);
  }
}

TEST(GvdExplorer, LastFrontierBlacklistedIsRetriedBeforeFinishingUntilGivenUp) {
  // The only frontier left is a pocket (no GVD frontier with delta 8). Reached, its frontier is
  // still there: blacklisted, and nothing around it changes. It is tried again (from another
  // place to stand near it while there is one, then from the same), not given up at once (the
  // run must not end "finished" with it open), but given up after a bounded number of tries.
  Corridor c;
  c.openPocket();
  GvdExplorerOptions o = sceneOptions();
  o.frontiers.delta = 8;  // the paper's default: the pocket shows no GVD frontier
  GvdExplorer e(footprint(), o, 1);
  Decision d = decideAt(e, c.map, {2.0, 3.5}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  const Point2 pocket = d.goal;
  int tries = 0;
  for (; d.kind == Decision::Kind::kGoal && tries < 20; ++tries) {
    EXPECT_LT(distance(d.goal, pocket), 1.5) << tries;  // still going for the pocket
    d = decideAt(e, c.map, d.goal, 2.0 + tries, DecisionReason::kGoalReached, d.goal);
  }
  EXPECT_EQ(d.kind, Decision::Kind::kFinished);
  EXPECT_GE(tries, o.blacklist.strikes);
  EXPECT_LE(tries, 3 * o.blacklist.strikes);
}

// Goals asked for until the explorer finishes (at most 50), each failed at once; before the
// answer to goal k, map_change(k) may change the map.
int fallbackGoalsUntilFinished(GvdExplorer& e, Corridor& c,
                               const std::function<void(int)>& map_change = {},
                               std::vector<Point2>* goals_out = nullptr) {
  const Point2 robot{10.0, 3.5};
  Decision d = decideAt(e, c.map, robot, 1.0, DecisionReason::kStart);
  int goals = 0;
  for (; d.kind == Decision::Kind::kGoal && goals < 50; ++goals) {
    EXPECT_TRUE(d.strategy == "fallback" || d.strategy == "view") << goals << " " << d.strategy;
    if (goals_out) goals_out->push_back(d.goal);
    if (map_change) map_change(goals);
    d = decideAt(e, c.map, robot, 2.0 + goals, DecisionReason::kGoalFailed, d.goal);
  }
  EXPECT_EQ(d.kind, Decision::Kind::kFinished);
  return goals;
}

// Two pockets 13 m apart (no GVD frontier with delta 8), whose goals fail and map nothing.
Corridor twoIdlePockets() {
  Corridor c;
  c.openPocket();
  for (int x = 160; x < 166; ++x) c.map.at({x, 49}) = kUnknown;
  return c;
}

// Makes `cells` (up to 50) unknown cells of the corridor's far-off unknown band known: the map
// gains them without a new frontier the robot could take.
void mapFarOffCells(Corridor& c, int cells) {
  for (int k = 0; k < cells; ++k) c.map.at({100 + k % 10, 60 + k / 10}) = kOccupied;
}

GvdExplorerOptions noGvdFrontierOptions() {
  GvdExplorerOptions o = sceneOptions();
  o.frontiers.delta = 8;
  return o;
}

TEST(GvdExplorer, TheFallbackFinishesAfterThreeGoalsInARowThatMappedNothing) {
  Corridor c = twoIdlePockets();
  GvdExplorerOptions o = noGvdFrontierOptions();
  o.finish.on_return = false;  // it would end this one sooner (the test below)
  GvdExplorer e(footprint(), o, 1);
  EXPECT_EQ(fallbackGoalsUntilFinished(e, c), 3);
  // Without the rule (and without the view poses, each tried once, which the rule ends) the
  // blacklist alone ends it, later.
  o.finish.idle_goals = 0;
  o.view_poses.enabled = false;
  GvdExplorer blacklist_only(footprint(), o, 1);
  const int without = fallbackGoalsUntilFinished(blacklist_only, c);
  EXPECT_GT(without, 5);
  // A goal that maps more than fallback_min_new_cells (here the second, 25 cells far off
  // becoming known) starts the count again: three more idle goals after it. One that maps
  // fewer is idle.
  o.finish.idle_goals = 3;
  o.view_poses.enabled = true;
  for (const auto& [cells, goals] : {std::pair{25, 5}, std::pair{24, 3}}) {
    Corridor fresh = twoIdlePockets();
    GvdExplorer reset(footprint(), o, 1);
    EXPECT_EQ(fallbackGoalsUntilFinished(reset, fresh,
                                         [&](int goal) {
                                           if (goal == 1) mapFarOffCells(fresh, cells);
                                         }),
              goals)
        << cells;
  }
}

TEST(GvdExplorer, TheFallbackFinishesRatherThanReturnToAGoalWhileTheMapIsUnchanged) {
  // The fallback sends the robot to each pocket once, and would then go back to the first while
  // no cell has become known since.
  Corridor c = twoIdlePockets();
  GvdExplorerOptions o = noGvdFrontierOptions();
  o.view_poses.enabled = false;
  o.finish.idle_goals = 0;
  std::vector<Point2> goals;
  GvdExplorer e(footprint(), o, 1);
  EXPECT_EQ(fallbackGoalsUntilFinished(e, c, {}, &goals), 2);
  ASSERT_EQ(goals.size(), 2u);
  EXPECT_GT(distance(goals[0], goals[1]), 10.0);
  // Without the rule, the third goal goes back to the first pocket, a blacklist radius from the
  // first goal there.
  o.finish.on_return = false;
  std::vector<Point2> without;
  GvdExplorer blacklist_only(footprint(), o, 1);
  EXPECT_GT(fallbackGoalsUntilFinished(blacklist_only, c, {}, &without), 2);
  ASSERT_GT(without.size(), 2u);
  EXPECT_LT(distance(without[2], without[0]), 2.0 * o.blacklist.radius_m);
  EXPECT_GT(distance(without[2], without[1]), 10.0);
  // More than fallback_min_new_cells becoming known before the third decision makes going back
  // a new try; fewer (noise, a few cells through a gap) do not.
  o.finish.on_return = true;
  for (const auto& [cells, more] : {std::pair{25, true}, std::pair{24, false}}) {
    Corridor fresh = twoIdlePockets();
    GvdExplorer changed(footprint(), o, 1);
    const int goals = fallbackGoalsUntilFinished(changed, fresh, [&](int goal) {
      if (goal == 1) mapFarOffCells(fresh, cells);
    });
    EXPECT_EQ(goals > 2, more) << cells << " cells, " << goals << " goals";
  }
}

// A view goal, and where the robot stood when it was chosen.
struct ViewGoal {
  Point2 goal, robot;
};

// From start, sends the robot to each goal in turn (each reached where it was sent) on a map
// that never changes, until the explorer finishes or max_goals; expects it to finish, and
// returns the view goals in order.
std::vector<ViewGoal> viewGoalsOnAStaticMap(GvdExplorer& e, const OccupancyGrid& map, Point2 start,
                                            int max_goals) {
  std::vector<ViewGoal> views;
  Point2 robot = start;
  Decision d = decideAt(e, map, robot, 1.0, DecisionReason::kStart);
  for (int goals = 0; d.kind == Decision::Kind::kGoal && goals < max_goals; ++goals) {
    if (d.strategy == "view") views.push_back({d.goal, robot});
    robot = d.goal;
    d = decideAt(e, map, robot, 2.0 + goals, DecisionReason::kGoalReached, d.goal);
  }
  EXPECT_EQ(d.kind, Decision::Kind::kFinished);
  return views;
}

TEST(GvdExplorer, AViewPoseBackAcrossTheMapWhereTheRobotLookedIsAReturn) {
  // Every look maps nothing. Nearest first, the view poses alternate between the two slots,
  // 14 m apart (noisy soak plans 346 and 386 swung so for 600 s and more); poses beside the robot
  // are each tried, but driving back to a slot where the robot looked since the map last gained
  // a cell ends the fallback.
  auto crossings = [](bool finish_on_return) {
    const OccupancyGrid map =
        testing::roomAboveSlots(200, {29, 169}, true, 8, /*cone=*/true);  // 14 m apart
    GvdExplorerOptions o = noGvdFrontierOptions();
    o.finish.idle_goals = 0;
    o.finish.on_return = finish_on_return;
    GvdExplorer e(footprint(), o, 1);
    const std::vector<ViewGoal> views = viewGoalsOnAStaticMap(e, map, {1.5, 4.5}, 100);
    int crossed = 0;
    for (std::size_t k = 1; k < views.size(); ++k)
      crossed += distance(views[k - 1].goal, views[k].goal) > 10.0;
    return crossed;
  };
  const int with = crossings(true), without = crossings(false);
  EXPECT_LE(with, 2);  // over to the other slot, and back once: the goal it drove to is aside
  EXPECT_GT(without, with + 1);
}

TEST(GvdExplorer, ViewPosesOnAMapThatNeverChangesAreDistinctAndRunOut) {
  // Every goal is reached and maps nothing: the pockets by the slot are blacklisted, then view
  // poses follow, each tried once, until the idle rule (or, without it, the poses) end it.
  const OccupancyGrid map = testing::roomAboveASlot();
  for (int idle_goals : {3, 0}) {
    GvdExplorerOptions o = sceneOptions();
    o.frontiers.delta = 8;
    o.finish.idle_goals = idle_goals;
    GvdExplorer e(footprint(), o, 1);
    const std::vector<ViewGoal> views = viewGoalsOnAStaticMap(e, map, {1.0, 5.0}, 300);
    for (std::size_t k = 0; k < views.size(); ++k) {
      for (std::size_t j = 0; j < k; ++j)
        EXPECT_GT(distance(views[j].goal, views[k].goal), 0.05) << idle_goals;
      EXPECT_LT(views[k].goal.x, 6.0);
      EXPECT_GT(views[k].goal.y, 3.2);  // in the robot's room
    }
    EXPECT_FALSE(views.empty()) << idle_goals;
    // With the idle rule three view poses that map nothing end it; without, the poses that see
    // enough of the strip's sides (9 here) do.
    if (idle_goals == 3) {
      EXPECT_EQ(views.size(), 3u);
    } else {
      EXPECT_GT(views.size(), 3u);
    }
  }
}

TEST(GvdExplorer, AViewPoseWithinTheGoalToleranceOfTheRobotIsNotAGoal) {
  // On a lattice of every cell the pose beside the one just reached sees almost what it saw; the
  // navigator would count it reached where the robot stands, and the look would map nothing.
  const OccupancyGrid map = testing::roomAboveASlot();
  auto nearestViewStep = [&](double min_distance_m) {
    GvdExplorerOptions o = sceneOptions();
    o.frontiers.delta = 8;
    o.finish.idle_goals = 0;  // every pose, until they run out
    o.view_poses.search.stride_cells = 1;
    o.view_poses.min_distance_m = min_distance_m;
    GvdExplorer e(footprint(), o, 1);
    const std::vector<ViewGoal> views = viewGoalsOnAStaticMap(e, map, {1.0, 5.0}, 300);
    EXPECT_GT(views.size(), 1u) << min_distance_m;
    double nearest_m = 1e9;
    for (const ViewGoal& v : views) nearest_m = std::min(nearest_m, distance(v.robot, v.goal));
    return nearest_m;
  };
  EXPECT_GE(nearestViewStep(0.3), 0.3);
  EXPECT_LT(nearestViewStep(0.0), 0.3);  // without the rule the scene has such poses
}

TEST(GvdExplorer, LastLookVisitsAShortOpeningOntoUnknownSpaceButNotAWallCorner) {
  // Two 0.4 m gaps in the top wall, too short for a GVD frontier (delta 8) and for the classic
  // frontiers' 0.5 m: at x = 3 m one whose far side is mapped (a wall corner the laser missed),
  // at x = 15 m one with 2 m of unknown space behind it (a door narrower than the robot).
  Corridor c;
  for (int x = 20; x < 44; ++x)
    for (int y = 50; y <= 52; ++y) c.map.at({x, y}) = kOccupied;  // the far side, mapped
  for (int x = 30; x < 34; ++x) c.map.at({x, 49}) = kUnknown;
  GvdExplorerOptions o = sceneOptions();
  o.frontiers.delta = 8;
  o.last_look.enabled = true;
  GvdExplorer corner_only(footprint(), o, 1);
  EXPECT_EQ(decideAt(corner_only, c.map, {10.0, 3.5}, 1.0, DecisionReason::kStart).kind,
            Decision::Kind::kFinished);
  for (int x = 150; x < 154; ++x) c.map.at({x, 49}) = kUnknown;
  GvdExplorer e(footprint(), o, 1);
  Decision d = decideAt(e, c.map, {10.0, 3.5}, 1.0, DecisionReason::kStart);
  ASSERT_EQ(d.kind, Decision::Kind::kGoal);
  EXPECT_EQ(d.strategy, "last_look");
  EXPECT_NEAR(d.goal.x, 15.2, 0.6);
  // Reached without seeing through it: blacklisted like any such goal, so after the few places
  // to stand near it (none nearer than the blacklist radius to another), finished.
  const Point2 door = d.goal;
  int tries = 0;
  for (; d.kind == Decision::Kind::kGoal && tries < 20; ++tries) {
    EXPECT_EQ(d.strategy, "last_look") << tries;
    EXPECT_LT(distance(d.goal, door), 1.5) << tries;
    d = decideAt(e, c.map, d.goal, 2.0 + tries, DecisionReason::kGoalReached, d.goal);
  }
  EXPECT_EQ(d.kind, Decision::Kind::kFinished);
  EXPECT_LE(tries, 4);
  // Off: finished at once.
  o.last_look.enabled = false;
  GvdExplorer off(footprint(), o, 1);
  EXPECT_EQ(decideAt(off, c.map, {10.0, 3.5}, 1.0, DecisionReason::kStart).kind,
            Decision::Kind::kFinished);
}

// A look through a gap onto a scanned building's unknown outside maps a few cells (the laser
// stops behind the gap): such a look is idle for fallback_idle_goals.
TEST(GvdExplorer, ALastLookThatMapsAFewCellsCountsAsIdle) {
  Corridor c;
  for (int x = 150; x < 154; ++x) c.map.at({x, 49}) = kUnknown;  // a 0.4 m gap, unknown behind
  for (int min_new_cells : {24, 0}) {
    GvdExplorerOptions o = noGvdFrontierOptions();
    o.finish.idle_goals = 1;
    o.last_look.min_new_cells = min_new_cells;
    GvdExplorer e(footprint(), o, 1);
    OccupancyGrid map = c.map;
    Decision d = decideAt(e, map, {10.0, 3.5}, 1.0, DecisionReason::kStart);
    int looks = 0;
    for (; d.kind == Decision::Kind::kGoal && looks < 20; ++looks) {
      EXPECT_EQ(d.strategy, "last_look");
      for (int x = 0; x < 10; ++x) map.at({20 + 10 * looks + x, 2}) = kOccupied;  // 10 new cells
      d = decideAt(e, map, d.goal, 2.0 + looks, DecisionReason::kGoalReached, d.goal);
    }
    EXPECT_EQ(d.kind, Decision::Kind::kFinished);
    if (min_new_cells == 24) {
      EXPECT_EQ(looks, 1);  // 10 cells are not enough: idle, and one idle goal ends it
    } else {
      EXPECT_GT(looks, 1);  // any new cell resets the count
    }
  }
}

TEST(GvdExplorer, AskedAgainOnTheWayItKeepsItsTargetUnlessAnotherIsClearlyNearer) {
  // Two pockets 2 m apart in the top wall (no GVD frontier with delta 8): from between them the
  // nearer one is chosen; a few cells on, the other is 0.2 m nearer. Asked again then (a new
  // frontier appeared), the robot must not turn round for 0.2 m: it did, back and forth, for
  // 460 s in soak plan 29. Without the margin it does turn (the scene is a real test of it).
  Corridor c;
  c.openPocket();                                              // x = 3.0 to 3.6 m
  for (int x = 50; x < 56; ++x) c.map.at({x, 49}) = kUnknown;  // x = 5.0 to 5.6 m
  for (double margin : {GvdExplorerOptions{}.goal_keeping.switch_margin_m, 0.0}) {
    GvdExplorerOptions o = sceneOptions();
    o.frontiers.delta = 8;
    o.goal_keeping.switch_margin_m = margin;
    GvdExplorer e(footprint(), o, 1);
    const Decision first = decideAt(e, c.map, {4.15, 4.0}, 1.0, DecisionReason::kStart);
    ASSERT_EQ(first.kind, Decision::Kind::kGoal);
    ASSERT_LT(first.goal.x, 4.0) << "the nearer pocket first";
    const Decision again =
        decideAt(e, c.map, {4.35, 4.0}, 2.0, DecisionReason::kRequested, first.goal);
    ASSERT_EQ(again.kind, Decision::Kind::kGoal);
    if (margin > 0.0)
      EXPECT_LT(distance(again.goal, first.goal), 0.05) << "switched for a pocket 0.2 m nearer";
    else
      EXPECT_GT(again.goal.x, 4.5) << "without the margin the nearer pocket wins";
  }
}

TEST(GvdExplorer, AskedAgainOnTheWayItKeepsAPocketThatAGvdFrontierNowShows) {
  // The two pockets of the test above. The robot heads for the nearer one (x = 3.0 to 3.6 m);
  // then the map shows a second corridor above the top wall (y = 5.1 to 6.0 m, reached only
  // through a gap at x = 8 m) whose unseen west end lies above that pocket: a GVD frontier that
  // "shows" the pocket (its unknown cells' mean within match_radius_m of the pocket's centroid)
  // but 11 m of path away. Asked again, the robot must keep the pocket, still the nearer one:
  // it dropped it for the other pocket (and, on the way there, swapped back: soak plan 47,
  // stuck at coverage 0.10).
  Corridor c;
  c.openPocket();                                              // x = 3.0 to 3.6 m
  for (int x = 50; x < 56; ++x) c.map.at({x, 49}) = kUnknown;  // x = 5.0 to 5.6 m
  GvdExplorerOptions o = sceneOptions();
  o.frontiers.delta = 8;  // the paper's default: neither pocket shows a GVD frontier
  GvdExplorer e(footprint(), o, 1);
  const Point2 robot{4.15, 4.0};
  const Decision first = decideAt(e, c.map, robot, 1.0, DecisionReason::kStart);
  ASSERT_EQ(first.kind, Decision::Kind::kGoal);
  ASSERT_EQ(first.strategy, "passing");
  ASSERT_LT(first.goal.x, 4.0) << "the nearer pocket first";
  const Point2 pocket = e.lastSets().current.back().f.look_at;  // the passing pocket joins last
  for (int y = 50; y <= 61; ++y)
    for (int x = 0; x < 200; ++x) {
      if (y > 50 && y < 61 && x >= 10 && x <= 35) continue;  // its west end: still unknown
      const bool wall = y == 50 || y == 61 || x < 10 || x == 199;
      c.map.at({x, y}) = wall ? kOccupied : kFree;
    }
  for (int y = 49; y <= 50; ++y)
    for (int x = 80; x < 90; ++x) c.map.at({x, y}) = kFree;  // the way up
  const Decision again = decideAt(e, c.map, robot, 2.0, DecisionReason::kRequested, first.goal);
  const auto& current = e.lastSets().current;
  const bool shown = std::any_of(current.begin(), current.end(), [&](const auto& r) {
    return r.f.node >= 0 && r.cost_m > 5.0 &&
           distance(r.f.look_at, pocket) <= o.frontiers.match_radius_m;
  });
  ASSERT_TRUE(shown) << "the scene must show the pocket by a far GVD frontier";
  ASSERT_EQ(again.kind, Decision::Kind::kGoal);
  EXPECT_EQ(again.strategy, "passing");
  EXPECT_LT(distance(again.goal, first.goal), 0.05) << "dropped the pocket it headed for";
}

TEST(GvdExplorer, AskedAgainOnTheWayItKeepsItsGlobalGoalWhileItsFrontierIsThere) {
  // Openings at both ends of the corridor, both outside the window and the pocket window of
  // either robot position: only the global strategy sees them. From x = 10 m the open tour
  // starts at the east one (5.5 m away); from x = 7 m it would start at the west one. Asked
  // again there (a new frontier the decision did not take), the robot keeps its goal: a tour
  // solved mid-way swung noisy soak plan 108 across the map for 700 s. Without the option it
  // turns round (the scene is a real test of it). Once the east opening is closed, the kept goal
  // has no candidate left and the tour is solved again: it goes west. (That closing leaves no
  // frontier there at all, so it does not tell the rule's "unexplored" guard apart from the
  // candidate check.)
  for (bool keep : {true, false}) {
    Corridor c;
    c.open(kP4, false);  // x = 1 to 2 m
    c.open(kP3, true);   // x = 15 to 16 m
    GvdExplorerOptions o = sceneOptions();
    o.goal_keeping.keep_global_goal = keep;
    GvdExplorer e(footprint(), o, 1);
    const Decision first = decideAt(e, c.map, {10.0, 3.5}, 1.0, DecisionReason::kStart);
    ASSERT_EQ(first.strategy, "global");
    ASSERT_NEAR(first.goal.x, 15.5, 1.0) << "the nearer end first";
    Profiler stages;
    const Decision again =
        decideProfiledAt(e, c.map, {7.0, 3.5}, 2.0, DecisionReason::kRequested, first.goal, stages);
    ASSERT_EQ(again.strategy, "global");
    // Kept on its GVD frontier, the goal needs neither the whole-map search for classic
    // frontiers nor the tour.
    EXPECT_EQ(stages.stages().count("global_pockets"), keep ? 0u : 1u);
    EXPECT_EQ(stages.stages().count("global_tour"), keep ? 0u : 1u);
    if (keep)
      EXPECT_LT(distance(again.goal, first.goal), 0.05) << "turned round for the other end";
    else
      EXPECT_NEAR(again.goal.x, 1.5, 1.0) << "without the option the tour starts afresh";
    if (!keep) continue;
    c.close(kP3, true);
    const Decision after =
        decideAt(e, c.map, {7.0, 3.5}, 3.0, DecisionReason::kRequested, again.goal);
    ASSERT_EQ(after.strategy, "global");
    EXPECT_NEAR(after.goal.x, 1.5, 1.0) << "kept a goal whose frontier is gone";
  }
}

// --- Whole runs in the simulator -----------------------------------------------------------

RunResult runGvd(const OccupancyGrid& truth, Pose2 start, RunConfig config = {}) {
  Simulation sim(truth, config, {"gvd", start, 1, true, {}});
  return sim.run();
}

TEST(GvdExploration, ExploresTwoRoomsCompletelyWithoutCollisions) {
  const RunResult r = runGvd(testing::twoRooms(), {2.0, 5.0, 0.0});
  EXPECT_EQ(r.termination, "finished");
  EXPECT_GE(r.coverage, 0.99);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.strategies.count("realtime_local"), 0u);
}

TEST(GvdExploration, ExploresARoomBehindANarrowDoor) {
  // A 0.7 m door: the GVD in it is thin; the run must still get through and finish.
  const OccupancyGrid truth = testing::boxWorld(100, 60, {{49, 0, 51, 26}, {49, 33, 51, 60}});
  const RunResult r = runGvd(truth, {2.0, 3.0, 0.0});
  EXPECT_EQ(r.termination, "finished");
  EXPECT_GE(r.coverage, 0.99);
  EXPECT_EQ(r.collisions, 0);
}

TEST(GvdExploration, LooksIntoARoomBehindADoorNarrowerThanTheRobotFromTheSides) {
  // Soak plan 462 in small: a 6 x 5 m room below a 2-cell-thick wall, seen only through a 0.2 m
  // slot. Looking down through the slot maps a cone; the view poses look through it at a slant
  // from either side and map the room's corners on both sides of the cone.
  const OccupancyGrid truth = testing::boxWorld(62, 90, {{1, 50, 29, 52}, {31, 50, 61, 52}});
  auto run = [&](bool view_poses) {
    RunConfig config;
    config.explorer.gvd.view_poses.enabled = view_poses;
    return runGvd(truth, {3.0, 7.5, 0.0}, config);
  };
  const RunResult with = run(true), without = run(false);
  for (const RunResult* r : {&with, &without}) {
    EXPECT_EQ(r->termination, "finished");
    EXPECT_EQ(r->collisions, 0);
  }
  EXPECT_GT(with.strategies.count("view"), 0u);
  EXPECT_EQ(without.strategies.count("view"), 0u);
  EXPECT_GT(with.coverage, without.coverage + 0.05)
      << "with " << with.coverage << " without " << without.coverage;
}

TEST(GvdExploration, AblationsExploreToo) {
  for (const char* key : {"euclidean", "greedy", "global_only", "wavefront"}) {
    RunConfig config;
    const std::string k = key;
    if (k == "euclidean") config.explorer.gvd.cost.path = "euclidean";
    if (k == "greedy") config.explorer.gvd.global.order = "greedy";
    if (k == "global_only") config.explorer.gvd.sets.local_strategies = false;
    if (k == "wavefront") config.explorer.gvd.frontiers.source = "wavefront";
    const RunResult r = runGvd(testing::twoRooms(), {2.0, 5.0, 0.0}, config);
    EXPECT_EQ(r.termination, "finished") << key;
    EXPECT_GE(r.coverage, 0.99) << key;
    EXPECT_EQ(r.collisions, 0) << key;
  }
}

TEST(GvdExploration, DeterministicRunsAreIdentical) {
  const RunResult a = runGvd(testing::twoRooms(), {2.0, 5.0, 0.5});
  const RunResult b = runGvd(testing::twoRooms(), {2.0, 5.0, 0.5});
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.path_m, b.path_m);
  EXPECT_EQ(a.decisions, b.decisions);
  EXPECT_EQ(a.strategies, b.strategies);
}

}  // namespace
}  // namespace gvdx
