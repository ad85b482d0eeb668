#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <tuple>

#include "gvdx/gvd/gvd.h"
#include "test_maps.h"

namespace gvdx {
namespace {

// A graph independent of the order of its nodes and edges: nodes by cell (every node has its own
// cell), edges by their end cells with their interior cells oriented from the lower end cell, and
// each node's component named by the lowest node cell in it.
struct CanonicalGraph {
  std::vector<std::tuple<std::int32_t, double, int, std::int32_t>>
      nodes;  // cell, radius, kind, comp
  std::vector<std::tuple<std::int32_t, std::int32_t, double, double, std::vector<std::int32_t>>>
      edges;  // end cells, length, bottleneck, interior cells
  int components = 0;
  bool operator==(const CanonicalGraph&) const = default;
};

CanonicalGraph canonical(const GvdGraph& g, const GridGeometry& geo) {
  CanonicalGraph c;
  c.components = g.componentCount();
  std::vector<std::int32_t> cell(g.nodeCount());
  std::map<int, std::int32_t> comp_name;
  for (std::size_t i = 0; i < g.nodeCount(); ++i) {
    cell[i] = std::int32_t(geo.index(g.nodes()[i].cell));
    auto [it, fresh] = comp_name.emplace(g.componentOf(int(i)), cell[i]);
    if (!fresh) it->second = std::min(it->second, cell[i]);
  }
  for (std::size_t i = 0; i < g.nodeCount(); ++i) {
    const GvdNode& n = g.nodes()[i];
    c.nodes.emplace_back(cell[i], n.radius_m, int(n.kind), comp_name[g.componentOf(int(i))]);
  }
  for (const GvdEdge& e : g.edges()) {
    std::int32_t a = cell[std::size_t(e.a)], b = cell[std::size_t(e.b)];
    const std::span<const std::int32_t> in = g.edgeCells(e);
    std::vector<std::int32_t> cells(in.begin(), in.end());
    if (b < a) {
      std::swap(a, b);
      std::reverse(cells.begin(), cells.end());
    }
    c.edges.emplace_back(a, b, e.length_m, e.min_clearance_m, std::move(cells));
  }
  std::sort(c.nodes.begin(), c.nodes.end());
  std::sort(c.edges.begin(), c.edges.end());
  return c;
}

// The graph's own consistency: incidence lists and the cell lookup match nodes and edges.
void expectConsistent(const GvdGraph& g, const GridGeometry& geo, const std::string& where) {
  std::size_t ends = 0;
  for (std::size_t i = 0; i < g.nodeCount(); ++i) {
    ASSERT_EQ(g.nodeAtIndex(std::int32_t(geo.index(g.nodes()[i].cell))), int(i)) << where;
    for (std::uint32_t ei : g.incident(int(i))) {
      const GvdEdge& e = g.edges()[ei];
      ASSERT_TRUE(e.a == int(i) || e.b == int(i)) << where;
      ++ends;
    }
  }
  std::size_t expect = 0;
  for (const GvdEdge& e : g.edges()) expect += e.a == e.b ? 1 : 2;
  ASSERT_EQ(ends, expect) << where;
}

void expectSameGraph(const Gvd& inc, const Gvd& ref, const std::string& where) {
  const CanonicalGraph a = canonical(inc.graph(), inc.geometry());
  const CanonicalGraph b = canonical(ref.graph(), ref.geometry());
  ASSERT_EQ(a.nodes.size(), b.nodes.size()) << where;
  ASSERT_EQ(a.edges.size(), b.edges.size()) << where;
  ASSERT_EQ(a.components, b.components) << where;
  ASSERT_TRUE(a.nodes == b.nodes) << where;
  ASSERT_TRUE(a.edges == b.edges) << where;
  expectConsistent(inc.graph(), inc.geometry(), where);
}

void expectSame(const Gvd& inc, const OccupancyGrid& map, const std::string& where) {
  Gvd ref(inc.options());
  ref.build(map);
  ASSERT_EQ(inc.sqDistances(), ref.sqDistances()) << where;
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x)
      ASSERT_EQ(inc.nearestObstacle({x, y}), ref.nearestObstacle({x, y})) << where;
  ASSERT_EQ(inc.candidateMask(), ref.candidateMask()) << where;
  ASSERT_EQ(inc.gvdMask(), ref.gvdMask()) << where;
  ASSERT_EQ(inc.gvdCellCount(), ref.gvdCellCount()) << where;
  expectSameGraph(inc, ref, where);
}

// A random occupy/free/unknown edit of a small or medium box.
CellBox randomEdit(OccupancyGrid& map, SeededRng& rng) {
  CellBox box;
  const int kind = rng.uniform(0, 9);
  const int x = rng.uniform(0, map.width() - 1), y = rng.uniform(0, map.height() - 1);
  const int bw = kind < 7 ? rng.uniform(1, 3) : rng.uniform(4, 25);
  const int bh = kind < 7 ? rng.uniform(1, 3) : rng.uniform(4, 25);
  const std::int8_t v =
      rng.uniform01() < 0.45 ? kOccupied : (rng.uniform01() < 0.7 ? kFree : kUnknown);
  for (int yy = y; yy < std::min(map.height(), y + bh); ++yy)
    for (int xx = x; xx < std::min(map.width(), x + bw); ++xx) {
      map.at({xx, yy}) = v;
      box.extend({xx, yy});
    }
  return box;
}

// The graph is brought up to date after every edit (the local re-extraction, never a full one
// once built), and compared with a full extraction of a fresh engine.
TEST(GvdIncremental, GraphUpdatedAfterEveryEditEqualsRebuild) {
  for (std::uint64_t seed : {3, 4, 5}) {
    OccupancyGrid map = makeRoomMap(160, 120, seed);
    Gvd gvd;
    gvd.build(map);
    (void)gvd.graph();
    SeededRng rng(seed * 131);
    std::size_t local = 0;
    for (int it = 0; it < 400; ++it) {
      gvd.update(map, randomEdit(map, rng));
      (void)gvd.graph();
      local += !gvd.graphStats().full;
      Gvd ref;
      ref.build(map);
      expectSameGraph(gvd, ref, "seed " + std::to_string(seed) + " edit " + std::to_string(it));
    }
    EXPECT_GT(local, 300u);  // the comparison above checked local re-extractions, mostly
  }
}

// Unknown cells turning occupied change no distance, only the spur pruning near them.
TEST(GvdIncremental, GraphFollowsUnknownCellsTurningOccupied) {
  OccupancyGrid map = test::room(60, 40);
  test::rect(map, 20, 10, 40, 30, kOccupied);
  test::rect(map, 1, 1, 8, 39, kUnknown);
  Gvd gvd;
  gvd.build(map);
  (void)gvd.graph();
  for (int y = 1; y < 39; y += 3) {
    CellBox box;
    for (int x = 1; x < 8; ++x) {
      map.at({x, y}) = kOccupied;
      box.extend({x, y});
    }
    gvd.update(map, box);
    Gvd ref;
    ref.build(map);
    expectSameGraph(gvd, ref, "row " + std::to_string(y));
  }
}

TEST(GvdIncremental, LongRandomEditSequencesEqualRebuild) {
  for (std::uint64_t seed : {1, 2}) {
    OccupancyGrid map = makeRoomMap(160, 120, seed);
    Gvd gvd;
    gvd.build(map);
    SeededRng rng(seed * 77);
    for (int it = 0; it < 300; ++it) {
      gvd.update(map, randomEdit(map, rng));
      if (it % 10 == 0 || it > 290)
        expectSame(gvd, map, "seed " + std::to_string(seed) + " edit " + std::to_string(it));
    }
  }
}

TEST(GvdIncremental, ExplorationSequenceEqualsRebuild) {
  const OccupancyGrid truth = makeRoomMap(200, 150, 5);
  ExplorationReplay replay(truth, 40, 3);
  Gvd gvd;
  gvd.build(replay.known());
  CellBox changed;
  int steps = 0;
  while (replay.step(&changed) && steps < 400) {
    const GvdUpdateStats st = gvd.update(replay.known(), changed);
    (void)st;
    (void)gvd.graph();  // the graph follows every scan locally, as the explorer's does
    if (steps % 5 == 0) expectSame(gvd, replay.known(), "scan " + std::to_string(steps));
    ++steps;
  }
  EXPECT_GT(steps, 50);
  expectSame(gvd, replay.known(), "end");
}

// Sets the cells of `box` (clipped) to v; returns the clipped box.
CellBox fill(OccupancyGrid& map, CellBox box, std::int8_t v) {
  box = box.clippedTo(map.geometry());
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) map.at({x, y}) = v;
  return box;
}

// The patched graph over a long exploration with removals: the snake reveals a room map disc by
// disc while doors close and reopen (occupied bars at random spots, later given back to what is
// known) and salt noise comes and goes; after every step the graph equals a full extraction, the
// graph was patched (never a full extraction, unless the engine rebuilt for a box over half the
// map) and the dead topology was compacted along the way.
TEST(GvdIncremental, SnakeWithDoorsClosingAndNoiseEqualsRebuild) {
  for (std::uint64_t seed : {7}) {
    const OccupancyGrid truth = makeRoomMap(240, 200, seed);
    ExplorationReplay replay = ExplorationReplay::snake(truth, 30, 6, 48);
    OccupancyGrid map = replay.known();
    Gvd gvd;
    gvd.build(map);
    (void)gvd.graph();
    SeededRng rng(seed * 1009);
    std::vector<CellBox> doors;
    int steps = 0, compactions = 0, fulls = 0;
    for (CellBox revealed; replay.step(&revealed); ++steps) {
      CellBox changed = revealed;
      for (int y = revealed.y0; y < revealed.y1; ++y)
        for (int x = revealed.x0; x < revealed.x1; ++x) map.at({x, y}) = replay.known().at({x, y});
      const int x = rng.uniform(0, 239), y = rng.uniform(0, 199);
      const double u = rng.uniform01();
      if (u < 0.3) {  // a door closes
        doors.push_back(u < 0.15 ? CellBox{x, y, x + 3, y + 12} : CellBox{x, y, x + 12, y + 3});
        changed.unite(fill(map, doors.back(), kOccupied));
      } else if (u < 0.5 && !doors.empty()) {  // the oldest reopens: what is known there
        const CellBox door = doors.front().clippedTo(map.geometry());
        doors.erase(doors.begin());
        for (int yy = door.y0; yy < door.y1; ++yy)
          for (int xx = door.x0; xx < door.x1; ++xx) map.at({xx, yy}) = replay.known().at({xx, yy});
        changed.unite(door);
      } else if (u < 0.8) {  // salt noise: a few cells flip
        for (int k = 0; k < 6; ++k) {
          const Cell c{std::min(239, x + rng.uniform(0, 15)),
                       std::min(199, y + rng.uniform(0, 15))};
          map.at(c) = rng.uniform01() < 0.5 ? kOccupied : kFree;
          changed.extend(c);
        }
      }
      const bool rebuilt = gvd.update(map, changed).full_rebuild;  // a box over half the map
      (void)gvd.graph();
      compactions += gvd.graphStats().compacted;
      fulls += gvd.graphStats().full && !rebuilt;
      Gvd ref;
      ref.build(map);
      expectSameGraph(gvd, ref, "seed " + std::to_string(seed) + " step " + std::to_string(steps));
    }
    EXPECT_GT(steps, 150);
    EXPECT_EQ(fulls, 0);
    EXPECT_GT(compactions, 0);
  }
}

TEST(GvdIncremental, NewGeometryRebuilds) {
  OccupancyGrid a = makeRoomMap(100, 80, 3);
  Gvd gvd;
  gvd.build(a);
  OccupancyGrid b = makeRoomMap(120, 80, 3);
  EXPECT_TRUE(gvd.update(b, CellBox{0, 0, 5, 5}).full_rebuild);
  expectSame(gvd, b, "grown");
  OccupancyGrid c(GridGeometry(120, 80, 0.1, {1.0, 0.0}));
  c.data() = b.data();
  EXPECT_TRUE(gvd.update(c, CellBox{}).full_rebuild);
  expectSame(gvd, c, "shifted");
  EXPECT_FALSE(gvd.update(c, CellBox{}).full_rebuild);  // nothing changed
}

// nodesIn gives the nodes whose cell lies in the box, in id order, whether it reads the box
// cell by cell (small boxes) or passes over the nodes, after local updates as after a build;
// boxes partly or wholly off the map among them.
TEST(GvdIncremental, NodesInABoxAreThoseWhoseCellLiesInIt) {
  OccupancyGrid map = makeRoomMap(160, 120, 8);
  Gvd gvd;
  gvd.build(map);
  SeededRng rng(23);
  std::size_t listed = 0;
  for (int it = 0; it < 80; ++it) {
    gvd.update(map, randomEdit(map, rng));
    const GvdGraph& graph = gvd.graph();
    for (int k = 0; k < 6; ++k) {
      const int x = rng.uniform(-30, 170), y = rng.uniform(-30, 130);
      const int side = k % 3 == 0 ? rng.uniform(100, 250) : rng.uniform(1, 40);
      const CellBox box{x, y, x + side, y + side};
      std::vector<int> expected;
      for (std::size_t i = 0; i < graph.nodeCount(); ++i)
        if (box.contains(graph.nodes()[i].cell)) expected.push_back(int(i));
      ASSERT_EQ(graph.nodesIn(box), expected) << "edit " << it << ", box " << k;
      listed += expected.size();
    }
  }
  EXPECT_GT(listed, 1000u);
}

// Edits recorded a few at a time and then refreshed give exactly a rebuild's distances,
// diagram and graph; between a record and its refresh the masks are the map's already. Now and
// then a record asks for a rebuild (a box over full_rebuild_fraction): the records after it are
// refreshed too.
TEST(GvdIncremental, RecordsRefreshedTogetherEqualARebuild) {
  for (std::uint64_t seed : {6, 7}) {
    OccupancyGrid map = makeRoomMap(160, 120, seed);
    Gvd gvd;
    gvd.build(map);  // its graph is built at the first comparison, updated locally after
    SeededRng rng(seed * 17);
    std::size_t full = 0;
    for (int it = 0; it < 60; ++it) {
      const int records = rng.uniform(1, 6);
      for (int r = 0; r < records; ++r) {
        const bool whole = rng.uniform(0, 29) == 0;
        const CellBox box = whole ? CellBox::of(map.geometry()) : randomEdit(map, rng);
        gvd.record(map, box);
        for (int y = box.y0; y < box.y1; ++y)
          for (int x = box.x0; x < box.x1; ++x) {
            const std::int8_t v = map.at({x, y});
            ASSERT_EQ(gvd.isUnknown({x, y}), v == kUnknown);
            ASSERT_EQ(gvd.isObstacle({x, y}), v != kFree);
          }
      }
      const GvdUpdateStats stats = gvd.refresh();
      full += stats.full_rebuild ? 1 : 0;
      EXPECT_TRUE(gvd.refreshed());
      expectSame(gvd, map, "seed " + std::to_string(seed) + " step " + std::to_string(it));
    }
    EXPECT_GT(full, 0u);
  }
}

// Data kept by node index (Algorithm 1's disc counts) is brought up to date by reading again
// only the indices the graph lists as written: over random edits, which add nodes, remove them
// and move the last node into a removed one's place, every index not listed since the last look
// holds the node it held then. A full build starts a new generation.
TEST(GvdIncremental, NodesNotListedAsWrittenAreTheNodesThatWereThere) {
  for (std::uint64_t seed : {3, 4}) {
    OccupancyGrid map = makeRoomMap(160, 120, seed);
    Gvd gvd;
    gvd.build(map);
    std::vector<GvdNode> kept = gvd.graph().nodes();
    std::uint64_t generation = gvd.graph().generation();
    std::size_t read = gvd.graph().writtenNodes().size();
    SeededRng rng(seed * 31);
    std::size_t listed = 0, unlisted = 0;
    for (int it = 0; it < 200; ++it) {
      gvd.update(map, randomEdit(map, rng));
      const GvdGraph& g = gvd.graph();
      if (g.generation() == generation) {
        std::vector<std::uint8_t> written(g.nodeCount(), 0);
        for (std::size_t k = read; k < g.writtenNodes().size(); ++k)
          if (std::size_t(g.writtenNodes()[k]) < g.nodeCount())
            written[std::size_t(g.writtenNodes()[k])] = 1;
        for (std::size_t i = 0; i < g.nodeCount(); ++i) {
          if (written[i]) {
            ++listed;
            continue;
          }
          ++unlisted;
          ASSERT_LT(i, kept.size()) << "a new node's index is listed";
          EXPECT_EQ(g.nodes()[i].cell, kept[i].cell) << "seed " << seed << " edit " << it;
          EXPECT_EQ(g.nodes()[i].radius_m, kept[i].radius_m);
          EXPECT_EQ(g.nodes()[i].kind, kept[i].kind);
        }
      }
      kept = g.nodes();
      generation = g.generation();
      read = g.writtenNodes().size();
    }
    EXPECT_GT(listed, 200u);      // nodes came and moved
    EXPECT_GT(unlisted, 10000u);  // and most stayed
    gvd.build(map);
    EXPECT_NE(gvd.graph().generation(), generation);
  }
}

// A changed cell recorded and not refreshed: the graph is not read from distances it does not
// know yet.
TEST(GvdIncremental, TheGraphIsNotReadBeforeARefresh) {
  OccupancyGrid map = makeRoomMap(100, 80, 3);
  Gvd gvd;
  gvd.build(map);
  EXPECT_TRUE(gvd.refreshed());
  (void)gvd.graph();
  const Cell c{50, 40};
  map.at(c) = map.at(c) == kOccupied ? kFree : kOccupied;
  gvd.record(map, CellBox{c.x, c.y, c.x + 1, c.y + 1});
  EXPECT_FALSE(gvd.refreshed());
  EXPECT_THROW((void)gvd.graph(), std::logic_error);
  EXPECT_EQ(gvd.refresh().changed_cells, 1u);
  expectSame(gvd, map, "refreshed");
}

}  // namespace
}  // namespace gvdx
