#include "gvdx/bench/run_record.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "gvdx/explore/registry.h"

namespace gvdx {
namespace {

nlohmann::json optionalNumber(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// [[x, y], ...] in metres, to the millimetre.
nlohmann::json points(const std::vector<Point2>& ps) {
  nlohmann::json out = nlohmann::json::array();
  for (Point2 p : ps)
    out.push_back({std::round(p.x * 1000.0) / 1000.0, std::round(p.y * 1000.0) / 1000.0});
  return out;
}

// A team's robots: what each drove, swept and waited (docs/run-result.md).
nlohmann::json teamJson(const std::vector<RobotResult>& robots) {
  nlohmann::json out = nlohmann::json::array();
  for (const RobotResult& r : robots)
    out.push_back({{"start", {r.start.x, r.start.y, r.start.yaw}},
                   {"path_m", r.path_m},
                   {"coverage", r.swept_coverage},
                   {"decisions", r.decisions},
                   {"goals_reached", r.goals_reached},
                   {"goals_failed", r.goals_failed},
                   {"collisions", r.collisions},
                   {"waits", r.waits},
                   {"yields", r.yields}});
  return out;
}

}  // namespace

nlohmann::json runRecordJson(const RunIdentity& id, const RunResult& r) {
  nlohmann::json profile = nlohmann::json::object();
  for (const auto& [stage, samples] : r.profile.stages()) {
    const SampleSummary s = summarize(samples);
    profile[stage] = {{"count", s.count}, {"median", s.median}, {"p95", s.p95}, {"max", s.max}};
  }
  if (!profile.contains("decision"))
    profile["decision"] = {{"count", 0}, {"median", 0.0}, {"p95", 0.0}, {"max", 0.0}};
  nlohmann::json strategies = nlohmann::json::object();
  for (const auto& [name, count] : r.strategies) strategies[name] = count;
  nlohmann::json record = {
      {"schema", kRunSchema},
      {"gvdx_version", id.gvdx_version},
      {"map", id.map},
      {"env", id.env ? nlohmann::json(*id.env) : nlohmann::json(nullptr)},
      {"method", methodOfPreset(id.spec.method)},
      {"preset", id.spec.method},
      {"seed", id.spec.seed},
      {"start", {id.spec.start.x, id.spec.start.y, id.spec.start.yaw}},
      {"deterministic", id.spec.deterministic},
      {"termination", r.termination},
      {"completed", r.termination == "finished"},
      {"time_s", r.time_s},
      {"motion_time_s", r.motion_time_s},
      {"path_m", r.path_m},
      {"coverage", r.coverage},
      {"known_coverage", r.known_coverage},
      {"frontiers_left", points(r.frontiers_left)},
      {"stopped_below_bound", r.stopped_below_bound},
      {"t90_s", optionalNumber(r.t90_s)},
      {"t95_s", optionalNumber(r.t95_s)},
      {"t99_s", optionalNumber(r.t99_s)},
      {"decisions", r.decisions},
      {"goals_failed", r.goals_failed},
      {"goals_reached", r.goals_reached},
      {"collisions", r.collisions},
      {"map_corrections", r.map_corrections},
      {"plans", r.plans},
      {"wall_s", r.wall_s},
      {"speedup", r.wall_s > 0.0 ? r.time_s / r.wall_s : 0.0},
      {"strategies", strategies},
      {"profile_ms", profile},
      {"config", id.config},
  };
  if (!r.robots.empty()) {
    record["robots"] = teamJson(r.robots);
    record["robot_collisions"] = r.robot_collisions;
  }
  return record;
}

std::string curvesCsv(const RunResult& r) {
  std::string out = "t,coverage,entropy_bits,path_m\n";
  char line[160];
  for (const CurveSample& c : r.curves) {
    std::snprintf(line, sizeof line, "%.3f,%.6f,%.1f,%.3f\n", c.t_s, c.coverage, c.entropy_bits,
                  c.path_m);
    out += line;
  }
  return out;
}

}  // namespace gvdx
