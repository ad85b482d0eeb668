// gvdx gvd: build the GVD of a map, print median stage timings and the diagram's size.

#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "gvd_common.h"
#include "gvdx/common/error.h"
#include "gvdx/gvd/coverage.h"
#include "gvdx/gvd/gvd.h"
#include "gvdx/gvd/pooling.h"
#include "gvdx/viz/png.h"

namespace gvdx::cli {

namespace {

struct GvdArgs {
  std::string map;
  std::string algo = "exact";
  int repeat = 5;
  bool json = false;
  std::string out;
};

int runGvd(const GvdArgs& a) {
  if (a.repeat < 1) throw InputError("--repeat must be >= 1");
  const LoadedMap loaded = loadMap(a.map);
  const OccupancyGrid& map = loaded.grid;
  std::vector<double> dist, voro, graph, total;
  Gvd exact;
  PoolingGvd pooling;
  using Clock = std::chrono::steady_clock;
  for (int r = 0; r < a.repeat; ++r) {
    const auto t0 = Clock::now();
    if (a.algo == "exact") {
      exact.build(map);
      (void)exact.graph();
      dist.push_back(exact.timings().distance_ms);
      voro.push_back(exact.timings().voronoi_ms);
      graph.push_back(exact.timings().graph_ms);
    } else {
      pooling.build(map);
      (void)pooling.graph();
      dist.push_back(pooling.distanceMs());
      voro.push_back(pooling.voronoiMs());
      graph.push_back(pooling.graphMs());
    }
    total.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  const bool is_exact = a.algo == "exact";
  const GvdGraph& g = is_exact ? exact.graph() : pooling.graph();
  const std::size_t cells = is_exact ? exact.gvdCellCount() : pooling.gvdCellCount();
  const std::vector<std::uint8_t>& mask = is_exact ? exact.gvdMask() : pooling.gvdMask();
  // Both engines build their graph with the default options.
  const GvdCoverage coverage =
      measureGraphCoverage(map.geometry(), mask, g, GvdGraphOptions{}.spur_factor);
  if (!a.out.empty()) {
    MapCanvas canvas(map, pictureScale(map.geometry()));
    drawGvd(canvas, map.geometry(), mask, g);
    writePng(canvas.image(), a.out);
  }
  if (a.json) {
    nlohmann::ordered_json j;
    j["map"] = a.map;
    j["algo"] = a.algo;
    j["width"] = map.width();
    j["height"] = map.height();
    j["repeat"] = a.repeat;
    j["distance_ms"] = median(dist);
    j["voronoi_ms"] = median(voro);
    j["graph_ms"] = median(graph);
    j["total_ms"] = median(total);
    j["gvd_cells"] = cells;
    j["nodes"] = g.nodeCount();
    j["edges"] = g.edgeCount();
    j["components"] = g.componentCount();
    j["diagram_components"] = diagramComponents(map.geometry(), mask);
    j["cycle_rank"] = g.cycleRank();
    j["diagram_cells_far"] = coverage.far_cells;
    j["diagram_far_reach_max_cells"] = coverage.far_reach_max_cells;
    j["diagram_cells_unexplained"] = coverage.unexplained_cells;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("map: %s (%d x %d cells)\nalgo: %s\nrepeat: %d\n", a.map.c_str(), map.width(),
                map.height(), a.algo.c_str(), a.repeat);
    std::printf("distance_ms: %.3f\nvoronoi_ms: %.3f\ngraph_ms: %.3f\ntotal_ms: %.3f\n",
                median(dist), median(voro), median(graph), median(total));
    std::printf("gvd_cells: %zu\nnodes: %zu\nedges: %zu\ncomponents: %d\ndiagram_components: %d\n",
                cells, g.nodeCount(), g.edgeCount(), g.componentCount(),
                diagramComponents(map.geometry(), mask));
    std::printf(
        "diagram_cells_far: %zu\ndiagram_far_reach_max_cells: %.1f\n"
        "diagram_cells_unexplained: %zu\n",
        coverage.far_cells, coverage.far_reach_max_cells, coverage.unexplained_cells);
  }
  return 0;
}

}  // namespace

void addGvdCommand(CLI::App& root, Action& action) {
  CLI::App* cmd = root.add_subcommand("gvd", "build the GVD of a map and report timings");
  auto args = std::make_shared<GvdArgs>();
  cmd->add_option("--map", args->map, "map_server YAML file")->required();
  cmd->add_option("--algo", args->algo, "exact (default) or pooling (the paper's model)")
      ->check(CLI::IsMember({"exact", "pooling"}));
  cmd->add_option("--repeat", args->repeat, "builds to take the median over (default 5)");
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->add_option("--out", args->out, "draw the diagram over the map (PNG)");
  cmd->callback([&action, args] { action = [args] { return runGvd(*args); }; });
}

}  // namespace gvdx::cli
