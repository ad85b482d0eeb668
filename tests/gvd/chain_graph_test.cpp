#include "gvdx/gvd/chain_graph.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <queue>

#include "gvdx/gvd/gvd.h"
#include "test_maps.h"

namespace gvdx {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The plain Dijkstra the chain search replaces: every node popped, every passable edge relaxed.
std::vector<double> plainDijkstra(const GvdGraph& graph, double min_clearance_m,
                                  const std::vector<std::pair<int, double>>& seeds) {
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  std::vector<double> dist(graph.nodeCount(), kInf);
  for (const auto& [node, d] : seeds)
    if (d < dist[std::size_t(node)]) {
      dist[std::size_t(node)] = d;
      heap.push({d, node});
    }
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > dist[std::size_t(u)]) continue;
    for (std::uint32_t ei : graph.incident(u)) {
      const GvdEdge& e = graph.edges()[ei];
      if (e.min_clearance_m < min_clearance_m) continue;
      const int v = graph.other(e, u);
      if (d + e.length_m < dist[std::size_t(v)]) {
        dist[std::size_t(v)] = d + e.length_m;
        heap.push({d + e.length_m, v});
      }
    }
  }
  return dist;
}

// A room with a square pillar: for a robot wide enough to pass only around the pillar, the
// diagram's loop has no junction it can use (a loop of two-edge nodes without a hub,
// ChainGraph.ALoopWithoutAHubGetsOne).
OccupancyGrid pillarRoom() {
  OccupancyGrid map = test::room(60, 60);
  test::rect(map, 20, 20, 40, 40, kOccupied);
  return map;
}

struct Case {
  const char* name;
  OccupancyGrid map;
  double min_clearance_m;
};

std::vector<Case> cases() {
  return {{"rooms", makeRoomMap(300, 200, 3), 0.18},
          {"rooms, a wide robot", makeRoomMap(300, 200, 5), 0.45},
          {"clutter", test::randomMap(150, 120, 0.03, 0.0, 7), 0.1},
          {"pillar room", pillarRoom(), 0.95},
          {"pillar room, every edge", pillarRoom(), 0.0}};
}

TEST(ChainGraph, DistancesAreThoseOfAPlainDijkstra) {
  for (const Case& c : cases()) {
    Gvd gvd;
    gvd.build(c.map);
    const GvdGraph& graph = gvd.graph();
    ASSERT_GT(graph.nodeCount(), 10u) << c.name;
    const ChainGraph chains(graph, c.min_clearance_m);
    SeededRng rng(11);
    for (int trial = 0; trial < 20; ++trial) {
      // One to three seeds, any kind of node (hub or inside a chain), at random offsets.
      std::vector<std::pair<int, double>> seeds;
      for (int k = rng.uniform(1, 3); k > 0; --k)
        seeds.push_back({rng.uniform(0, int(graph.nodeCount()) - 1), 0.3 * rng.uniform01()});
      const std::vector<double> expected = plainDijkstra(graph, c.min_clearance_m, seeds);
      const std::vector<double> got = chains.distances(seeds);
      ASSERT_EQ(got.size(), expected.size());
      for (std::size_t i = 0; i < got.size(); ++i)
        ASSERT_EQ(got[i], expected[i]) << c.name << ", trial " << trial << ", node " << i;
    }
  }
}

TEST(ChainGraph, ASearchStoppedAtItsNodesGivesTheirFullDistances) {
  for (const Case& c : cases()) {
    Gvd gvd;
    gvd.build(c.map);
    const GvdGraph& graph = gvd.graph();
    const ChainGraph chains(graph, c.min_clearance_m);
    SeededRng rng(5);
    const std::vector<std::pair<int, double>> seeds{
        {rng.uniform(0, int(graph.nodeCount()) - 1), 0.0}};
    const std::vector<double> full = chains.distances(seeds);
    std::vector<int> nodes;
    for (int k = 0; k < 6; ++k) nodes.push_back(rng.uniform(0, int(graph.nodeCount()) - 1));
    nodes.push_back(nodes.front());  // a node listed twice
    const std::vector<double> stopped = chains.distancesTo(seeds, nodes);
    ASSERT_EQ(stopped.size(), nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k)
      EXPECT_EQ(stopped[k], full[std::size_t(nodes[k])]) << c.name << ", node " << nodes[k];
  }
}

// Nodes with other than two passable edges (self-loops aside): the hubs before any loop of
// two-edge nodes is given one.
std::size_t nodesNotOnAChain(const GvdGraph& graph, double min_clearance_m) {
  std::size_t n = 0;
  for (int u = 0; u < int(graph.nodeCount()); ++u) {
    int degree = 0;
    for (std::uint32_t e : graph.incident(u))
      degree += graph.edges()[e].min_clearance_m >= min_clearance_m;
    n += degree != 2;
  }
  return n;
}

TEST(ChainGraph, ALoopWithoutAHubGetsOne) {
  // At 0.95 m of clearance the robot fits round the pillar (about 1 m from it) but along no
  // spur to the room's corners: the loop's nodes all have two passable edges.
  Gvd gvd;
  gvd.build(pillarRoom());
  const ChainGraph chains(gvd.graph(), 0.95);
  EXPECT_EQ(chains.hubCount(), nodesNotOnAChain(gvd.graph(), 0.95) + 1);
}

TEST(ChainGraph, ASearchPopsFarFewerNodesThanTheGraphHas) {
  Gvd gvd;
  gvd.build(makeRoomMap(300, 200, 3));
  const ChainGraph chains(gvd.graph(), 0.18);
  // Nodes are sampled every 0.5 m along the diagram's edges: most sit inside chains.
  EXPECT_LT(chains.hubCount(), gvd.graph().nodeCount() / 2);
  EXPECT_GT(chains.hubCount(), 0u);
}

// The Gvd keeps one ChainGraph while its graph stands: asked twice it is the same one, and after
// an update that changed the diagram, or for another clearance, it is that of the graph as it
// is now (the distances of a ChainGraph built afresh).
TEST(ChainGraph, TheGvdKeepsItsChainGraphUntilTheGraphChanges) {
  OccupancyGrid map = makeRoomMap(300, 200, 3);
  Gvd gvd;
  gvd.build(map);
  const ChainGraph* first = &gvd.chains(0.18);
  EXPECT_EQ(&gvd.chains(0.18), first);
  const std::vector<std::pair<int, double>> seeds{{0, 0.0}};
  const auto expectFresh = [&](double clearance_m) {
    const std::vector<double> kept = gvd.chains(clearance_m).distances(seeds);
    const std::vector<double> fresh = ChainGraph(gvd.graph(), clearance_m).distances(seeds);
    ASSERT_EQ(kept.size(), fresh.size());
    for (std::size_t i = 0; i < kept.size(); ++i) ASSERT_EQ(kept[i], fresh[i]) << "node " << i;
  };
  expectFresh(0.45);
  const std::size_t nodes_before = gvd.graph().nodeCount();
  test::rect(map, 100, 60, 140, 100, kOccupied);  // a block in a room: the diagram goes round it
  gvd.update(map, CellBox{100, 60, 140, 100});
  ASSERT_NE(gvd.graph().nodeCount(), nodes_before);
  expectFresh(0.45);  // the clearance asked for last: kept only if the graph had not changed
  expectFresh(0.18);
}

}  // namespace
}  // namespace gvdx
