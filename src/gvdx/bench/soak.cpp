#include "gvdx/bench/soak.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "gvdx/bench/team_methods.h"
#include "gvdx/common/error.h"
#include "gvdx/explore/registry.h"
#include "gvdx/gvd/gvd.h"
#include "gvdx/io/sensor_profiles.h"
#include "gvdx/sim/team_starts.h"
#include "gvdx/sim/world.h"

namespace gvdx {
namespace {

double gvdLength(const OccupancyGrid& grid) {
  Gvd gvd;
  gvd.build(grid);
  return gvd.graph().totalLength_m();
}

struct PlanSlot {
  std::once_flag once;
  std::shared_ptr<const FloorPlan> plan;
  std::vector<CoverageBound> bounds;  // per sensor profile (coverage_bound.h)
  double gvd_length_m = 0.0;          // computed only for SoakOptions::time_cap_gvd_drives
  std::string error;
  std::atomic<int> remaining{0};  // runs still to use it; the plan is dropped at zero
};

struct Job {
  int index, plan, seed_index, sensor_index, method_index;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::size_t(std::clamp(q, 0.0, 1.0) * double(v.size() - 1) + 0.5);
  return v[k];
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

double soakTimeCap(const SoakOptions& options, double area_m2, double gvd_length_m,
                   double max_speed_mps) {
  return options.time_cap_base_s +
         std::max(options.time_cap_per_m2_s * area_m2,
                  options.time_cap_gvd_drives * gvd_length_m / max_speed_mps);
}

double soakStuckTime(const SoakOptions& options, double stuck_time_s, double width_m,
                     double height_m, double longest_transit_m, double max_speed_mps) {
  const double transit_m = std::max(width_m + height_m, longest_transit_m);
  return stuckLimitS(stuck_time_s, options.stuck_transits, transit_m, max_speed_mps);
}

namespace {

// Runs r (method, seed and sensor set) on plan under sensor_config with the soak's time cap and
// stuck rule; an exception is a crash.
void runOnPlan(SoakRun& r, const FloorPlan& plan, const RunConfig& sensor_config,
               const CoverageBound& bound, double gvd_length_m, const SoakOptions& options) {
  const FloorPlanOptions& fo = plan.options;
  r.style = floorPlanStyleName(fo.style);
  r.width_m = fo.width_m;
  r.height_m = fo.height_m;
  r.bound = bound.bound;
  r.allows99 = bound.allows(0.99);
  RunConfig config = sensor_config;
  if (options.time_cap_base_s > 0)
    config.sim.max_time_s =
        soakTimeCap(options, fo.width_m * fo.height_m, gvd_length_m, config.robot.max_linear_mps);
  config.sim.stuck_time_s = soakStuckTime(options, config.sim.stuck_time_s, fo.width_m, fo.height_m,
                                          bound.longest_transit_m, config.robot.max_linear_mps);
  config.sim.stuck_transits = 0.0;  // the limit above is the whole rule
  r.time_cap_s = config.sim.max_time_s;
  r.stuck_time_s = config.sim.stuck_time_s;
  try {
    const TeamMethod method = parseTeamMethod(r.method);
    config.sim.robots = method.robots;
    RunSpec spec{method.preset, plan.start, r.seed, true, {}};
    spec.teammate_starts = teammateStarts(World(plan.grid), plan.start, method.robots,
                                          config.sim.team_starts, config.robot, r.seed);
    Simulation sim(plan.grid, config, spec);
    RunResult res = sim.run();
    judgeAgainstBound(res, bound);
    r.termination = res.termination;
    r.below_bound = res.stopped_below_bound;
    r.coverage = res.coverage;
    r.known_coverage = res.known_coverage;
    r.collisions = res.collisions + res.robot_collisions;
    r.goals_failed = res.goals_failed;
    r.decisions = res.decisions;
    r.time_s = res.time_s;
    r.wall_s = res.wall_s;
    auto it = res.profile.stages().find("decision");
    if (it != res.profile.stages().end()) {
      const SampleSummary s = summarize(it->second);
      r.max_decision_ms = s.max;
      r.p95_decision_ms = s.p95;
    }
  } catch (const std::exception& e) {
    r.termination = "crash";
    r.error = e.what();
  } catch (...) {
    r.termination = "crash";
    r.error = "unknown exception";
  }
}

}  // namespace

namespace {

// This shard's runs in plan order: plan, seed, sensor profile, method.
std::vector<Job> soakJobs(const SoakOptions& options, std::size_t methods) {
  std::vector<Job> jobs;
  int index = 0;
  for (int p = 0; p < options.maps; ++p)
    for (int s = 0; s < options.seeds; ++s)
      for (int n = 0; n < int(options.sensors.size()); ++n)
        for (int m = 0; m < int(methods); ++m, ++index)
          if (options.shard.owns(std::size_t(index))) jobs.push_back({index, p, s, n, m});
  return jobs;
}

// Plan p, its coverage bound per sensor profile and (when the time cap needs it) its GVD's
// length, made once by whichever run needs it first; a failure is the slot's error.
void preparePlan(PlanSlot& slot, int p, const SoakOptions& options,
                 const std::vector<RunConfig>& configs) {
  std::call_once(slot.once, [&] {
    try {
      const std::uint64_t plan_seed = options.seed + std::uint64_t(p);
      std::mt19937_64 rng(plan_seed);
      const FloorPlanOptions fo =
          randomFloorPlanOptions(rng, options.min_side_m, options.max_side_m);
      auto plan = std::make_shared<FloorPlan>(generateFloorPlan(fo, plan_seed));
      for (const RunConfig& c : configs)
        slot.bounds.push_back(coverageBoundFor(plan->grid, plan->start.position(), c));
      if (options.time_cap_gvd_drives > 0) slot.gvd_length_m = gvdLength(plan->grid);
      slot.plan = std::move(plan);
    } catch (const std::exception& e) {
      slot.error = e.what();
    }
  });
}

// One run of the plan: its identity from job, then the run on the slot's plan.
void runJob(SoakRun& r, const Job& job, PlanSlot& slot, const std::vector<std::string>& methods,
            const std::vector<RunConfig>& configs, const SoakOptions& options) {
  r.index = job.index;
  r.method = methods[std::size_t(job.method_index)];
  r.plan = job.plan;
  r.sensor = options.sensors[std::size_t(job.sensor_index)];
  const RunConfig& sensor_config = configs[std::size_t(job.sensor_index)];
  r.noisy = noisySensor(sensor_config);
  r.seed =
      options.seed * 1000003u + std::uint64_t(job.plan) * 1009u + std::uint64_t(job.seed_index);
  std::shared_ptr<const FloorPlan> plan = slot.plan;
  if (plan) {
    runOnPlan(r, *plan, sensor_config, slot.bounds[std::size_t(job.sensor_index)],
              slot.gvd_length_m, options);
  } else {
    r.termination = "crash";
    r.error = "floor plan: " + slot.error;
  }
}

}  // namespace

SoakReport runSoak(const SoakOptions& options, const RunConfig& base,
                   const std::function<void(int, int)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  SoakReport report;
  report.options = options;
  std::vector<std::string> methods = options.methods.empty() ? explorerNames() : options.methods;
  for (const auto& m : methods)  // names
    makeExplorer(parseTeamMethod(m).preset, base.explorer, base.footprint(), 1);
  if (options.maps < 0 || options.seeds < 1 || options.sensors.empty())
    throw InputError("soak: need maps >= 0, seeds >= 1 and at least one sensor profile");
  std::vector<RunConfig> configs;  // per sensor profile
  for (const std::string& name : options.sensors) {
    configs.push_back(base);
    applySensorProfile(configs.back(), name);
  }
  const std::vector<Job> jobs = soakJobs(options, methods.size());
  report.planned_runs = int(jobs.size());
  std::vector<std::unique_ptr<PlanSlot>> slots;
  for (int p = 0; p < options.maps; ++p) slots.push_back(std::make_unique<PlanSlot>());
  for (const Job& job : jobs) ++slots[std::size_t(job.plan)]->remaining;

  std::vector<SoakRun> results(jobs.size());
  std::vector<std::uint8_t> ran(jobs.size(), 0);
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::atomic<bool> budget_hit{false};
  std::mutex progress_mutex;
  auto worker = [&] {
    for (std::size_t j = next.fetch_add(1); j < jobs.size(); j = next.fetch_add(1)) {
      if (options.budget_s > 0 && elapsed() > options.budget_s) {
        budget_hit = true;
        return;
      }
      PlanSlot& slot = *slots[std::size_t(jobs[j].plan)];
      preparePlan(slot, jobs[j].plan, options, configs);
      runJob(results[j], jobs[j], slot, methods, configs, options);
      ran[j] = 1;
      if (--slot.remaining == 0) slot.plan.reset();
      const int d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(d, int(jobs.size()));
      }
    }
  };
  const int threads = std::max(1, std::min(options.jobs, int(jobs.size())));
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (std::size_t j = 0; j < jobs.size(); ++j)
    if (ran[j]) report.runs.push_back(std::move(results[j]));
  report.budget_hit = budget_hit;
  report.wall_s = elapsed();
  return report;
}

namespace {

struct MethodSummary {
  int runs = 0, finished = 0, early_stop = 0, timeout = 0, stuck = 0, crash = 0, collisions = 0,
      collision_runs = 0, allows = 0, allows_reached = 0, below_bound = 0, max_goals_failed = 0;
  std::vector<double> coverage, ratio, p95_ms;
  double max_ms = 0;
};

// Per method, then per sensor profile.
std::map<std::string, std::map<std::string, MethodSummary>> summarise(const SoakReport& report) {
  std::map<std::string, std::map<std::string, MethodSummary>> out;
  for (const SoakRun& r : report.runs) {
    MethodSummary& m = out[r.method][r.sensor];
    ++m.runs;
    m.finished += r.termination == "finished";
    m.early_stop += r.termination == "early_stop";
    m.timeout += r.termination == "timeout";
    m.stuck += r.termination == "stuck";
    m.crash += r.termination == "crash";
    m.collisions += r.collisions;
    m.collision_runs += r.collisions > 0;
    if (r.termination == "crash") continue;
    m.coverage.push_back(r.known_coverage);
    if (r.bound > 0) m.ratio.push_back(r.completeness() / r.bound);
    if (r.allows99) {
      ++m.allows;
      m.allows_reached += r.completeness() >= 0.99;
    }
    m.below_bound += r.below_bound;
    m.max_goals_failed = std::max(m.max_goals_failed, r.goals_failed);
    m.p95_ms.push_back(r.p95_decision_ms);
    m.max_ms = std::max(m.max_ms, r.max_decision_ms);
  }
  return out;
}

}  // namespace

std::string soakSummaryMarkdown(const SoakReport& report) {
  std::string s =
      "| method | sensor | runs | finished | early stop | timeout | stuck | crash | collisions | "
      "known coverage min / p5 / median | completeness / bound p5 | map allows 0.99: runs, "
      "reached | early stops below the bound | max goals failed | decision p95 (median run) / max "
      "ms |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, by_sensor] : summarise(report))
    for (const auto& [sensor, m] : by_sensor) {
      const double cmin =
          m.coverage.empty() ? 0.0 : *std::min_element(m.coverage.begin(), m.coverage.end());
      s += "| " + name + " | " + sensor + " | " + std::to_string(m.runs) + " | " +
           std::to_string(m.finished) + " | " + std::to_string(m.early_stop) + " | " +
           std::to_string(m.timeout) + " | " + std::to_string(m.stuck) + " | " +
           std::to_string(m.crash) + " | " + std::to_string(m.collisions) + " | " +
           fmt("%.3f", cmin) + " / " + fmt("%.3f", quantile(m.coverage, 0.05)) + " / " +
           fmt("%.3f", quantile(m.coverage, 0.5)) + " | " + fmt("%.3f", quantile(m.ratio, 0.05)) +
           " | " + std::to_string(m.allows) + ", " + std::to_string(m.allows_reached) + " | " +
           std::to_string(m.below_bound) + " | " + std::to_string(m.max_goals_failed) + " | " +
           fmt("%.1f", quantile(m.p95_ms, 0.5)) + " / " + fmt("%.1f", m.max_ms) + " |\n";
    }
  return s;
}

namespace {

// One run of soak.json's "runs".
nlohmann::json soakRunJson(const SoakRun& r) {
  return {{"run", r.index},
          {"method", r.method},
          {"plan", r.plan},
          {"style", r.style},
          {"width_m", r.width_m},
          {"height_m", r.height_m},
          {"seed", r.seed},
          {"sensor", r.sensor},
          {"noisy", r.noisy},
          {"termination", r.termination},
          {"below_bound", r.below_bound},
          {"error", r.error},
          {"coverage", r.coverage},
          {"known_coverage", r.known_coverage},
          {"bound", r.bound},
          {"allows99", r.allows99},
          {"collisions", r.collisions},
          {"goals_failed", r.goals_failed},
          {"decisions", r.decisions},
          {"time_s", r.time_s},
          {"time_cap_s", r.time_cap_s},
          {"stuck_time_s", r.stuck_time_s},
          {"wall_s", r.wall_s},
          {"p95_decision_ms", r.p95_decision_ms},
          {"max_decision_ms", r.max_decision_ms}};
}

}  // namespace

nlohmann::json soakJson(const SoakReport& report) {
  const SoakOptions& o = report.options;
  nlohmann::json j;
  j["options"] = {{"maps", o.maps},
                  {"seeds", o.seeds},
                  {"sensors", o.sensors},
                  {"methods", o.methods},
                  {"min_side_m", o.min_side_m},
                  {"max_side_m", o.max_side_m},
                  {"seed", o.seed},
                  {"jobs", o.jobs},
                  {"time_cap_base_s", o.time_cap_base_s},
                  {"time_cap_per_m2_s", o.time_cap_per_m2_s},
                  {"time_cap_gvd_drives", o.time_cap_gvd_drives},
                  {"stuck_transits", o.stuck_transits},
                  {"budget_s", o.budget_s},
                  {"rerun_arguments", o.rerun_arguments}};
  if (o.shard.on()) j["options"]["shard"] = o.shard.text();
  j["planned_runs"] = report.planned_runs;
  j["budget_hit"] = report.budget_hit;
  j["wall_s"] = report.wall_s;
  nlohmann::json summary = nlohmann::json::object();
  for (const auto& [name, by_sensor] : summarise(report))
    for (const auto& [sensor, m] : by_sensor)
      summary[name][sensor] = {{"runs", m.runs},
                               {"finished", m.finished},
                               {"early_stop", m.early_stop},
                               {"timeout", m.timeout},
                               {"stuck", m.stuck},
                               {"crash", m.crash},
                               {"collisions", m.collisions},
                               {"collision_runs", m.collision_runs},
                               {"known_coverage_p5", quantile(m.coverage, 0.05)},
                               {"known_coverage_median", quantile(m.coverage, 0.5)},
                               {"allows99_runs", m.allows},
                               {"allows99_reached", m.allows_reached},
                               {"below_bound", m.below_bound},
                               {"max_goals_failed", m.max_goals_failed},
                               {"max_decision_ms", m.max_ms}};
  j["summary"] = summary;
  nlohmann::json runs = nlohmann::json::array();
  for (const SoakRun& r : report.runs) runs.push_back(soakRunJson(r));
  j["runs"] = runs;
  return j;
}

namespace {

SoakOptions soakOptionsFromJson(const nlohmann::json& o) {
  SoakOptions opt;
  opt.maps = o.at("maps").get<int>();
  opt.seeds = o.at("seeds").get<int>();
  opt.sensors = o.at("sensors").get<std::vector<std::string>>();
  opt.methods = o.at("methods").get<std::vector<std::string>>();
  opt.min_side_m = o.at("min_side_m").get<double>();
  opt.max_side_m = o.at("max_side_m").get<double>();
  opt.seed = o.at("seed").get<std::uint64_t>();
  opt.jobs = o.at("jobs").get<int>();
  opt.time_cap_base_s = o.at("time_cap_base_s").get<double>();
  opt.time_cap_per_m2_s = o.at("time_cap_per_m2_s").get<double>();
  opt.time_cap_gvd_drives = o.at("time_cap_gvd_drives").get<double>();
  opt.stuck_transits = o.at("stuck_transits").get<double>();
  opt.budget_s = o.at("budget_s").get<double>();
  opt.rerun_arguments = o.value("rerun_arguments", std::string());
  return opt;
}

SoakRun soakRunFromJson(const nlohmann::json& j) {
  SoakRun r;
  r.index = j.at("run").get<int>();
  j.at("method").get_to(r.method);
  r.plan = j.at("plan").get<int>();
  j.at("style").get_to(r.style);
  r.width_m = j.at("width_m").get<double>();
  r.height_m = j.at("height_m").get<double>();
  r.seed = j.at("seed").get<std::uint64_t>();
  j.at("sensor").get_to(r.sensor);
  r.noisy = j.at("noisy").get<bool>();
  j.at("termination").get_to(r.termination);
  r.below_bound = j.at("below_bound").get<bool>();
  j.at("error").get_to(r.error);
  r.coverage = j.at("coverage").get<double>();
  r.known_coverage = j.at("known_coverage").get<double>();
  r.bound = j.at("bound").get<double>();
  r.allows99 = j.at("allows99").get<bool>();
  r.collisions = j.at("collisions").get<int>();
  r.goals_failed = j.at("goals_failed").get<int>();
  r.decisions = j.at("decisions").get<int>();
  r.time_s = j.at("time_s").get<double>();
  r.time_cap_s = j.at("time_cap_s").get<double>();
  r.stuck_time_s = j.at("stuck_time_s").get<double>();
  r.wall_s = j.at("wall_s").get<double>();
  r.p95_decision_ms = j.at("p95_decision_ms").get<double>();
  r.max_decision_ms = j.at("max_decision_ms").get<double>();
  return r;
}

}  // namespace

SoakReport soakReportFromJson(const nlohmann::json& j) {
  SoakReport report;
  report.options = soakOptionsFromJson(j.at("options"));
  if (j["options"].contains("shard"))
    report.options.shard = parseShard(j["options"]["shard"].get<std::string>());
  report.planned_runs = j.at("planned_runs").get<int>();
  report.budget_hit = j.at("budget_hit").get<bool>();
  report.wall_s = j.at("wall_s").get<double>();
  for (const nlohmann::json& r : j.at("runs")) report.runs.push_back(soakRunFromJson(r));
  return report;
}

}  // namespace gvdx
