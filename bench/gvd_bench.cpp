// GVD engine microbenchmarks: exact build by stage, incremental update along an exploration
// sequence vs a rebuild on the same sequence, the paper's pooling model, GVD path queries.
// Maps: seeded building-like room maps (gvdx/gvd/synthetic.h) at 300x300 and 1000x1000.
// Run: gvd_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>

#include "gvdx/gvd/gvd.h"
#include "gvdx/gvd/planner.h"
#include "gvdx/gvd/pooling.h"
#include "gvdx/gvd/synthetic.h"
#include "gvdx/io/map_io.h"

namespace {

using namespace gvdx;

constexpr std::uint64_t kSeed = 42;

const OccupancyGrid& roomMap(int size) {
  static std::map<int, OccupancyGrid> cache;
  auto it = cache.find(size);
  if (it == cache.end()) it = cache.emplace(size, makeRoomMap(size, size, kSeed)).first;
  return it->second;
}

// Manual timings use this thread's CPU time: on a shared, overloaded host the wall clock mostly
// measures the run queue. (Google Benchmark's own CPU column is the process CPU time.)
struct CpuTime {
  double s = 0.0;
};
CpuTime cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return {double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec)};
}
double seconds(CpuTime a, CpuTime b) {
  return b.s - a.s;
}

// Exact full build: distance + Voronoi + graph.
void BM_ExactFullBuild(benchmark::State& state) {
  const OccupancyGrid& map = roomMap(int(state.range(0)));
  Gvd gvd;
  double dist = 0, voro = 0, graph = 0;
  for (auto _ : state) {
    gvd.build(map);
    benchmark::DoNotOptimize(gvd.graph().nodeCount());
    dist += gvd.timings().distance_ms;
    voro += gvd.timings().voronoi_ms;
    graph += gvd.timings().graph_ms;
  }
  const double n = double(state.iterations());
  state.counters["distance_ms"] = dist / n;
  state.counters["voronoi_ms"] = voro / n;
  state.counters["graph_ms"] = graph / n;
  state.counters["gvd_cells"] = double(gvd.gvdCellCount());
  state.counters["nodes"] = double(gvd.graph().nodeCount());
  state.counters["components"] = double(gvd.graph().componentCount());
}
BENCHMARK(BM_ExactFullBuild)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond);

// The paper's pooling model, same maps (distance + Laplacian diagram + graph).
void BM_PoolingFullBuild(benchmark::State& state) {
  const OccupancyGrid& map = roomMap(int(state.range(0)));
  PoolingGvd pooling;
  for (auto _ : state) {
    pooling.build(map);
    benchmark::DoNotOptimize(pooling.graph().nodeCount());
  }
  state.counters["gvd_cells"] = double(pooling.gvdCellCount());
  state.counters["components"] = double(pooling.graph().componentCount());
}
BENCHMARK(BM_PoolingFullBuild)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PoolingFullBuild)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(2);

// Exploration replay: a robot with a 6 m (60 cell) laser walking the map depth first, a scan
// every 0.3 m. Each iteration is one scan (the scan itself is not timed), the iterations the whole
// walk (phase: the percentage of the walk skipped first, 0); known_fraction: the map's cells known
// after the last timed scan. On 300 x 300 only: on 1000 x 1000 the lattice walk cannot pass most
// doors and ends with 6 % of the map known (BM_SnakeSequence covers that map). The whole walk on
// the 300 x 300 map, from its first scan to its last (1801 scans).
constexpr int kWalkScans300 = 1801;

struct Sequence {
  Sequence(int size, int phase_percent) : truth(roomMap(size)) {
    restart();
    const std::size_t skip = replay->scanCount() * std::size_t(phase_percent) / 100;
    CellBox box;
    for (std::size_t i = 0; i < skip; ++i) replay->step(&box);
    gvd.build(replay->known());
    (void)gvd.graph();
  }
  void restart() {
    replay = std::make_unique<ExplorationReplay>(truth, 60, 3);
    gvd.build(replay->known());
  }
  CellBox next() {
    CellBox box;
    while (!replay->step(&box)) restart();
    return box;
  }
  const OccupancyGrid& truth;
  std::unique_ptr<ExplorationReplay> replay;
  Gvd gvd;
};

void BM_IncrementalUpdate(benchmark::State& state) {
  Sequence seq(int(state.range(0)), int(state.range(2)));
  const bool with_graph = state.range(1) != 0;
  std::size_t rebuilds = 0, changed = 0;
  for (auto _ : state) {
    const CellBox box = seq.next();
    const CpuTime t0 = cpuNow();
    const GvdUpdateStats st = seq.gvd.update(seq.replay->known(), box);
    if (with_graph) benchmark::DoNotOptimize(seq.gvd.graph().nodeCount());
    state.SetIterationTime(seconds(t0, cpuNow()));
    rebuilds += st.full_rebuild;
    changed += st.changed_cells;
  }
  state.counters["full_rebuilds"] = double(rebuilds);
  state.counters["changed_cells"] = double(changed) / double(state.iterations());
  state.counters["known_fraction"] = seq.replay->knownFraction();
}
BENCHMARK(BM_IncrementalUpdate)
    ->ArgsProduct({{300}, {0, 1}, {0}})
    ->ArgNames({"size", "graph", "phase"})
    ->UseManualTime()
    ->Iterations(kWalkScans300)
    ->Unit(benchmark::kMillisecond);

// The same walk with `batch` scans recorded (Gvd::record) before one refresh and graph update, as
// the gvd explorer does between two reads of its GVD (at 15 scans a second and an extraction at
// most every 0.3 s, about 4.5 scans): each iteration is one batch, scan_ms the time per scan.
void BM_RecordedScans(benchmark::State& state) {
  Sequence seq(300, 0);
  const int batch = int(state.range(0));
  double total_s = 0.0;
  std::size_t scans = 0;
  for (auto _ : state) {
    std::vector<CellBox> boxes;
    for (int k = 0; k < batch; ++k) boxes.push_back(seq.next());
    const CpuTime t0 = cpuNow();
    for (const CellBox& box : boxes) seq.gvd.record(seq.replay->known(), box);
    seq.gvd.refresh();
    benchmark::DoNotOptimize(seq.gvd.graph().nodeCount());
    const double s = seconds(t0, cpuNow());
    state.SetIterationTime(s);
    total_s += s;
    scans += boxes.size();
  }
  state.counters["scan_ms"] = 1e3 * total_s / double(scans);
}
// Both cover the whole walk.
BENCHMARK(BM_RecordedScans)
    ->Arg(1)
    ->ArgName("batch")
    ->UseManualTime()
    ->Iterations(kWalkScans300)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RecordedScans)
    ->Arg(4)
    ->ArgName("batch")
    ->UseManualTime()
    ->Iterations(kWalkScans300 / 4)
    ->Unit(benchmark::kMillisecond);

// The 1000 x 1000 snake exploration (ExplorationReplay::snake: a 5 m disc revealed every metre
// along rows 8 m apart, 1313 steps, the whole map known at the end). One iteration is the whole
// sequence; every step is timed on its own: step_mean_ms and step_max_ms over the steps,
// graph_mean_ms the graph's part. mode 0: the update alone, 1: update + graph, 2: a full build +
// graph of the step's map instead (what the update saves).
void BM_SnakeSequence(benchmark::State& state) {
  const OccupancyGrid& truth = roomMap(int(state.range(0)));
  const bool with_graph = state.range(1) != 0, rebuild = state.range(1) == 2;
  double total_s = 0.0, max_s = 0.0, graph_s = 0.0, known = 0.0;
  std::size_t steps = 0;
  for (auto _ : state) {
    ExplorationReplay replay = ExplorationReplay::snake(truth);
    Gvd gvd;
    gvd.build(replay.known());
    (void)gvd.graph();
    double sequence_s = 0.0;
    for (CellBox box; replay.step(&box);) {
      const CpuTime t0 = cpuNow();
      if (rebuild)
        gvd.build(replay.known());
      else
        gvd.update(replay.known(), box);
      const CpuTime t1 = cpuNow();
      if (with_graph) benchmark::DoNotOptimize(gvd.graph().nodeCount());
      const CpuTime t2 = cpuNow();
      sequence_s += seconds(t0, t2);
      max_s = std::max(max_s, seconds(t0, t2));
      graph_s += seconds(t1, t2);
      ++steps;
    }
    state.SetIterationTime(sequence_s);
    total_s += sequence_s;
    known = replay.knownFraction();
  }
  state.counters["steps"] = double(steps) / double(state.iterations());
  state.counters["step_mean_ms"] = 1e3 * total_s / double(steps);
  state.counters["step_max_ms"] = 1e3 * max_s;
  state.counters["graph_mean_ms"] = 1e3 * graph_s / double(steps);
  state.counters["known_fraction"] = known;
}
BENCHMARK(BM_SnakeSequence)
    ->ArgsProduct({{1000}, {0, 1, 2}})
    ->ArgNames({"size", "mode"})
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// The same sequence, rebuilt from scratch after every scan.
void BM_RebuildOnSequence(benchmark::State& state) {
  Sequence seq(int(state.range(0)), int(state.range(2)));
  const bool with_graph = state.range(1) != 0;
  Gvd fresh;
  fresh.build(seq.replay->known());
  for (auto _ : state) {
    seq.next();
    const CpuTime t0 = cpuNow();
    fresh.build(seq.replay->known());
    if (with_graph) benchmark::DoNotOptimize(fresh.graph().nodeCount());
    state.SetIterationTime(seconds(t0, cpuNow()));
  }
}
BENCHMARK(BM_RebuildOnSequence)
    ->ArgsProduct({{300}, {0, 1}, {0}})
    ->ArgNames({"size", "graph", "phase"})
    ->UseManualTime()
    ->Iterations(kWalkScans300)
    ->Unit(benchmark::kMillisecond);

// The graph alone along the same sequence: the local re-extraction (graph() after each update)
// against a full extraction of the same diagram (the update itself is not timed in either).
void BM_GraphOnSequence(benchmark::State& state) {
  Sequence seq(int(state.range(0)), int(state.range(1)));
  const bool local = state.range(2) != 0;
  GvdGraphBuilder full;
  GvdGraph recycled;
  std::size_t retraced = 0, nodes = 0;
  for (auto _ : state) {
    const CellBox box = seq.next();
    seq.gvd.update(seq.replay->known(), box);
    if (!local) (void)seq.gvd.graph();  // keep the engine's own graph current too (untimed)
    const CpuTime t0 = cpuNow();
    if (local) {
      nodes = seq.gvd.graph().nodeCount();
    } else {
      GvdGraphInput in;
      in.geometry = seq.gvd.geometry();
      in.gvd = seq.gvd.gvdMask().data();
      in.sqdist = seq.gvd.sqDistances().data();
      in.unknown = seq.gvd.unknownMask().data();
      recycled = full.build(in, seq.gvd.options().graph, std::move(recycled));
      nodes = recycled.nodeCount();
    }
    state.SetIterationTime(seconds(t0, cpuNow()));
    retraced += local ? seq.gvd.graphStats().cells_retraced : full.lastStats().cells_retraced;
  }
  state.counters["cells_retraced"] = double(retraced) / double(state.iterations());
  state.counters["gvd_cells"] = double(seq.gvd.gvdCellCount());
  state.counters["nodes"] = double(nodes);
}
BENCHMARK(BM_GraphOnSequence)
    ->ArgsProduct({{300}, {0}, {1, 0}})
    ->ArgNames({"size", "phase", "local"})
    ->UseManualTime()
    ->Iterations(kWalkScans300)
    ->Unit(benchmark::kMillisecond);

Point2 robotPosition(const Gvd& gvd) {
  // The free cell of largest clearance (deterministic).
  const GridGeometry& g = gvd.geometry();
  std::size_t best = 0;
  for (std::size_t i = 0; i < g.cellCount(); ++i)
    if (!gvd.obstacleMask()[i] && gvd.sqDistances()[i] > gvd.sqDistances()[best]) best = i;
  return g.centerOf(g.cellAt(best));
}

// One-to-many: GVD path distance from the robot to every graph node.
void BM_OneToMany(benchmark::State& state) {
  Gvd gvd;
  gvd.build(roomMap(int(state.range(0))));
  GvdPlanner planner(gvd);
  const Point2 from = robotPosition(gvd);
  std::size_t reached = 0;
  for (auto _ : state) {
    const std::vector<double> d = planner.distancesToNodes(from);
    reached =
        std::size_t(std::count_if(d.begin(), d.end(), [](double v) { return std::isfinite(v); }));
    benchmark::DoNotOptimize(d.data());
  }
  state.counters["nodes"] = double(gvd.graph().nodeCount());
  state.counters["hubs"] =
      double(ChainGraph(gvd.graph(), GvdPlannerOptions{}.robot_radius_m - 1e-12).hubCount());
  state.counters["reached"] = double(reached);
}
BENCHMARK(BM_OneToMany)->Arg(300)->Arg(1000)->Arg(2000)->Unit(benchmark::kMicrosecond);

// The global tour's matrix: GVD path distances between 40 points spread over the map (the
// strategy's default max_clusters), each search stopped once the points' nodes are settled.
void BM_DistanceMatrix(benchmark::State& state) {
  Gvd gvd;
  gvd.build(roomMap(int(state.range(0))));
  GvdPlanner planner(gvd);
  std::vector<Point2> points;
  SeededRng rng(7);
  const GridGeometry& g = gvd.geometry();
  while (points.size() < 40) {
    const Cell c{rng.uniform(0, g.width() - 1), rng.uniform(0, g.height() - 1)};
    if (planner.traversable(c)) points.push_back(g.centerOf(c));
  }
  const int threads = int(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(planner.distanceMatrix(points, threads).data());
  state.counters["nodes"] = double(gvd.graph().nodeCount());
}
BENCHMARK(BM_DistanceMatrix)
    ->ArgsProduct({{300, 1000, 2000}, {1, 2}})
    ->ArgNames({"size", "threads"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// Point-to-point GVD plan across the map.
void BM_PlanGvd(benchmark::State& state) {
  Gvd gvd;
  const OccupancyGrid& map = roomMap(int(state.range(0)));
  gvd.build(map);
  GvdPlanner planner(gvd);
  const Point2 a = robotPosition(gvd);
  // The traversable cell farthest (straight line) from a.
  Point2 b = a;
  for (std::size_t i = 0; i < map.geometry().cellCount(); i += 7) {
    const Cell c = map.geometry().cellAt(i);
    const Point2 p = map.geometry().centerOf(c);
    if (planner.traversable(c) && distance(p, a) > distance(b, a)) b = p;
  }
  double len = 0;
  for (auto _ : state) {
    const GvdPath p = planner.plan(a, b);
    len = p.length_m;
    benchmark::DoNotOptimize(p.points.data());
  }
  state.counters["length_m"] = len;
}
BENCHMARK(BM_PlanGvd)->Arg(300)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

namespace {
// The exact distance transform alone (column pass + row pass).
void BM_ExactDistanceOnly(benchmark::State& state) {
  const gvdx::OccupancyGrid& map = roomMap(int(state.range(0)));
  std::vector<std::uint8_t> o(map.data().size());
  for (std::size_t i = 0; i < o.size(); ++i) o[i] = map[i] != gvdx::kFree;
  std::vector<std::int32_t> sq, fx, fy;
  for (auto _ : state) {
    gvdx::exactFeatureTransform(o.data(), map.width(), map.height(), sq, fx, fy);
    benchmark::DoNotOptimize(sq.data());
  }
}
BENCHMARK(BM_ExactDistanceOnly)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond);
}  // namespace

// Real and built-in maps: maps/real/*.yaml and maps/env-*.yaml.
namespace {

void BM_MapExact(benchmark::State& state, std::string path) {
  const gvdx::LoadedMap m = gvdx::loadMap(path);
  gvdx::Gvd gvd;
  for (auto _ : state) {
    gvd.build(m.grid);
    benchmark::DoNotOptimize(gvd.graph().nodeCount());
  }
  state.counters["cells"] = double(m.grid.geometry().cellCount());
  state.counters["gvd_cells"] = double(gvd.gvdCellCount());
  state.counters["components"] = double(gvd.graph().componentCount());
}

void BM_MapPooling(benchmark::State& state, std::string path) {
  const gvdx::LoadedMap m = gvdx::loadMap(path);
  gvdx::PoolingGvd pooling;
  for (auto _ : state) {
    pooling.build(m.grid);
    benchmark::DoNotOptimize(pooling.graph().nodeCount());
  }
  state.counters["components"] = double(pooling.graph().componentCount());
}

void BM_MapOneToMany(benchmark::State& state, std::string path) {
  const gvdx::LoadedMap m = gvdx::loadMap(path);
  gvdx::Gvd gvd;
  gvd.build(m.grid);
  gvdx::GvdPlanner planner(gvd);
  const gvdx::Point2 from = robotPosition(gvd);
  for (auto _ : state) benchmark::DoNotOptimize(planner.distancesToNodes(from).data());
  state.counters["nodes"] = double(gvd.graph().nodeCount());
}

const int kRegistered = [] {
  std::vector<std::string> maps;
  namespace fs = std::filesystem;
  for (const std::string& dir :
       {std::string(GVDX_SOURCE_DIR "/maps/real"), std::string(GVDX_SOURCE_DIR "/maps")}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".yaml" && e.path().filename() != "envs.yaml")
        maps.push_back(e.path().string());
  }
  std::sort(maps.begin(), maps.end());
  for (const std::string& p : maps) {
    const std::string name = fs::path(p).stem().string();
    benchmark::RegisterBenchmark(("BM_MapExact/" + name).c_str(), BM_MapExact, p)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_MapPooling/" + name).c_str(), BM_MapPooling, p)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
    benchmark::RegisterBenchmark(("BM_MapOneToMany/" + name).c_str(), BM_MapOneToMany, p)
        ->Unit(benchmark::kMicrosecond);
  }
  return int(maps.size());
}();

}  // namespace

namespace {
// The graph alone, from a built diagram.
void BM_GraphOnly(benchmark::State& state) {
  gvdx::Gvd gvd;
  gvd.build(roomMap(int(state.range(0))));
  gvdx::GvdGraphBuilder builder;
  gvdx::GvdGraphInput in;
  in.geometry = gvd.geometry();
  in.gvd = gvd.gvdMask().data();
  in.sqdist = gvd.sqDistances().data();
  in.unknown = gvd.unknownMask().data();
  for (auto _ : state) benchmark::DoNotOptimize(builder.build(in, gvd.options().graph).nodeCount());
}
BENCHMARK(BM_GraphOnly)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond);
}  // namespace
