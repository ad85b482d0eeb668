// The GVD graph keeps the diagram's connectivity: as many graph components as 8-connected
// diagram components, on every map family the explorers meet and on every shipped map. Where two
// diagonal branches cross inside a 2 x 2 block of diagram cells the graph used to split (willow:
// 72 graph components for 69 of the diagram). And it covers the diagram: every diagram cell is
// within one cell of a node or edge cell, or in a piece the graph leaves out on purpose (a pruned
// spur, or an artefact a few cells long: gvdx/gvd/coverage.h).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "gvdx/gvd/coverage.h"
#include "gvdx/gvd/gvd.h"
#include "gvdx/gvd/synthetic.h"
#include "gvdx/io/map_io.h"
#include "test_maps.h"

namespace gvdx {
namespace {

GvdCoverage coverageOf(const OccupancyGrid& map, double spur_factor) {
  GvdOptions options;
  options.graph.spur_factor = spur_factor;
  Gvd gvd(options);
  gvd.build(map);
  return measureGraphCoverage(gvd.geometry(), gvd.gvdMask(), gvd.graph(), spur_factor);
}

void expectConnectivityKept(const OccupancyGrid& map, const std::string& what) {
  Gvd gvd;
  gvd.build(map);
  EXPECT_EQ(gvd.graph().componentCount(), gvd.diagramComponentCount()) << what;
  const GvdCoverage c = measureGraphCoverage(gvd.geometry(), gvd.gvdMask(), gvd.graph(),
                                             gvd.options().graph.spur_factor);
  EXPECT_EQ(c.unexplained_cells, 0u) << what << ": " << c.unexplained_pieces << " pieces";
  // With pruning off only the artefacts stay out, and they are a few cells long.
  const GvdCoverage unpruned = coverageOf(map, 0.0);
  EXPECT_EQ(unpruned.unexplained_cells, 0u) << what << " unpruned";
  EXPECT_LE(unpruned.far_reach_max_cells, kArtefactReachCells) << what << " unpruned";
}

// Walls at an angle: staircases of cells in every direction, crossing each other.
OccupancyGrid diagonalWalls(int size, double angle_deg, std::uint64_t seed) {
  OccupancyGrid map(GridGeometry(size, size, 0.1), kFree);
  SeededRng rng(seed);
  const double a = angle_deg * M_PI / 180.0;
  for (int wall = 0; wall < 8; ++wall) {
    const double x0 = rng.uniform(0, size - 1), y0 = rng.uniform(0, size - 1);
    const double dir = a + wall * M_PI / 4.0;
    for (int s = 0; s < size / 2; ++s) {
      const Cell c{int(x0 + s * std::cos(dir)), int(y0 + s * std::sin(dir))};
      if (map.geometry().contains(c)) map.at(c) = kOccupied;
    }
  }
  return map;
}

TEST(GvdConnectivity, RoomMapsKeepTheirComponents) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed)
    expectConnectivityKept(makeRoomMap(300 + int(seed) * 37, 240, seed),
                           "rooms " + std::to_string(seed));
  expectConnectivityKept(makeRoomMap(1000, 1000, 5), "rooms 1000 x 1000");
}

TEST(GvdConnectivity, RandomBlocksClutterAndSaltNoiseKeepTheirComponents) {
  std::uint64_t seed = 1;
  for (double p : {0.002, 0.01, 0.05, 0.1}) {
    for (double unknown : {0.0, 0.05}) {
      expectConnectivityKept(test::randomMap(200, 150, p, unknown, seed++),
                             "salt noise p " + std::to_string(p));
    }
  }
  for (int k = 0; k < 6; ++k) {
    OccupancyGrid map = test::room(400, 300);
    SeededRng rng(100 + std::uint64_t(k));
    for (int b = 0; b < 40; ++b) {
      const int x = rng.uniform(2, 380), y = rng.uniform(2, 280);
      test::rect(map, x, y, x + rng.uniform(2, 18), y + rng.uniform(2, 18), kOccupied);
    }
    expectConnectivityKept(map, "random blocks " + std::to_string(k));
  }
}

TEST(GvdConnectivity, DiagonalWallsAtEveryAngleKeepTheirComponents) {
  std::uint64_t seed = 1;
  for (double angle = 0.0; angle < 45.0; angle += 1.0)
    expectConnectivityKept(diagonalWalls(240, angle, seed++), "angle " + std::to_string(angle));
}

TEST(GvdConnectivity, ThinAndWidePassagesKeepTheirComponents) {
  for (int gap = 1; gap <= 12; ++gap) {
    OccupancyGrid map = test::room(120, 80);
    test::rect(map, 59, 0, 61, 80, kOccupied);         // a dividing wall
    test::rect(map, 59, 40, 61, 40 + gap, kFree);      // with a door `gap` cells wide
    test::rect(map, 20, 20, 20 + gap, 60, kOccupied);  // and a pillar as wide
    expectConnectivityKept(map, "gap " + std::to_string(gap));
  }
}

TEST(GvdConnectivity, EveryShippedMapKeepsItsComponents) {
  int maps = 0;
  for (const auto& dir : {"maps", "maps/real"}) {
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(GVDX_SOURCE_DIR) + "/" + dir)) {
      if (entry.path().extension() != ".yaml" || entry.path().filename() == "envs.yaml") continue;
      expectConnectivityKept(loadMap(entry.path().string()).grid, entry.path().string());
      ++maps;
    }
  }
  EXPECT_GE(maps, 15);
}

// The coverage check fails on a graph that drops real branches: spurs pruned up to 10 x their
// junction's radius instead of 1 x leave out dead ends the check does not accept.
TEST(GvdConnectivity, CoverageCheckFailsOnAGraphThatDropsRealBranches) {
  for (const char* map : {"maps/env-6.yaml", "maps/real/willow-full_closed.yaml"}) {
    const OccupancyGrid grid = loadMap(std::string(GVDX_SOURCE_DIR) + "/" + map).grid;
    GvdOptions options;
    options.graph.spur_factor = 10.0;
    Gvd gvd(options);
    gvd.build(grid);
    const GvdCoverage c = measureGraphCoverage(gvd.geometry(), gvd.gvdMask(), gvd.graph(), 1.0);
    EXPECT_GT(c.unexplained_cells, 20u) << map;
    EXPECT_GT(c.far_reach_max_cells, 14.0) << map;
  }
  // A graph that lacks a connection: built with a wall across the room, checked against the
  // diagram without it. The line through the missing wall reaches 32 cells from the graph.
  OccupancyGrid open = test::room(120, 80), closed = open;
  test::rect(closed, 59, 0, 61, 80, kOccupied);
  Gvd with_wall, without_wall;
  with_wall.build(closed);
  without_wall.build(open);
  const GvdCoverage c =
      measureGraphCoverage(without_wall.geometry(), without_wall.gvdMask(), with_wall.graph(), 1.0);
  EXPECT_GT(c.unexplained_cells, 0u);
}

}  // namespace
}  // namespace gvdx
