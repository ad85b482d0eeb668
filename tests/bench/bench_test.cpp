// The bench harness: determinism, resume, error rows, bad input and the report layout.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../sim/test_maps.h"
#include "gvdx/bench/bench_report.h"
#include "gvdx/bench/benchmark.h"
#include "gvdx/common/error.h"
#include "gvdx/gvd/gvd.h"
#include "gvdx/io/config.h"
#include "gvdx/io/map_io.h"
#include "gvdx/ompl/informed_rrt.h"
#include "gvdx/sim/world.h"

namespace gvdx {
namespace {
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("gvdx_bench_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// runs.csv without its wall-clock column.
std::string withoutWallClock(const std::string& csv) {
  std::stringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream l(line);
    std::string c;
    while (std::getline(l, c, ',')) cols.push_back(c);
    // The header names the column (gvdx/bench/bench_report.h's kRunsCsvHeader).
    const std::size_t wall = 16;
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (i != wall) out += cols[i] + ",";
    out += "\n";
  }
  return out;
}

BenchOptions tinyBench(const fs::path& out) {
  BenchOptions o;
  o.envs = {"env-1"};
  o.methods = {"nearest"};
  o.trials = 2;
  o.jobs = 2;
  o.deterministic = true;
  o.out_dir = out.string();
  o.reference_tour = false;
  o.planning.pairs = 0;  // the planning experiment has its own tests
  return o;
}

BenchResults runAndReport(const BenchOptions& o, RunConfig config = {}) {
  Benchmark bench(o, config);
  BenchResults r = bench.run();
  writeBenchReports(r);
  return r;
}

TEST(Bench, DeterministicRerunGivesIdenticalRows) {
  const fs::path a = scratch("det_a"), b = scratch("det_b");
  const BenchResults ra = runAndReport(tinyBench(a));
  BenchOptions serial = tinyBench(b);
  serial.jobs = 1;  // one thread or two: the same rows
  const BenchResults rb = runAndReport(serial);
  ASSERT_EQ(ra.runs.size(), 2u);
  for (const BenchRun& r : ra.runs) {
    EXPECT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.termination, "finished");
  }
  const std::string csv_a = readFile(a / "runs.csv"), csv_b = readFile(b / "runs.csv");
  EXPECT_EQ(csv_a.substr(0, csv_a.find('\n')), kRunsCsvHeader);
  EXPECT_EQ(withoutWallClock(csv_a), withoutWallClock(csv_b));
  // Trials differ in start and seed; the same start for every method.
  EXPECT_NE(ra.runs[0].start->x, ra.runs[1].start->x);
  EXPECT_EQ(ra.runs[0].seed + 1, ra.runs[1].seed);
  for (const char* f :
       {"summary.json", "table.md", "bench.log", "figures/trajectories-env-1.png",
        "figures/trajectories-env-1.svg", "figures/entropy-env-1.png", "figures/coverage-env-1.svg",
        "figures/time-cost.png", "figures/path-cost.svg", "runs/env-1/nearest/trial-1/result.json"})
    EXPECT_TRUE(fs::exists(a / f)) << f;
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Bench, ResumeSkipsFinishedRunsAndRerunsMissingOrStaleOnes) {
  const fs::path out = scratch("resume");
  const BenchResults first = runAndReport(tinyBench(out));
  const std::string csv = readFile(out / "runs.csv");

  const BenchResults again = runAndReport(tinyBench(out));
  for (const BenchRun& r : again.runs) EXPECT_TRUE(r.resumed);
  EXPECT_EQ(readFile(out / "runs.csv"), csv);  // wall_s read back too
  EXPECT_FALSE(again.runs[0].curves.empty());
  EXPECT_FALSE(again.runs[0].trajectory.empty());
  // The comparisons' compute per decision is read back from result.json as the run had it.
  ASSERT_TRUE(first.runs[0].decision_median_ms);
  EXPECT_EQ(again.runs[0].decision_median_ms, first.runs[0].decision_median_ms);

  fs::remove(out / "runs/env-1/nearest/trial-1/result.json");
  std::ofstream(out / "runs/env-1/nearest/trial-0/result.json", std::ios::app) << "{broken";
  const BenchResults partial = runAndReport(tinyBench(out));
  EXPECT_FALSE(partial.runs[0].resumed);  // unparsable record: rerun
  EXPECT_FALSE(partial.runs[1].resumed);
  EXPECT_EQ(withoutWallClock(readFile(out / "runs.csv")), withoutWallClock(csv));

  RunConfig changed;
  applyConfigSetting(changed, "sim.stuck_time_s=250");
  const BenchResults other = runAndReport(tinyBench(out), changed);
  for (const BenchRun& r : other.runs) EXPECT_FALSE(r.resumed) << "another configuration";

  BenchOptions fresh = tinyBench(out);
  fresh.resume = false;
  for (const BenchRun& r : runAndReport(fresh, changed).runs) EXPECT_FALSE(r.resumed);
  fs::remove_all(out);
}

TEST(Bench, TrialStartsAreSeededReachableAndRoomy) {
  const OccupancyGrid map = testing::twoRooms();
  const Pose2 home{2.0, 2.0, 0.5};
  const RunConfig config;
  const auto s1 = trialStarts(map, home, "two-rooms", 7, 6, 0.5, config.nav, config.robot);
  const auto s2 = trialStarts(map, home, "two-rooms", 7, 6, 0.5, config.nav, config.robot);
  const auto longer = trialStarts(map, home, "two-rooms", 7, 8, 0.5, config.nav, config.robot);
  ASSERT_EQ(s1.size(), 6u);
  EXPECT_EQ(s1, s2);
  EXPECT_EQ(s1.front(), home);
  for (std::size_t k = 0; k < s1.size(); ++k) EXPECT_EQ(longer[k], s1[k]) << "more trials keep";
  World world(map);
  world.setCoverageStart(home.position());
  for (std::size_t k = 1; k < s1.size(); ++k) {
    const Cell c = map.geometry().cellOf(s1[k].position());
    EXPECT_GE(world.clearanceCells(c) * map.geometry().resolution(), 0.5);
    EXPECT_TRUE(world.countsForCoverage(map.geometry().index(c)));
    EXPECT_NE(s1[k], s1[k - 1]);
  }
  EXPECT_NE(trialStarts(map, home, "two-rooms", 8, 3, 0.5, config.nav, config.robot)[1], s1[1])
      << "the seed matters";
}

TEST(Bench, TrialStartsTheRobotCannotDriveToAreDrawnAgain) {
  // Two 5 x 10 m rooms joined only by a 0.3 m gap: free space joins them (coverage counts both),
  // the robot (0.56 m wide inflated) cannot pass. No trial may start in the far room.
  const OccupancyGrid map = testing::boxWorld(100, 100, {{49, 0, 51, 50}, {49, 53, 51, 100}});
  const Pose2 home{2.0, 2.0, 0.5};
  World world(map);
  world.setCoverageStart(home.position());
  ASSERT_TRUE(world.countsForCoverage(map.geometry().index(map.geometry().cellOf({7.5, 5.0}))));
  const RunConfig config;
  const auto starts = trialStarts(map, home, "gap", 7, 30, 0.5, config.nav, config.robot);
  ASSERT_EQ(starts.size(), 30u);
  for (std::size_t k = 1; k < starts.size(); ++k) {
    EXPECT_LT(starts[k].x, 4.9) << "trial " << k << " starts beyond the gap";
    EXPECT_NE(starts[k], home) << "trial " << k << " fell back to the default start";
  }
}

TEST(Bench, TrialStartsAreExactlyThePosesRunsCsvPrints) {
  // The printed start must parse back to the very same doubles: `gvdx explore --start` with
  // it has to rerun the bench's run, and a start 1 ulp off is a different run.
  const OccupancyGrid map = testing::twoRooms();
  const auto starts = trialStarts(map, {2.0, 2.0, 0.5}, "two-rooms", 3, 12, 0.3, RunConfig{}.nav,
                                  RunConfig{}.robot);
  for (const Pose2& s : starts) {
    const std::string text = benchStartText(s);
    double x = 0, y = 0, yaw = 0;
    ASSERT_EQ(std::sscanf(text.c_str(), "%lf %lf %lf", &x, &y, &yaw), 3);
    EXPECT_EQ(x, s.x) << text;
    EXPECT_EQ(y, s.y) << text;
    EXPECT_EQ(yaw, s.yaw) << text;
  }
}

TEST(Bench, BadInputIsAnInputErrorNamingTheOption) {
  auto expectError = [](BenchOptions o, const std::string& needle) {
    try {
      Benchmark b(o, RunConfig{});
      ADD_FAILURE() << "no error for " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  BenchOptions o = tinyBench({});
  o.out_dir.clear();
  BenchOptions bad = o;
  bad.envs = {"env-1", "no-such-env"};
  expectError(bad, "--envs");
  bad = o;
  bad.envs = {"env-1", "env-1"};
  expectError(bad, "twice");
  bad = o;
  bad.methods = {"nearest", "no-such-method"};
  expectError(bad, "no-such-method");
  bad = o;
  bad.trials = 0;
  expectError(bad, "--trials");
  bad = o;
  bad.jobs = -1;
  expectError(bad, "--jobs");
  bad = o;
  bad.planning.pairs = -1;
  expectError(bad, "--planning-pairs");

  const fs::path empty = scratch("empty");
  fs::create_directories(empty);
  bad = o;
  bad.envs.clear();
  bad.maps_dir = empty.string();
  expectError(bad, "no *.yaml");
  bad.maps_dir = (empty / "missing").string();
  expectError(bad, "no such folder");
  std::ofstream(empty / "file.txt") << "x";
  bad.maps_dir = (empty / "file.txt").string();
  expectError(bad, "not a folder");
  bad.envs = {"env-1"};
  bad.maps_dir = empty.string();
  expectError(bad, "exclude");
  bad = o;
  bad.out_dir = (empty / "file.txt" / "sub").string();
  expectError(bad, "--out");
  fs::remove_all(empty);
}

TEST(Bench, AMapThatFailsIsErrorRowsAndTheRestGoOn) {
  const fs::path maps = scratch("maps"), out = scratch("maps_out");
  fs::create_directories(maps);
  const OccupancyGrid room = testing::boxWorld(40, 30);
  saveMap(room, (maps / "a-room.yaml").string());
  std::ofstream(maps / "b-broken.yaml")
      << "image: missing.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";
  OccupancyGrid solid(GridGeometry(20, 20, 0.1), kOccupied);
  saveMap(solid, (maps / "c-solid.yaml").string());
  saveMap(room, (maps / "d-room.yaml").string());
  BenchOptions o = tinyBench(out);
  o.envs.clear();
  o.maps_dir = maps.string();
  o.trials = 1;
  o.reference_tour = true;
  o.planning.pairs = 1;
  o.planning.rrt_samples = {300};
  const BenchResults r = runAndReport(o);
  ASSERT_EQ(r.runs.size(), 4u);
  EXPECT_TRUE(r.runs[0].ok()) << r.runs[0].error;
  EXPECT_FALSE(r.runs[1].ok());
  EXPECT_NE(r.runs[1].error.find("missing.pgm"), std::string::npos) << r.runs[1].error;
  EXPECT_FALSE(r.runs[2].ok());
  EXPECT_NE(r.runs[2].error.find("no free cell"), std::string::npos) << r.runs[2].error;
  EXPECT_TRUE(r.runs[3].ok()) << r.runs[3].error;
  EXPECT_EQ(r.errors(), 2);
  EXPECT_EQ(r.runs[1].termination, "error");
  const std::string csv = readFile(out / "runs.csv");
  EXPECT_NE(csv.find("b-broken,nearest,0,1,,error,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(out / "runs/d-room/nearest/trial-0/result.json"));
  EXPECT_TRUE(fs::exists(out / "runs/b-broken/nearest/trial-0/error.txt"));
  const std::string table = readFile(out / "table.md");
  EXPECT_NE(table.find("1/1 (1 error)"), std::string::npos) << table;
  // The planning experiment: error rows for the broken and the solid map, the rooms plan.
  const std::size_t planners = planningPlanners(o.planning).size();
  ASSERT_EQ(r.planningRows().size(), 4 * planners);
  EXPECT_EQ(r.planningErrors(), int(2 * planners));
  for (const PlanningRow& row : r.planningRows()) {
    const bool broken = row.map == "b-broken" || row.map == "c-solid";
    EXPECT_EQ(row.ok(), !broken) << row.map << " " << row.planner << ": " << row.error;
  }
  EXPECT_NE(readFile(out / "planning.csv").find("b-broken,0,,,,,gvd,,,,,,,"), std::string::npos)
      << readFile(out / "planning.csv");
  fs::remove_all(maps);
  fs::remove_all(out);
}

TEST(Bench, AMapListGivesEachMapItsStartAndItsRobot) {
  const fs::path maps = scratch("list"), out = scratch("list_out");
  fs::create_directories(maps);
  saveMap(testing::boxWorld(40, 30), (maps / "room.yaml").string());
  std::ofstream(maps / "small-robot.yaml") << "robot:\n  radius_m: 0.1\n";
  std::ofstream(maps / "maps.yaml")
      << "- {name: own, map: room.yaml, start: [1.2, 1.4, 0.5], config: small-robot.yaml}\n"
         "- {name: plain, map: room.yaml, start: [2.5, 1.5, 0]}\n";
  BenchOptions o = tinyBench(out);
  o.envs.clear();
  o.maps_dir = (maps / "maps.yaml").string();
  o.trials = 1;
  const BenchResults r = runAndReport(o);
  ASSERT_EQ(r.maps.size(), 2u);
  ASSERT_EQ(r.runs.size(), 2u);
  for (const BenchRun& run : r.runs) EXPECT_TRUE(run.ok()) << run.error;
  // Trial 0 starts where the list says; each map runs with its own robot.
  ASSERT_TRUE(r.runs[0].start && r.runs[1].start);
  EXPECT_NEAR(r.runs[0].start->x, 1.2, 1e-9);
  EXPECT_NEAR(r.runs[1].start->x, 2.5, 1e-9);
  EXPECT_EQ(r.maps[0].config.robot.radius_m, 0.1);
  EXPECT_EQ(r.maps[1].config.robot.radius_m, RunConfig().robot.radius_m);
  EXPECT_NE(r.maps[0].config_hash, r.maps[1].config_hash);
  const auto result = nlohmann::json::parse(readFile(out / "runs/own/nearest/trial-0/result.json"));
  EXPECT_EQ(result["config"]["robot"]["radius_m"].get<double>(), 0.1);
  EXPECT_NE(readFile(out / "table.md").find("| own | 4m x 3m, robot r 0.1 m |"), std::string::npos)
      << readFile(out / "table.md");
  // Maps the paper never ran get no section of the paper's numbers.
  writeResultsMarkdown(r, (out / "results.md").string());
  EXPECT_EQ(readFile(out / "results.md").find("The paper's improvements"), std::string::npos);
  fs::remove_all(maps);
  fs::remove_all(out);
}

TEST(Bench, TheResultsPageSaysHowMuchDrivingEachMapTakesBesideThePapers) {
  const fs::path out = scratch("demand");
  BenchOptions o = tinyBench(out);
  o.reference_tour = true;
  const BenchResults r = runAndReport(o);
  double path_sum = 0.0;
  int finished = 0;
  for (const BenchRun& run : r.runs)
    if (run.termination == "finished") path_sum += run.path_m, ++finished;
  ASSERT_GT(finished, 0);
  ASSERT_TRUE(r.maps[0].reference);
  writeResultsMarkdown(r, (out / "results.md").string());
  const std::string page = readFile(out / "results.md");
  char row[256];
  // The paper's shortest mean path on its Env-1 is its gvd's, 70.25 m.
  std::snprintf(row, sizeof row, "| env-1 | 10m x 10m | %.1f | %.1f (nearest) | 70.2 | %.2f |",
                r.maps[0].reference->length_m, path_sum / finished, 70.25 / (path_sum / finished));
  EXPECT_NE(page.find(row), std::string::npos) << row << "\n" << page;
  EXPECT_NE(page.find("## The paper's improvements next to gvdx's"), std::string::npos);
  fs::remove_all(out);
}

// planning.csv without its wall-clock columns (time_ms, build_ms).
std::string withoutPlanningTimes(const std::string& csv) {
  std::stringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    std::stringstream l(line);
    std::string c;
    for (int i = 0; std::getline(l, c, ','); ++i)
      if (i != 10 && i != 11) out += c + ",";
    out += "\n";
  }
  return out;
}

// Every row of the planning experiment on the rooms map: in plan order, seeded by its pair,
// endpoints with the clearance asked for, a success no longer than 1.5 x A*'s path.
void expectSanePlanningRows(const std::vector<PlanningRow>& rows,
                            const std::vector<std::string>& planners, const OccupancyGrid& rooms,
                            const BenchOptions& o) {
  Gvd gvd;
  gvd.build(rooms);
  std::map<std::pair<std::string, int>, double> astar;  // (map, pair) -> A*'s length
  for (const PlanningRow& r : rows)
    if (r.planner == "astar") astar[{r.map, r.pair}] = r.length_m;
  const std::size_t per_map = 2 * planners.size();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const PlanningRow& r = rows[i];
    ASSERT_TRUE(r.ok()) << r.planner << ": " << r.error;
    ASSERT_TRUE(r.query);
    EXPECT_EQ(r.map, i < per_map ? "rooms-b" : "rooms");  // file order: "-" sorts before "."
    EXPECT_EQ(r.pair, int(i % per_map / planners.size()));
    EXPECT_EQ(r.planner, planners[i % planners.size()]);
    EXPECT_EQ(r.query->seed, o.seed + std::uint64_t(r.pair));
    for (Point2 p : {r.query->start, r.query->goal})
      EXPECT_GE(gvd.clearance(rooms.geometry().cellOf(p)), o.planning.clearance_m);
    EXPECT_NEAR(r.query->straight_m, distance(r.query->start, r.query->goal), 1e-9);
    // At least a quarter of the candidates' diagonal apart (cells 0.5 m from walls: 8 x 2 m).
    EXPECT_GT(r.query->straight_m, 2.0);
    EXPECT_TRUE(r.success) << r.planner << " pair " << r.pair << " on a simple map";
    EXPECT_GE(r.length_m, r.query->straight_m - 1e-9) << r.planner;
    // A* is the shortest 8-connected path, smoothed: nothing sane is 1.5 times longer.
    const double shortest = astar[{r.map, r.pair}];
    EXPECT_LE(r.length_m, 1.5 * shortest) << r.planner;
    EXPECT_GE(r.time_ms, 0.0);
    EXPECT_EQ(r.build_ms.has_value(), r.planner == "gvd");
  }
  EXPECT_NE(rows[0].query->start, rows[planners.size()].query->start) << "pairs differ";
  EXPECT_NE(rows[0].query->start, rows[per_map].query->start) << "maps' pairs differ";
}

TEST(Bench, PlanningExperimentIsSeededSaneDeterministicAndResumes) {
  const fs::path maps = scratch("plan_maps"), a = scratch("plan_a"), b = scratch("plan_b");
  fs::create_directories(maps);
  const OccupancyGrid rooms = testing::roomsWithDoors();  // three rooms, doors at opposite ends
  // Two maps (the names differ, so do the pairs): with two jobs their Informed RRT* queries
  // compete for OMPL's seed generator.
  saveMap(rooms, (maps / "rooms.yaml").string());
  saveMap(rooms, (maps / "rooms-b.yaml").string());
  BenchOptions o = tinyBench(a);
  o.envs.clear();
  o.maps_dir = maps.string();
  o.trials = 1;
  o.planning.pairs = 2;
  const BenchResults ra = runAndReport(o);
  BenchOptions serial = o;
  serial.out_dir = b.string();
  serial.jobs = 1;
  runAndReport(serial);

  const std::vector<std::string> planners = planningPlanners(o.planning);
  ASSERT_EQ(planners.size(), haveOmpl() ? 4u : 2u);
  const std::vector<PlanningRow> rows = ra.planningRows();
  ASSERT_EQ(rows.size(), 2 * 2 * planners.size());
  const std::string csv = readFile(a / "planning.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), kPlanningCsvHeader);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), long(rows.size()) + 1);
  EXPECT_EQ(withoutPlanningTimes(csv), withoutPlanningTimes(readFile(b / "planning.csv")))
      << "one thread or two: the same pairs, seeds and paths";

  expectSanePlanningRows(rows, planners, rooms, o);

  const nlohmann::json summary = nlohmann::json::parse(readFile(a / "summary.json"));
  ASSERT_TRUE(summary.contains("planning"));
  EXPECT_EQ(summary["planning"]["rows"].size(), rows.size());
  EXPECT_EQ(summary["planning"]["maps"][1]["pairs"].size(), 2u);
  const std::string table = readFile(a / "table.md");
  EXPECT_NE(table.find("Path planning (Fig. 6)"), std::string::npos);
  EXPECT_NE(table.find("| rooms | **gvd** | 2/2 |"), std::string::npos) << table;
  for (const char* f : {"figures/planning.png", "figures/planning.svg", "planning/rooms-b.json"})
    EXPECT_TRUE(fs::exists(a / f)) << f;

  // The results page has the section, the paper's Fig. 6 numbers and the figure.
  writeResultsMarkdown(ra, (a / "results.md").string());
  const std::string page = readFile(a / "results.md");
  for (const char* needle :
       {"Path planning (Fig. 6)", "The paper's Fig. 6", "(results/planning.png)"})
    EXPECT_NE(page.find(needle), std::string::npos) << needle;
  EXPECT_TRUE(fs::exists(a / "results/planning.svg"));

  // Resume reads the experiment back (timings included); other pairs rerun it.
  const BenchResults again = runAndReport(o);
  EXPECT_TRUE(again.maps[0].planning.resumed);
  EXPECT_TRUE(again.maps[1].planning.resumed);
  EXPECT_EQ(readFile(a / "planning.csv"), csv);
  BenchOptions more = o;
  more.planning.pairs = 3;
  const BenchResults other = runAndReport(more);
  EXPECT_FALSE(other.maps[0].planning.resumed);
  EXPECT_EQ(other.planningRows().size(), 2 * 3 * planners.size());

  // Off: no planning outputs.
  BenchOptions off = o;
  off.out_dir = scratch("plan_off").string();
  off.planning.pairs = 0;
  const BenchResults none = runAndReport(off);
  EXPECT_TRUE(none.planningRows().empty());
  EXPECT_FALSE(fs::exists(fs::path(off.out_dir) / "planning.csv"));
  EXPECT_EQ(readFile(fs::path(off.out_dir) / "table.md").find("Path planning"), std::string::npos);
  for (const fs::path& p : {maps, a, b, fs::path(off.out_dir)}) fs::remove_all(p);
}

TEST(Bench, AnUnknownMethodAmongTheDefaultsIsLeftOut) {
  for (const std::string& m : defaultBenchMethods())
    EXPECT_TRUE(m == "gvd" || m == "rrt" || m == "nearest" || m == "greedy" || m == "mexplore");
  EXPECT_FALSE(defaultBenchMethods().empty());
}

// A synthetic bench result for the report layout.
BenchResults fakeResults() {
  BenchResults r;
  r.methods = {"gvd", "nearest"};
  for (const char* env : {"env-1", "env-a"}) {
    BenchMap m;
    m.name = env;
    m.env = env;
    m.width_m = 10;
    m.height_m = 10;
    ReferenceTour t;
    t.length_m = 50.0;
    t.covered = 1.0;
    m.reference = t;
    r.maps.push_back(m);
    for (const auto& method : r.methods)
      for (int k = 0; k < 2; ++k) {
        BenchRun run;
        run.map = env;
        run.method = method;
        run.trial = k;
        run.seed = 1 + k;
        run.start = Pose2{1, 2, 0};
        run.termination = "finished";
        run.time_s = method == "gvd" ? 100.0 + 10 * k : 200.0 + 20 * k;
        run.path_m = method == "gvd" ? 60.0 : 100.0;
        run.coverage = 0.995;
        run.known_coverage = 0.998;
        run.t90_s = 50.0;
        run.t99_s = 90.0;
        r.runs.push_back(run);
      }
  }
  r.runs.back().termination = "error";
  r.runs.back().error = "boom, \"quoted\"";
  return r;
}

TEST(BenchReport, TheBestMeanOfARowIsBoldWhicheverMethodHasIt) {
  BenchResults r = fakeResults();
  for (BenchRun& run : r.runs)
    if (run.method == "nearest") run.time_s = 50.0;  // nearest now beats gvd's 105 s
  const std::string t = benchTableMarkdown(r);
  EXPECT_NE(t.find("| **50.00 ± 0.00** (-110.00%) | 105.00 ± 7.07 |"), std::string::npos) << t;
}

TEST(BenchReport, EarlyStopsAreFailuresAndLeftOutOfTheMeans) {
  BenchResults r = fakeResults();
  for (BenchRun& run : r.runs) {
    if (run.map != "env-1") continue;
    if (run.method == "nearest") {
      run.time_s = run.trial == 0 ? 50.0 : 70.0;  // mean 60 s: the row's best, not gvd
      run.decision_median_ms = run.trial == 0 ? 2.0 : 4.0;
    } else if (run.trial == 1) {
      run.termination = "early_stop";  // 110 s at full coverage would still be gvd's mean
      run.time_s = 10.0;               // and 10 s, counted, would make gvd the best
    } else {
      run.decision_median_ms = 1.0;
    }
  }
  const std::string t = benchTableMarkdown(r);
  // All methods: gvd's mean is its one finished run, nearest's 60 s is bold.
  EXPECT_NE(t.find("| env-1 | 10m x 10m | **60.00 ± 14.14** (-66.67%) | 100.00 ± 0.00 |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| env-1 | 10m x 10m | 0/2 | 1/2 (1 early stop) |"), std::string::npos) << t;
  // Comparison B: 60 ± t(0.975, 1) * 14.14 / sqrt(2) = 60 ± 127.1; the paired difference is over
  // trial 0 alone (gvd's trial 1 stopped early): 50 - 100, no interval from one pair.
  EXPECT_NE(t.find("## Comparison B (the stronger), Table I: simulated environments"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| env-1 | 10m x 10m | **60.0 ± 127.1**; Δ -50.0 | 100.0 [1/2] |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| env-1 | 10m x 10m | 3.000 | 1.000 |"), std::string::npos) << t;
  EXPECT_EQ(t.find("Comparison A"), std::string::npos) << t;  // none of its baselines ran
}

TEST(BenchReport, ComparisonsMarkDifferencesWhoseIntervalExcludesZero) {
  BenchResults r;
  r.methods = {"gvd", "rrt"};
  BenchMap m;
  m.name = m.env.emplace("env-1");
  m.width_m = m.height_m = 10;
  r.maps.push_back(m);
  // rrt - gvd per start: 5, 6, 7 (6 ± 2.48, above zero); path 1, -1, 0 (0 ± 2.48).
  const double gvd_time[] = {100, 110, 120}, rrt_time[] = {105, 116, 127};
  const double gvd_path[] = {30, 31, 32}, rrt_path[] = {31, 30, 32};
  for (int k = 0; k < 3; ++k)
    for (const char* method : {"gvd", "rrt"}) {
      BenchRun run;
      run.map = "env-1";
      run.method = method;
      run.trial = k;
      run.termination = "finished";
      run.time_s = method == std::string("gvd") ? gvd_time[k] : rrt_time[k];
      run.path_m = method == std::string("gvd") ? gvd_path[k] : rrt_path[k];
      r.runs.push_back(run);
    }
  const std::string t = benchTableMarkdown(r);
  EXPECT_NE(t.find("## Comparison A (the paper's), Table I"), std::string::npos) << t;
  EXPECT_EQ(t.find("## Comparison B"), std::string::npos) << t;
  // gvd 110 ± 4.30265 * 10 / sqrt(3) = 110 ± 24.8, rrt 116 ± 27.3.
  EXPECT_NE(t.find("| 116.0 ± 27.3; Δ +6.0 ± 2.5* | **110.0 ± 24.8** |"), std::string::npos) << t;
  EXPECT_NE(t.find("| **31.0 ± 2.5**; Δ +0.0 ± 2.5 | **31.0 ± 2.5** |"), std::string::npos)
      << t;  // a tie: both bold
}

TEST(BenchReport, TableFollowsThePapersLayoutAndPercentages) {
  const BenchResults r = fakeResults();
  EXPECT_NEAR(*improvementPct(236.48, 195.11), 17.49, 0.01);  // the paper's Env-1 Multi-RRT
  const std::string t = benchTableMarkdown(r);
  EXPECT_NE(t.find("Table I"), std::string::npos);
  EXPECT_NE(t.find("Table II"), std::string::npos);
  EXPECT_LT(t.find("| env-1 |"), t.find("Table II"));
  EXPECT_GT(t.find("| env-a |"), t.find("Table II"));
  // nearest: 210 s mean vs gvd 105 s: 50 %; path 100 vs 60: 40 %; gvd bold, last column.
  EXPECT_NE(t.find("210.00 ± 14.14 (50.00%) | **105.00 ± 7.07** |"), std::string::npos) << t;
  EXPECT_NE(t.find("100.00 ± 0.00 (40.00%)"), std::string::npos) << t;
  EXPECT_EQ(t.find("**210.00"), std::string::npos) << t;  // only the best of a row is bold
  EXPECT_NE(t.find("| nearest | gvd (ours) |"), std::string::npos) << t;
  EXPECT_NE(t.find("| env-1 | 50.00 | 0 | 1.000 | 2.00 | 1.20 |"), std::string::npos) << t;
  EXPECT_NE(t.find("1/2 (1 error)"), std::string::npos) << t;

  const std::string csv = runsCsv(r);
  EXPECT_NE(csv.find(",error,,,,,,,,,,,,\"boom, \"\"quoted\"\"\"\n"), std::string::npos) << csv;
  const nlohmann::json s = benchSummaryJson(r);
  EXPECT_EQ(s["schema"], "gvdx.bench/1");
  EXPECT_EQ(s["errors"], 1);
  EXPECT_EQ(s["runs"].size(), r.runs.size());
  bool found = false;
  for (const auto& c : s["cells"])
    if (c["env"] == "env-1" && c["method"] == "nearest") {
      found = true;
      EXPECT_NEAR(c["gvd_time_improvement_pct"].get<double>(), 50.0, 1e-9);
      EXPECT_NEAR(c["path_over_reference"].get<double>(), 2.0, 1e-9);
    }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace gvdx
