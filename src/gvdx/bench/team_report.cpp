#include "gvdx/bench/team_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>

#include "gvdx/viz/chart.h"
#include "gvdx/viz/svg_render.h"

namespace gvdx {
namespace {

struct TeamCell {
  int runs = 0, finished = 0, robot_collisions = 0;
  double time_sum_s = 0.0, t99_sum_s = 0.0, overlap_sum = 0.0;
  int t99_count = 0, overlap_count = 0;
  std::optional<double> meanTime_s() const {
    return finished ? std::optional(time_sum_s / finished) : std::nullopt;
  }
};

// (map, preset) -> team size -> cell.
using TeamCells = std::map<std::pair<std::string, std::string>, std::map<int, TeamCell>>;

TeamCells teamCells(const BenchResults& r) {
  TeamCells cells;
  for (const BenchRun& run : r.runs) {
    const TeamMethod m = parseTeamMethod(run.method);
    TeamCell& c = cells[{run.map, m.preset}][m.robots];
    ++c.runs;
    c.robot_collisions += run.robot_collisions;
    if (run.termination != "finished") continue;
    ++c.finished;
    c.time_sum_s += run.time_s;
    if (run.t99_s) {
      c.t99_sum_s += *run.t99_s;
      ++c.t99_count;
    }
    if (run.overlap) {
      c.overlap_sum += *run.overlap;
      ++c.overlap_count;
    }
  }
  return cells;
}

bool anyTeam(const BenchResults& r) {
  return std::any_of(r.methods.begin(), r.methods.end(),
                     [](const std::string& m) { return parseTeamMethod(m).robots > 1; });
}

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

std::string number(const char* format, double v) {
  if (std::isnan(v)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

double meanOf(double sum, int count) {
  return count ? sum / count : kNone;
}

std::string teamRow(const std::string& map, const std::string& preset, int k, const TeamCell& c,
                    const TeamCell* alone) {
  const double time_s = meanOf(c.time_sum_s, c.finished);
  const double speedup =
      alone && alone->finished ? meanOf(alone->time_sum_s, alone->finished) / time_s : kNone;
  return "| " + map + " | " + preset + " | " + std::to_string(k) + " | " +
         std::to_string(c.finished) + "/" + std::to_string(c.runs) + " | " +
         number("%.1f", time_s) + " | " + number("%.1f", meanOf(c.t99_sum_s, c.t99_count)) + " | " +
         number("%.2f", speedup) + " | " + number("%.2f", speedup / k) + " | " +
         number("%.2f", meanOf(c.overlap_sum, c.overlap_count)) + " | " +
         std::to_string(c.robot_collisions) + " |\n";
}

}  // namespace

std::string teamMarkdown(const BenchResults& r) {
  if (!anyTeam(r)) return {};
  std::string out =
      "## Teams\n\nMeans over the finished runs. Speedup: the mean finish time alone over the "
      "team's; efficiency: speedup / k; overlap: the robots' swept coverage summed, minus the "
      "team's coverage (Explore-Bench).\n\n"
      "| map | method | robots | finished | time (s) | T99 (s) | speedup | efficiency | overlap "
      "| robot collisions |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [key, sizes] : teamCells(r)) {
    const auto alone = sizes.find(1);
    for (const auto& [k, cell] : sizes)
      out +=
          teamRow(key.first, key.second, k, cell, alone == sizes.end() ? nullptr : &alone->second);
  }
  return out + "\n";
}

std::vector<std::string> writeTeamFigure(const BenchResults& r, const std::string& dir) {
  if (!anyTeam(r)) return {};
  // preset -> k -> log speedups over the maps that finished alone and as a team.
  std::map<std::string, std::map<int, std::vector<double>>> logs;
  int k_max = 1;
  for (const auto& [key, sizes] : teamCells(r)) {
    const auto alone = sizes.find(1);
    if (alone == sizes.end() || !alone->second.meanTime_s()) continue;
    for (const auto& [k, cell] : sizes) {
      k_max = std::max(k_max, k);
      if (cell.meanTime_s())
        logs[key.second][k].push_back(std::log(*alone->second.meanTime_s() / *cell.meanTime_s()));
    }
  }
  std::vector<ChartSeries> series{
      {"ideal", {{1.0, 1.0}, {double(k_max), double(k_max)}}, colors::kBlack}};
  for (const auto& [preset, by_k] : logs) {
    ChartSeries s{preset, {}, std::nullopt};
    for (const auto& [k, values] : by_k) {
      double sum = 0.0;
      for (double v : values) sum += v;
      s.points.push_back({double(k), std::exp(sum / double(values.size()))});
    }
    series.push_back(std::move(s));
  }
  ChartOptions o;
  o.title = "Speedup T(1)/T(k), geometric mean over maps";
  o.x_label = "team size [robots]";
  o.y_label = "speedup [T(1)/T(k)]";
  o.x_min = 1.0;
  o.y_min = 0.0;
  writeSvgAndPng(lineChartSvg(series, o), dir + "/speedup");
  return {"speedup.png", "speedup.svg"};
}

}  // namespace gvdx
