#include "gvdx/bench/bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

#include "gvdx/bench/bench_db.h"
#include "gvdx/bench/bench_html.h"
#include "gvdx/bench/run_record.h"
#include "gvdx/bench/statistics.h"
#include "gvdx/bench/team_report.h"
#include "gvdx/common/error.h"
#include "gvdx/io/text_file.h"
#include "gvdx/ompl/informed_rrt.h"
#include "gvdx/viz/chart.h"
#include "gvdx/viz/image.h"
#include "gvdx/viz/svg.h"
#include "gvdx/viz/svg_render.h"

namespace gvdx {
namespace fs = std::filesystem;

namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string csvQuote(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out + "\"";
}

std::string optionalCell(const std::optional<double>& v) {
  return v ? fmt("%.3f", *v) : std::string();
}

nlohmann::json optionalJson(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// The paper lists the baselines first and its own method last.
std::vector<std::string> tableMethodOrder(const std::vector<std::string>& methods) {
  std::vector<std::string> out;
  for (const auto& m : methods)
    if (m != "gvd") out.push_back(m);
  if (std::find(methods.begin(), methods.end(), "gvd") != methods.end()) out.push_back("gvd");
  return out;
}

bool isRealWorld(const BenchMap& m) {
  return m.env && (*m.env == "env-a" || *m.env == "env-b");
}

std::string sizeText(const BenchMap& m) {
  auto one = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::round(v * 10.0) / 10.0);
    return std::string(buf);
  };
  std::string text = one(m.width_m) + "m x " + one(m.height_m) + "m";
  // A map list's own configuration names the robot the map was made for: state its size.
  if (!m.config_file.empty()) text += fmt(", robot r %.3g m", m.config.robot.radius_m);
  return text;
}

const char* methodTitle(const std::string& m) {
  if (m == "gvd") return "gvd (ours)";
  if (m == "rrt") return "rrt (Multi-RRT)";
  return m.c_str();
}

std::string pctText(const std::optional<double>& p) {
  return p ? fmt("%.2f%%", *p) : std::string("-");
}

// A markdown table: rows of maps, one column a method; cell(map, method) gives the text.
template <class Cell>
std::string methodTable(const BenchResults& r, const std::vector<const BenchMap*>& maps,
                        const std::vector<std::string>& methods, Cell cell) {
  std::string out = "| Map | Size |";
  for (const auto& m : methods) out += std::string(" ") + methodTitle(m) + " |";
  out += "\n|---|---|";
  for (std::size_t i = 0; i < methods.size(); ++i) out += "---|";
  out += "\n";
  for (const BenchMap* map : maps) {
    out += "| " + map->name + " | " + sizeText(*map) + " |";
    for (const auto& m : methods) {
      out += ' ';  // appends, not " " + string: g++ 12 -Wrestrict false positive
      out += cell(*map, m);
      out += " |";
    }
    out += "\n";
  }
  (void)r;
  return out;
}

struct TableSet {
  std::string title;
  std::vector<const BenchMap*> maps;
};

std::vector<TableSet> tableSets(const BenchResults& r) {
  TableSet sim{"Table I: simulated environments", {}}, real{"Table II: real-world stand-ins", {}};
  for (const BenchMap& m : r.maps) (isRealWorld(m) ? real : sim).maps.push_back(&m);
  if (!r.options.maps_dir.empty()) sim.title = "Maps of " + r.options.maps_dir;
  std::vector<TableSet> out;
  if (!sim.maps.empty()) out.push_back(sim);
  if (!real.maps.empty()) out.push_back(real);
  return out;
}

// Path cost over the full-knowledge reference tour, per map and method.
template <class Get>
std::string referenceTourTable(const std::vector<const BenchMap*>& maps,
                               const std::vector<std::string>& methods, Get&& get) {
  std::string out;
  out += "| Map | Reference tour (m) | Viewpoints | Covers |";
  for (const auto& m : methods) out += std::string(" ") + methodTitle(m) + " |";
  out += "\n|---|---|---|---|";
  for (std::size_t i = 0; i < methods.size(); ++i) out += "---|";
  out += "\n";
  for (const BenchMap* map : maps) {
    if (map->reference) {
      out += "| " + map->name + " | " + fmt("%.2f", map->reference->length_m) + " | " +
             std::to_string(map->reference->viewpoints.size()) + " | " +
             fmt("%.3f", map->reference->covered) + " |";
    } else {
      out += "| " + map->name + " | - | - | - |";
    }
    for (const auto& m : methods) {
      const BenchCellStats& s = get(*map, m);
      out += ' ';
      out += map->reference && s.finished > 0 && map->reference->length_m > 0
                 ? fmt("%.2f", s.path_mean / map->reference->length_m)
                 : std::string("-");
      out += " |";
    }
    out += "\n";
  }
  return out;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// cellStats of every (map, method) of a report, computed once.
class CellStatsTable {
 public:
  CellStatsTable(const BenchResults& r, const std::vector<std::string>& methods) {
    for (const BenchMap& m : r.maps)
      for (const auto& method : methods) stats_[{m.name, method}] = cellStats(r, m.name, method);
  }
  const BenchCellStats& operator()(const BenchMap& map, const std::string& method) const {
    return stats_.at({map.name, method});
  }

 private:
  std::map<std::pair<std::string, std::string>, BenchCellStats> stats_;
};

// The row's best is its lowest value, whichever method has it.
std::string boldIfBest(const std::string& text, double value, double best) {
  return value == best ? "**" + text + "**" : text;
}

// Time or path cost over every method: mean ± std over the finished runs, with the paper's
// improvement of gvd in parentheses.
std::string costTable(const BenchResults& r, const TableSet& set,
                      const std::vector<std::string>& methods, const CellStatsTable& stats,
                      bool time) {
  const bool have_gvd = contains(methods, "gvd");
  auto mean = [&](const BenchMap& map, const std::string& method) {
    const BenchCellStats& s = stats(map, method);
    return s.finished == 0 ? std::numeric_limits<double>::infinity()
           : time          ? s.time_mean
                           : s.path_mean;
  };
  return methodTable(r, set.maps, methods, [&](const BenchMap& map, const std::string& method) {
    const BenchCellStats& s = stats(map, method);
    if (s.finished == 0) return std::string("-");
    double best = std::numeric_limits<double>::infinity();
    for (const auto& m : methods) best = std::min(best, mean(map, m));
    const double v = mean(map, method);
    std::string text =
        boldIfBest(fmt("%.2f", v) + " ± " + fmt("%.2f", time ? s.time_std : s.path_std), v, best);
    if (method == "gvd" || !have_gvd || stats(map, "gvd").finished == 0) return text;
    return text + " (" + pctText(improvementPct(v, mean(map, "gvd"))) + ")";
  });
}

// "T90 / T95 / T99" means over the finished runs that reached them, [reached/finished] when
// not all did.
std::string reachedTimesText(const BenchCellStats& s) {
  if (s.finished == 0) return "-";
  auto one = [&](const std::optional<double>& v, int n) {
    std::string t = v ? fmt("%.1f", *v) : std::string("-");
    if (n != s.finished) t += " [" + std::to_string(n) + "/" + std::to_string(s.finished) + "]";
    return t;
  };
  return one(s.t90_mean, s.t90_reached) + " / " + one(s.t95_mean, s.t95_reached) + " / " +
         one(s.t99_mean, s.t99_reached);
}

// The runs that did not finish, of all, with how many of each kind.
std::string failuresText(const BenchCellStats& s) {
  std::string kinds;
  auto add = [&](int n, const char* one, const char* many) {
    if (n == 0) return;
    kinds += (kinds.empty() ? "" : ", ") + std::to_string(n) + " " + (n == 1 ? one : many);
  };
  add(s.early_stops, "early stop", "early stops");
  add(s.timeouts, "timeout", "timeouts");
  add(s.stuck, "stuck", "stuck");
  add(s.errors, "error", "errors");
  const std::string t = std::to_string(s.failures()) + "/" + std::to_string(s.runs);
  return kinds.empty() ? t : t + " (" + kinds + ")";
}

std::string tablesMarkdown(const BenchResults& r, const char* heading) {
  const std::vector<std::string> methods = tableMethodOrder(r.methods);
  const bool have_gvd = contains(methods, "gvd");
  const CellStatsTable stats(r, methods);
  auto table = [&](const TableSet& set, auto cell) {
    return methodTable(r, set.maps, methods, [&](const BenchMap& map, const std::string& m) {
      return cell(stats(map, m));
    });
  };
  std::string out;
  for (const TableSet& set : tableSets(r)) {
    out += std::string(heading) + " " + set.title + "\n\n";
    out +=
        "Time cost (s): mean ± std over the finished runs (early stops, timeouts, stuck runs and "
        "errors are counted in Failures below); the row's lowest mean is bold";
    if (have_gvd) out += "; in parentheses the paper's improvement of gvd, (method - gvd) / method";
    out += ".\n\n" + costTable(r, set, methods, stats, true) + "\n";
    out += "Path cost (m): mean ± std over the finished runs";
    if (have_gvd) out += " (improvement of gvd)";
    out += ".\n\n" + costTable(r, set, methods, stats, false) + "\n";
    out +=
        "Path cost / full-knowledge reference tour (docs/bench.md): the reference is a lower "
        "bound no explorer should expect to beat.\n\n";
    out += referenceTourTable(set.maps, methods, stats);
    out +=
        "\nMean final coverage / known coverage of the finished runs (the share of the free "
        "cells mapped free / known at all: range noise maps some free cells in front of walls as "
        "occupied).\n\n";
    out += table(set, [](const BenchCellStats& s) {
      return s.finished ? fmt("%.3f", s.coverage_mean) + " / " + fmt("%.3f", s.known_coverage_mean)
                        : std::string("-");
    });
    out +=
        "\nT90 / T95 / T99 (s): mean over the finished runs that reached 90 / 95 / 99 % coverage "
        "(how many in brackets when not all).\n\n";
    out += table(set, reachedTimesText);
    out +=
        "\nFailures: runs that did not finish, of all runs (early stop: the explorer said "
        "finished with reachable frontiers left or below the map's coverage bound; timeout; "
        "stuck; error).\n\n";
    out += table(set, failuresText) + "\n";
  }
  return out;
}

// ---------- comparisons A and B (docs/bench.md) ----------

// A comparison's methods, gvd (which every difference is taken to) last.
struct Comparison {
  const char* title;
  const char* what;
  std::vector<std::string> methods;
};

std::vector<Comparison> comparisons() {
  return {{"Comparison A (the paper's)",
           "The paper's method (`gvd-paper`) and `gvd` against the RRT-frontier baselines the "
           "paper ran (rrt_exploration's detectors and filter with its own, the nearest and the "
           "greedy assignment; docs/baselines.md)",
           {"rrt", "rrt-nearest", "rrt-greedy", "gvd-paper", "gvd"}},
          {"Comparison B (the stronger)",
           "`gvd` against the classic wavefront-frontier baselines, which the paper did not run "
           "(docs/baselines.md)",
           {"nearest", "greedy", "mexplore", "mexplore-original", "gvd"}}};
}

// The comparison's methods that were run; none when gvd or every other method was not.
std::vector<std::string> comparedMethods(const Comparison& c, const std::vector<std::string>& run) {
  std::vector<std::string> out;
  for (const auto& m : c.methods)
    if (contains(run, m)) out.push_back(m);
  if (out.size() < 2 || out.back() != "gvd") return {};
  return out;
}

// The finished runs' time or path by trial: trial k is the same start for every method.
TrialValues finishedByTrial(const BenchResults& r, const std::string& map,
                            const std::string& method, bool time) {
  TrialValues out;
  for (const BenchRun& run : r.runs)
    if (run.map == map && run.method == method && run.ok() && run.termination == "finished")
      out[run.trial] = time ? run.time_s : run.path_m;
  return out;
}

MeanInterval finishedMean(const TrialValues& v) {
  std::vector<double> values;
  for (const auto& [trial, value] : v) values.push_back(value);
  return meanInterval95(values);
}

// "Δ +12.3 ± 4.5*": method - gvd over the trials both finished, * when the interval excludes
// zero; empty when they finished no trial in common.
std::string differenceText(const TrialValues& method, const TrialValues& gvd) {
  const MeanInterval d = pairedDifference95(method, gvd);
  if (d.n == 0) return "";
  std::string t = "Δ " + fmt("%+.1f", d.mean);
  if (d.half_width_95) t += " ± " + fmt("%.1f", *d.half_width_95);
  return d.excludesZero() ? t + "*" : t;
}

// Time or path of a comparison: mean ± 95 % interval, [finished/runs] when not all finished,
// the row's lowest mean bold, then the paired difference to gvd.
std::string comparisonCostTable(const BenchResults& r, const TableSet& set,
                                const std::vector<std::string>& methods,
                                const CellStatsTable& stats, bool time) {
  return methodTable(r, set.maps, methods, [&](const BenchMap& map, const std::string& method) {
    const TrialValues v = finishedByTrial(r, map.name, method, time);
    if (v.empty()) return std::string("-");
    double best = std::numeric_limits<double>::infinity();
    for (const auto& m : methods)
      if (const TrialValues o = finishedByTrial(r, map.name, m, time); !o.empty())
        best = std::min(best, finishedMean(o).mean);
    const MeanInterval m = finishedMean(v);
    std::string text = fmt("%.1f", m.mean);
    if (m.half_width_95) text += " ± " + fmt("%.1f", *m.half_width_95);
    text = boldIfBest(text, m.mean, best);
    if (const BenchCellStats& s = stats(map, method); s.finished != s.runs)
      text += " [" + std::to_string(s.finished) + "/" + std::to_string(s.runs) + "]";
    if (method == "gvd") return text;
    const std::string d = differenceText(v, finishedByTrial(r, map.name, "gvd", time));
    return d.empty() ? text : text + "; " + d;
  });
}

// The median over a cell's runs of each run's median compute time per decision (wall clock).
std::string decisionTimeText(const BenchResults& r, const BenchMap& map,
                             const std::string& method) {
  std::vector<double> medians;
  for (const BenchRun& run : r.runs)
    if (run.map == map.name && run.method == method && run.ok() && run.decision_median_ms)
      medians.push_back(*run.decision_median_ms);
  const std::optional<double> m = median(medians);
  return m ? fmt("%.3f", *m) : std::string("-");
}

std::string comparisonTables(const BenchResults& r, const TableSet& set,
                             const std::vector<std::string>& methods) {
  const CellStatsTable stats(r, methods);
  std::string out =
      "Time cost (s): mean ± 95 % confidence interval over the finished runs (Student t, n - 1 "
      "degrees of freedom; [finished/runs] when not all finished, the rest are in Failures "
      "above); the row's lowest mean is bold. Δ: the paired difference to gvd, method - gvd, "
      "mean ± 95 % interval over the starts both finished (trial k is the same start for every "
      "method); * where the interval excludes zero.\n\n";
  out += comparisonCostTable(r, set, methods, stats, true);
  out +=
      "\nT90 / T95 / T99 (s): mean over the finished runs that reached 90 / 95 / 99 % coverage "
      "(how many in brackets when not all).\n\n";
  out += methodTable(r, set.maps, methods, [&](const BenchMap& map, const std::string& m) {
    return reachedTimesText(stats(map, m));
  });
  out += "\nPath cost (m): as the time cost.\n\n";
  out += comparisonCostTable(r, set, methods, stats, false);
  out +=
      "\nCompute time per decision (ms, wall clock): the median over the runs of each run's "
      "median decision time, the explorer's decision step that the simulation charges to the "
      "robot's time (docs/simulator.md); work done on every scan outside decisions, such as "
      "rrt's tree growth or gvd's diagram update, is not in it.\n\n";
  out += methodTable(r, set.maps, methods, [&](const BenchMap& map, const std::string& m) {
    return decisionTimeText(r, map, m);
  });
  return out + "\n";
}

// Comparisons A and B, each for the maps of Tables I and II; a comparison is left out when gvd
// or all of its other methods were not run.
std::string comparisonsMarkdown(const BenchResults& r, const char* heading) {
  std::string out;
  for (const Comparison& c : comparisons()) {
    const std::vector<std::string> methods = comparedMethods(c, r.methods);
    if (methods.empty()) continue;
    for (const TableSet& set : tableSets(r)) {
      out += std::string(heading) + " " + c.title + ", " + set.title + "\n\n";
      out += std::string(c.what) + ".\n\n" + comparisonTables(r, set, methods);
    }
  }
  return out;
}

std::string headerMarkdown(const nlohmann::json& h) {
  std::string out;
  for (const char* key :
       {"gvdx_version", "git_revision", "compiler", "host", "date_utc", "load_average", "command",
        "seed", "trials", "jobs", "deterministic", "config_hash", "wall_s", "cpu_s", "peak_rss_mb"})
    if (h.contains(key)) {
      const std::string v = h[key].is_number_float() ? fmt("%.1f", h[key].get<double>())
                            : h[key].is_string()     ? h[key].get<std::string>()
                                                     : h[key].dump();
      out += "- " + std::string(key) + ": `" + v + "`\n";
    }
  if (h.contains("seed_rule")) out += "- seeds: " + h["seed_rule"].get<std::string>() + "\n";
  return out;
}

// ---------- figures ----------

const BenchRun* firstOkRun(const BenchResults& r, const std::string& map,
                           const std::string& method) {
  for (const BenchRun& run : r.runs)
    if (run.map == map && run.method == method && run.ok() && !run.trajectory.empty()) return &run;
  return nullptr;
}

Rgb methodColor(const BenchResults& r, const std::string& method) {
  const auto it = std::find(r.methods.begin(), r.methods.end(), method);
  return colors::palette(std::size_t(it - r.methods.begin()));
}

// Occupied and unknown ground-truth cells as rectangles (runs of a row merged with identical
// runs of the rows below), so that an SVG map stays small.
struct CellRect {
  int x0, x1, y0, y1;  ///< image rows (top = 0), half-open
  bool occupied;
};

std::vector<CellRect> mapRects(const OccupancyGrid& grid) {
  std::vector<CellRect> done;
  std::map<std::tuple<int, int, bool>, CellRect> open;
  const int w = grid.width(), h = grid.height();
  for (int row = 0; row < h; ++row) {
    const int y = h - 1 - row;  // image row 0 is the grid's top row
    std::map<std::tuple<int, int, bool>, CellRect> next;
    int x = 0;
    while (x < w) {
      const std::int8_t v = grid.at({x, y});
      const bool free = v >= 0 && grid.isFree({x, y});
      if (free) {
        ++x;
        continue;
      }
      const bool occ = v >= 0;
      int e = x + 1;
      while (e < w) {
        const std::int8_t u = grid.at({e, y});
        if ((u >= 0 && grid.isFree({e, y})) || (u >= 0) != occ) break;
        ++e;
      }
      const auto key = std::make_tuple(x, e, occ);
      auto it = open.find(key);
      if (it != open.end()) {
        CellRect rc = it->second;
        rc.y1 = row + 1;
        next[key] = rc;
        open.erase(it);
      } else {
        next[key] = {x, e, row, row + 1, occ};
      }
      x = e;
    }
    for (auto& [k, rc] : open) done.push_back(rc);
    open = std::move(next);
  }
  for (auto& [k, rc] : open) done.push_back(rc);
  return done;
}

// The start pose: a dot and a heading line (pixel y grows downwards, so its y flips).
void drawStartPose(SvgDocument& svg, Point2 at, double yaw) {
  SvgStyle dot;
  dot.stroke = "none";
  dot.fill = "black";
  svg.circle(at, 4.0, dot);
  SvgStyle heading;
  heading.stroke_width = 2.0;
  svg.line(at, {at.x + 10.0 * std::cos(yaw), at.y - 10.0 * std::sin(yaw)}, heading);
}

struct Panel {
  std::string title;
  std::vector<Point2> path;  ///< world metres
  std::vector<Point2> markers;
  Rgb color;
  std::optional<Pose2> start;
};

// One panel per run: the map as rectangles, the path, goal markers, the start pose. Drawn once,
// as SVG; the PNG is its rendering.
void writeTrajectoryFigure(const BenchMap& map, const std::vector<Panel>& panels,
                           const std::string& stem) {
  const OccupancyGrid& grid = map.choice.grid;
  const int longest = std::max(grid.width(), grid.height());
  const int scale = std::clamp(320 / std::max(longest, 1), 1, 6);
  const int pw = grid.width() * scale, ph = grid.height() * scale;
  const int gap = 12, title_h = 18;
  const int w = gap + int(panels.size()) * (pw + gap), h = title_h + ph + gap + 4;

  SvgDocument svg(w, h);
  const std::vector<CellRect> rects = mapRects(grid);
  const MapCanvas canvas(grid.geometry(), scale);  // the world -> pixel mapping
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Panel& p = panels[k];
    const int ox = gap + int(k) * (pw + gap), oy = title_h;
    SvgStyle frame;
    frame.stroke = "#999999";
    frame.fill = "white";
    svg.rect(ox, oy, pw, ph, frame);
    for (const CellRect& rc : rects) {
      SvgStyle s;
      s.stroke = "none";
      s.fill = rc.occupied ? "black" : svgColor(colors::kUnknown);
      svg.rect(ox + rc.x0 * scale, oy + rc.y0 * scale, (rc.x1 - rc.x0) * scale,
               (rc.y1 - rc.y0) * scale, s);
    }
    auto px = [&](Point2 world) {
      const Point2 q = canvas.toPixel(world);
      return Point2{q.x + ox, q.y + oy};
    };
    std::vector<Point2> line;
    for (Point2 q : p.path) line.push_back(px(q));
    SvgStyle s;
    s.stroke = svgColor(p.color);
    s.stroke_width = 1.5;
    svg.polyline(line, s);
    SvgStyle dot;
    dot.stroke = "none";
    dot.fill = svgColor(p.color);
    for (Point2 m : p.markers) svg.circle(px(m), 2.5, dot);
    if (p.start) drawStartPose(svg, px(p.start->position()), p.start->yaw);
    svg.text({double(ox), 13.0}, p.title, 12);
  }
  writeSvgAndPng(svg.str(), stem);
}

void writeChart(const std::vector<ChartSeries>& series, const ChartOptions& o,
                const std::string& stem) {
  writeSvgAndPng(lineChartSvg(series, o), stem);
}

void writeBars(const BarChartData& data, const ChartOptions& o, const std::string& stem) {
  writeSvgAndPng(barChartSvg(data, o), stem);
}

// The paper's Tables I and II (method -> env -> {time s, path m}).
struct PaperRow {
  const char* env;
  double rrt_t, nearest_t, greedy_t, gvd_t, rrt_p, nearest_p, greedy_p, gvd_p;
};
constexpr PaperRow kPaper[] = {
    {"env-1", 236.48, 224.01, 304.35, 195.11, 72.56, 71.26, 107.82, 70.25},
    {"env-2", 156.56, 167.32, 151.48, 142.13, 50.14, 49.75, 52.27, 51.13},
    {"env-3", 199.33, 217.27, 253.69, 154.30, 54.64, 67.05, 81.36, 56.31},
    {"env-4", 323.19, 296.19, 385.77, 224.17, 96.62, 88.09, 123.98, 74.24},
    {"env-5", 457.13, 496.29, 635.57, 388.29, 152.57, 161.38, 227.56, 142.83},
    {"env-6", 1474.73, 1483.37, 1983.21, 1284.26, 536.65, 513.76, 774.50, 451.91},
    {"env-a", 459, 506, 319.33, 211.33, 33.24, 35.41, 34.17, 31.52},
    {"env-b", 581.33, 714, 637.67, 503, 188.39, 185.36, 176.48, 101.96},
};

std::optional<double> paperValue(const std::string& env, const std::string& method, bool time) {
  for (const PaperRow& p : kPaper) {
    if (env != p.env) continue;
    if (method == "rrt") return time ? p.rrt_t : p.rrt_p;
    if (method == "nearest") return time ? p.nearest_t : p.nearest_p;
    if (method == "greedy") return time ? p.greedy_t : p.greedy_p;
    if (method == "gvd") return time ? p.gvd_t : p.gvd_p;
  }
  return std::nullopt;
}

}  // namespace

std::string runsCsv(const BenchResults& results) {
  std::string out = std::string(kRunsCsvHeader) + "\n";
  for (const BenchRun& r : results.runs) {
    const std::string start = r.start ? benchStartText(*r.start) : std::string();
    out += csvQuote(r.map) + "," + csvQuote(r.method) + "," + std::to_string(r.trial) + "," +
           std::to_string(r.seed) + "," + start + "," + r.termination + ",";
    if (r.ok()) {
      out += fmt("%.3f", r.time_s) + "," + fmt("%.3f", r.path_m) + "," + fmt("%.5f", r.coverage) +
             "," + fmt("%.5f", r.known_coverage) + "," + optionalCell(r.t90_s) + "," +
             optionalCell(r.t95_s) + "," + optionalCell(r.t99_s) + "," +
             std::to_string(r.decisions) + "," + std::to_string(r.goals_failed) + "," +
             std::to_string(r.collisions) + "," + fmt("%.3f", r.wall_s) + ",";
    } else {
      out += ",,,,,,,,,,,";
    }
    out += csvQuote(r.error) + "\n";
  }
  return out;
}

BenchCellStats cellStats(const BenchResults& results, const std::string& map,
                         const std::string& method) {
  BenchCellStats s;
  std::vector<double> times, paths;
  double cov = 0, known = 0, t90 = 0, t95 = 0, t99 = 0;
  for (const BenchRun& r : results.runs) {
    if (r.map != map || r.method != method) continue;
    ++s.runs;
    s.errors += !r.ok();
    s.early_stops += r.termination == "early_stop";
    s.timeouts += r.termination == "timeout";
    s.stuck += r.termination == "stuck";
    if (!r.ok() || r.termination != "finished") continue;
    ++s.finished;
    times.push_back(r.time_s);
    paths.push_back(r.path_m);
    cov += r.coverage;
    known += r.known_coverage;
    if (r.t90_s) t90 += *r.t90_s, ++s.t90_reached;
    if (r.t95_s) t95 += *r.t95_s, ++s.t95_reached;
    if (r.t99_s) t99 += *r.t99_s, ++s.t99_reached;
  }
  auto meanStd = [](const std::vector<double>& v, double& mean, double& sd) {
    mean = sd = 0.0;
    if (v.empty()) return;
    for (double x : v) mean += x;
    mean /= double(v.size());
    if (v.size() < 2) return;
    for (double x : v) sd += (x - mean) * (x - mean);
    sd = std::sqrt(sd / double(v.size() - 1));
  };
  meanStd(times, s.time_mean, s.time_std);
  meanStd(paths, s.path_mean, s.path_std);
  if (s.finished) s.coverage_mean = cov / s.finished, s.known_coverage_mean = known / s.finished;
  if (s.t90_reached) s.t90_mean = t90 / s.t90_reached;
  if (s.t95_reached) s.t95_mean = t95 / s.t95_reached;
  if (s.t99_reached) s.t99_mean = t99 / s.t99_reached;
  return s;
}

std::optional<double> improvementPct(double method_value, double gvd_value) {
  if (!(method_value > 0.0) || !std::isfinite(gvd_value)) return std::nullopt;
  return (method_value - gvd_value) / method_value * 100.0;
}

// ---------- the planning experiment (Fig. 6) ----------

namespace {

std::vector<std::string> planningPlannerList(const BenchResults& r) {
  return r.options.planning.pairs > 0 ? planningPlanners(r.options.planning)
                                      : std::vector<std::string>{};
}

std::string pointText(Point2 p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f %.3f", p.x, p.y);
  return buf;
}

}  // namespace

std::string planningCsv(const BenchResults& results) {
  std::string out = std::string(kPlanningCsvHeader) + "\n";
  for (const PlanningRow& r : results.planningRows()) {
    out += csvQuote(r.map) + "," + std::to_string(r.pair) + ",";
    if (r.query)
      out += std::to_string(r.query->seed) + "," + pointText(r.query->start) + "," +
             pointText(r.query->goal) + "," + fmt("%.3f", r.query->straight_m) + ",";
    else
      out += ",,,,";
    out += r.planner + "," + (r.samples > 0 ? std::to_string(r.samples) : std::string()) + ",";
    if (r.ok())
      out += std::string(r.success ? "1" : "0") + "," +
             (r.success ? fmt("%.3f", r.length_m) : std::string()) + "," + fmt("%.3f", r.time_ms) +
             "," + (r.build_ms ? fmt("%.3f", *r.build_ms) : "") + "," +
             (r.planner == "gvd" ? (r.via_free_space ? "1" : "0") : "") + ",";
    else
      out += ",,,,,";
    out += csvQuote(r.error) + "\n";
  }
  return out;
}

PlanningCellStats planningStats(const BenchResults& results, const std::string& map,
                                const std::string& planner) {
  PlanningCellStats s;
  const BenchMap* m = nullptr;
  for (const BenchMap& candidate : results.maps)
    if (candidate.name == map) m = &candidate;
  if (!m) return s;
  std::map<int, double> gvd_length;  // pair -> gvd's length, where it found a path
  for (const PlanningRow& r : m->planning.rows)
    if (r.planner == "gvd" && r.ok() && r.success) gvd_length[r.pair] = r.length_m;
  std::vector<double> times;
  double length_sum = 0.0, ratio_sum = 0.0;
  for (const PlanningRow& r : m->planning.rows) {
    if (r.planner != planner) continue;
    ++s.queries;
    if (!r.ok()) {
      ++s.errors;
      continue;
    }
    times.push_back(r.time_ms);
    if (!r.success) continue;
    ++s.successes;
    length_sum += r.length_m;
    const auto g = gvd_length.find(r.pair);
    if (g != gvd_length.end() && g->second > 0) {
      ratio_sum += r.length_m / g->second;
      ++s.compared;
    }
  }
  s.time_median_ms = median(times);
  if (s.successes) s.length_mean_m = length_sum / s.successes;
  if (s.compared) s.length_over_gvd = ratio_sum / s.compared;
  if (planner == "gvd" && m->planning.build_ms) s.build_median_ms = m->planning.build_ms;
  return s;
}

namespace {

// GVD path quality per map (gvdPathQuality, planning.h): length over A*'s on every pair.
std::string gvdQualityMarkdown(const BenchResults& r) {
  std::string out =
      "GVD path quality: pairs A* connects; on graph: of those, planned on the GVD graph (no "
      "free-space fallback); GVD length / A* length over the pairs both found (median, "
      "nearest-rank 95th percentile, maximum); median GVD query.\n\n| Map | Pairs | On graph | "
      "Fallback | Ratio median | Ratio p95 | Ratio max | Median query (ms) |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const BenchMap& m : r.maps) {
    const GvdPathQuality q = gvdPathQuality(m.planning.rows);
    out += "| " + m.name + " | " + std::to_string(q.pairs) + " | " + std::to_string(q.success) +
           " | " + std::to_string(q.fallback) + " | " + fmt("%.3f", q.ratio_median) + " | " +
           fmt("%.3f", q.ratio_p95) + " | " + fmt("%.3f", q.ratio_max) + " | " +
           fmt("%.3f", q.query_ms_median) + " |\n";
  }
  return out + "\n";
}

}  // namespace

std::string planningMarkdown(const BenchResults& r, const char* heading) {
  const std::vector<std::string> planners = planningPlannerList(r);
  if (planners.empty()) return "";
  const PlanningOptions& o = r.options.planning;
  std::string out = std::string(heading) + " Path planning (Fig. 6)\n\n";
  out += std::to_string(o.pairs) +
         " seeded start/goal pairs per map (planning.csv has every pair and seed; "
         "docs/bench.md) for gvd and astar, the first " +
         std::to_string(std::min(o.pairs, o.rrt_pairs)) +
         " of them for Informed RRT*. GVD: the diagram is built once per map (median of " +
         std::to_string(o.build_repeats) +
         " builds), then each pair is a query; astar: exact 8-connected grid A* through the same "
         "traversable cells (the shortest-path reference); informed-rrt-N: OMPL's Informed RRT* "
         "with exactly N iterations. Found: queries that found a path, of the pairs it ran. Median "
         "time over every query that ran (failed ones included). Length / gvd: mean over the "
         "pairs both found of the path length over gvd's. Times are wall clock";
  out += r.options.jobs > 1 ? ", taken while other runs of the bench share the CPU.\n\n" : ".\n\n";
  if (!haveOmpl())
    out += "This gvdx was built without OMPL (libompl-dev): no Informed RRT* rows.\n\n";
  out +=
      "| Map | Planner | Found | Median query (ms) | GVD build (ms) | Mean length (m) | Length / "
      "gvd |\n|---|---|---|---|---|---|---|\n";
  for (const BenchMap& m : r.maps)
    for (const std::string& p : planners) {
      const PlanningCellStats s = planningStats(r, m.name, p);
      std::string found = std::to_string(s.successes) + "/" + std::to_string(s.queries);
      if (s.errors) found += " (" + std::to_string(s.errors) + " errors)";
      out += "| " + m.name + " | " + (p == "gvd" ? "**gvd**" : p) + " | " + found + " | " +
             (s.time_median_ms ? fmt("%.3f", *s.time_median_ms) : "-") + " | " +
             (s.build_median_ms ? fmt("%.3f", *s.build_median_ms) : "-") + " | " +
             (s.length_mean_m ? fmt("%.2f", *s.length_mean_m) : "-") + " | ";
      out += s.length_over_gvd ? fmt("%.3f", *s.length_over_gvd) : std::string("-");
      if (s.length_over_gvd && s.compared != s.queries)
        out += " [" + std::to_string(s.compared) + " pairs]";
      out += " |\n";
    }
  out += "\n" + gvdQualityMarkdown(r);
  return out;
}

namespace {

nlohmann::json referenceToursJson(const BenchResults& r) {
  nlohmann::json refs = nlohmann::json::object();
  for (const BenchMap& m : r.maps)
    if (m.reference) {
      nlohmann::json vps = nlohmann::json::array();
      for (Point2 p : m.reference->viewpoints) vps.push_back({p.x, p.y});
      refs[m.name] = {{"length_m", m.reference->length_m},
                      {"covered", m.reference->covered},
                      {"seeable", m.reference->seeable},
                      {"viewpoints", vps},
                      {"wall_s", m.reference->wall_s}};
    }
  return refs;
}

// One cell of summary.json: a map x method's statistics over its runs.
nlohmann::json cellJson(const BenchResults& r, const BenchMap& m, const std::string& method) {
  const BenchCellStats s = cellStats(r, m.name, method);
  nlohmann::json c = {{"env", m.name},
                      {"method", method},
                      {"runs", s.runs},
                      {"errors", s.errors},
                      {"finished", s.finished},
                      {"failures", s.failures()},
                      {"early_stops", s.early_stops},
                      {"timeouts", s.timeouts},
                      {"stuck", s.stuck},
                      {"time_mean_s", s.time_mean},
                      {"time_std_s", s.time_std},
                      {"path_mean_m", s.path_mean},
                      {"path_std_m", s.path_std},
                      {"coverage_mean", s.coverage_mean},
                      {"known_coverage_mean", s.known_coverage_mean},
                      {"t90_mean_s", optionalJson(s.t90_mean)},
                      {"t95_mean_s", optionalJson(s.t95_mean)},
                      {"t99_mean_s", optionalJson(s.t99_mean)},
                      {"t90_reached", s.t90_reached},
                      {"t99_reached", s.t99_reached}};
  if (m.reference && m.reference->length_m > 0 && s.finished)
    c["path_over_reference"] = s.path_mean / m.reference->length_m;
  if (method != "gvd" && std::find(r.methods.begin(), r.methods.end(), "gvd") != r.methods.end()) {
    const BenchCellStats g = cellStats(r, m.name, "gvd");
    if (g.finished && s.finished) {
      c["gvd_time_improvement_pct"] = optionalJson(improvementPct(s.time_mean, g.time_mean));
      c["gvd_path_improvement_pct"] = optionalJson(improvementPct(s.path_mean, g.path_mean));
    }
  }
  return c;
}

nlohmann::json runJson(const BenchRun& run) {
  nlohmann::json row = {{"env", run.map},
                        {"method", run.method},
                        {"trial", run.trial},
                        {"seed", run.seed},
                        {"termination", run.termination},
                        {"result", benchRunDir(run.map, run.method, run.trial) + "/result.json"},
                        {"resumed", run.resumed}};
  if (run.start) row["start"] = {run.start->x, run.start->y, run.start->yaw};
  if (run.ok()) {
    row["time_s"] = run.time_s;
    row["path_m"] = run.path_m;
    row["coverage"] = run.coverage;
    row["known_coverage"] = run.known_coverage;
    row["t90_s"] = optionalJson(run.t90_s);
    row["t95_s"] = optionalJson(run.t95_s);
    row["t99_s"] = optionalJson(run.t99_s);
    row["decisions"] = run.decisions;
    row["goals_failed"] = run.goals_failed;
    row["collisions"] = run.collisions;
    row["wall_s"] = run.wall_s;
  } else {
    row["error"] = run.error;
  }
  return row;
}

// The planning experiment's part of summary.json (planners: those that ran).
nlohmann::json planningJson(const BenchResults& r, const std::vector<std::string>& planners) {
  nlohmann::json maps = nlohmann::json::array(), rows = nlohmann::json::array();
  for (const BenchMap& m : r.maps) {
    nlohmann::json pairs = nlohmann::json::array(), cells = nlohmann::json::array();
    for (const PlanningPair& p : m.planning.pairs)
      pairs.push_back({{"pair", p.index},
                       {"seed", p.seed},
                       {"start", {p.start.x, p.start.y}},
                       {"goal", {p.goal.x, p.goal.y}},
                       {"straight_m", p.straight_m}});
    for (const std::string& p : planners) {
      const PlanningCellStats s = planningStats(r, m.name, p);
      cells.push_back({{"planner", p},
                       {"queries", s.queries},
                       {"errors", s.errors},
                       {"successes", s.successes},
                       {"time_median_ms", optionalJson(s.time_median_ms)},
                       {"length_mean_m", optionalJson(s.length_mean_m)},
                       {"length_over_gvd", optionalJson(s.length_over_gvd)},
                       {"compared_pairs", s.compared}});
    }
    nlohmann::json quality = nlohmann::json::object();
    putGvdPathQuality(quality, gvdPathQuality(m.planning.rows));
    maps.push_back({{"env", m.name},
                    {"gvd_build_ms", optionalJson(m.planning.build_ms)},
                    {"gvd_quality", quality},
                    {"resumed", m.planning.resumed},
                    {"pairs", pairs},
                    {"cells", cells}});
    for (const PlanningRow& row : m.planning.rows) {
      nlohmann::json jr = {{"env", row.map},           {"pair", row.pair},
                           {"planner", row.planner},   {"success", row.success},
                           {"length_m", row.length_m}, {"time_ms", row.time_ms}};
      if (row.samples > 0) jr["samples"] = row.samples;
      if (row.build_ms) jr["build_ms"] = *row.build_ms;
      if (row.planner == "gvd") jr["via_free_space"] = row.via_free_space;
      if (!row.ok()) jr["error"] = row.error;
      rows.push_back(std::move(jr));
    }
  }
  return {{"pairs_per_map", r.options.planning.pairs},
          {"planners", planners},
          {"errors", r.planningErrors()},
          {"maps", maps},
          {"rows", rows}};
}

}  // namespace

nlohmann::json benchSummaryJson(const BenchResults& r) {
  nlohmann::json j;
  j["schema"] = "gvdx.bench/1";
  j["header"] = r.header;
  j["header"]["wall_s"] = r.wall_s;
  j["runs_total"] = r.runs.size();
  j["errors"] = r.errors();
  j["reference_tours"] = referenceToursJson(r);
  nlohmann::json cells = nlohmann::json::array();
  for (const BenchMap& m : r.maps)
    for (const std::string& method : r.methods) cells.push_back(cellJson(r, m, method));
  j["cells"] = cells;
  nlohmann::json runs = nlohmann::json::array();
  for (const BenchRun& run : r.runs) runs.push_back(runJson(run));
  j["runs"] = runs;
  const std::vector<std::string> planners = planningPlannerList(r);
  if (!planners.empty()) j["planning"] = planningJson(r, planners);
  return j;
}

std::string benchTableMarkdown(const BenchResults& r) {
  std::string out = "# gvdx bench\n\n";
  nlohmann::json h = r.header;
  h["wall_s"] = r.wall_s;
  out += headerMarkdown(h) + "\n";
  out += tablesMarkdown(r, "##");
  out += comparisonsMarkdown(r, "##");
  out += planningMarkdown(r, "##");
  return out;
}

namespace {

// Figs. 8 and 9 of one map: trajectories (one panel per method alone, its first trial that
// ran, plus the reference tour), entropy and coverage curves. Returns the stems written.
std::vector<std::string> writeMapFigures(const BenchResults& r, const BenchMap& map,
                                         const std::string& dir) {
  std::vector<std::string> stems;
  std::vector<Panel> panels;
  std::vector<ChartSeries> entropy, coverage;
  for (const std::string& method : r.methods) {
    if (parseTeamMethod(method).robots > 1) continue;  // teams: the team table and figure
    const BenchRun* run = firstOkRun(r, map.name, method);
    Panel p;
    p.color = methodColor(r, method);
    p.title = method;
    if (run) {
      p.title += " trial " + std::to_string(run->trial) + ": " + fmt("%.0f m", run->path_m);
      for (const Pose2& q : run->trajectory) p.path.push_back(q.position());
      p.start = run->start;
      ChartSeries e{method, {}, p.color}, c{method, {}, p.color};
      for (const CurveSample& s : run->curves) {
        e.points.push_back({s.t_s, s.entropy_bits});
        c.points.push_back({s.t_s, s.coverage});
      }
      entropy.push_back(std::move(e));
      coverage.push_back(std::move(c));
    } else {
      p.title += ": no run";
    }
    panels.push_back(std::move(p));
  }
  if (map.reference) {
    Panel p;
    p.title = "reference: " + fmt("%.0f m", map.reference->length_m);
    p.color = {90, 90, 90};
    p.path = map.reference->path;
    p.markers = map.reference->viewpoints;
    p.start = map.choice.default_start;
    panels.push_back(std::move(p));
  }
  const std::string base = safeFileName(map.name);
  writeTrajectoryFigure(map, panels, dir + "/trajectories-" + base);
  stems.push_back("trajectories-" + base);
  if (!entropy.empty()) {
    ChartOptions o;
    o.title = map.name + ": map entropy";
    o.x_label = "time [s]";
    o.y_label = "entropy [bits]";
    writeChart(entropy, o, dir + "/entropy-" + base);
    stems.push_back("entropy-" + base);
    o.title = map.name + ": coverage";
    o.y_label = "coverage [fraction of free cells]";
    o.y_min = 0.0;
    o.y_max = 1.0;
    writeChart(coverage, o, dir + "/coverage-" + base);
    stems.push_back("coverage-" + base);
  }
  return stems;
}

// Fig. 10: mean time and path cost per map and method.
std::vector<std::string> writeCostFigures(const BenchResults& r, const std::string& dir) {
  std::vector<std::string> stems;
  BarChartData time_bars, path_bars;
  for (const BenchMap& m : r.maps) {
    time_bars.categories.push_back(m.name);
    path_bars.categories.push_back(m.name);
  }
  for (const std::string& method : r.methods) {
    BarSeries t{method, {}, methodColor(r, method)}, p{method, {}, methodColor(r, method)};
    for (const BenchMap& m : r.maps) {
      const BenchCellStats s = cellStats(r, m.name, method);
      t.values.push_back(s.finished ? s.time_mean : std::nan(""));
      p.values.push_back(s.finished ? s.path_mean : std::nan(""));
    }
    time_bars.series.push_back(std::move(t));
    path_bars.series.push_back(std::move(p));
  }
  ChartOptions o;
  o.width = std::max(640, 90 * int(r.maps.size()) + 160);
  o.title = "time cost";
  o.y_label = "time [s]";
  o.y_min = 0.0;
  writeBars(time_bars, o, dir + "/time-cost");
  stems.push_back("time-cost");
  o.title = "path cost";
  o.y_label = "path [m]";
  writeBars(path_bars, o, dir + "/path-cost");
  stems.push_back("path-cost");
  return stems;
}

// Fig. 6 as bars: median query time per planner and map, on a log axis (GVD queries take
// fractions of a millisecond, Informed RRT* hundreds). Nothing without a planning experiment.
std::vector<std::string> writePlanningFigure(const BenchResults& r, const std::string& dir) {
  const std::vector<std::string> planners = planningPlannerList(r);
  if (planners.empty()) return {};
  BarChartData bars;
  for (const BenchMap& m : r.maps) bars.categories.push_back(m.name);
  BarSeries total{"gvd build + query", {}, std::nullopt};
  for (std::size_t i = 0; i < planners.size(); ++i) {
    BarSeries b{planners[i], {}, colors::palette(i)};
    for (const BenchMap& m : r.maps) {
      const PlanningCellStats s = planningStats(r, m.name, planners[i]);
      b.values.push_back(s.time_median_ms.value_or(std::nan("")));
      if (planners[i] == "gvd")
        total.values.push_back(s.time_median_ms && s.build_median_ms
                                   ? *s.time_median_ms + *s.build_median_ms
                                   : std::nan(""));
    }
    bars.series.push_back(std::move(b));
    if (planners[i] == "gvd") {
      total.color = colors::palette(planners.size());
      bars.series.push_back(total);
    }
  }
  ChartOptions po;
  po.width = std::max(640, 110 * int(r.maps.size()) + 160);
  po.height = 480;
  // Two decades of headroom above the slowest planner keep the legend (top right) off the bars.
  double slowest = 0.0;
  for (const BarSeries& b : bars.series)
    for (double v : b.values)
      if (std::isfinite(v)) slowest = std::max(slowest, v);
  if (slowest > 0) po.y_max = slowest * 100.0;
  po.title = "path planning: median time per query";
  po.y_label = "time [ms]";
  po.y_log = true;
  writeBars(bars, po, dir + "/planning");
  return {"planning"};
}

}  // namespace

std::vector<std::string> writeBenchFigures(const BenchResults& r, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the folder: " + ec.message());
  std::vector<std::string> stems;
  for (const BenchMap& map : r.maps)
    if (map.load_error.empty())
      for (std::string& stem : writeMapFigures(r, map, dir)) stems.push_back(std::move(stem));
  for (std::string& stem : writeCostFigures(r, dir)) stems.push_back(std::move(stem));
  for (std::string& stem : writePlanningFigure(r, dir)) stems.push_back(std::move(stem));
  std::vector<std::string> files;
  for (const std::string& stem : stems) {
    files.push_back(stem + ".png");
    files.push_back(stem + ".svg");
  }
  return files;
}

void writeBenchReports(const BenchResults& r, const nlohmann::json& extra_header) {
  if (r.options.out_dir.empty()) return;
  BenchResults copy_header = r;  // cheap enough next to a bench; keeps r const
  for (const auto& [k, v] : extra_header.items()) copy_header.header[k] = v;
  const std::string dir = r.options.out_dir + "/";
  writeTextFile(dir + "runs.csv", runsCsv(copy_header));
  writeTextFile(dir + "summary.json", benchSummaryJson(copy_header).dump(2) + "\n");
  if (!planningPlannerList(copy_header).empty())
    writeTextFile(dir + "planning.csv", planningCsv(copy_header));
  std::string table = benchTableMarkdown(copy_header) + teamMarkdown(copy_header);
  table += "## Figures\n\n";
  std::vector<std::string> figures = writeBenchFigures(copy_header, dir + "figures");
  for (const std::string& f : writeTeamFigure(copy_header, dir + "figures")) figures.push_back(f);
  for (const std::string& f : figures)
    if (f.ends_with(".png")) table += "![" + f + "](figures/" + f + ")\n";
  writeTextFile(dir + "table.md", table);
  writeTextFile(dir + "report.html", benchReportHtml(copy_header, table, dir + "figures"));
  writeBenchDatabase(copy_header, dir + "runs.db");
}

namespace {

// What the bench's timing means: its own wall time, or, after a resume, only the runs' sum.
std::string measuredText(const BenchResults& r, const nlohmann::json& h) {
  int resumed = 0;
  double run_wall = 0.0;
  for (const BenchRun& run : r.runs) {
    resumed += run.resumed;
    run_wall += run.ok() ? run.wall_s : 0.0;
  }
  char line[512];
  if (resumed == 0) {
    std::snprintf(line, sizeof line,
                  "Measured: the whole bench (%zu runs, %d errors) took %.1f s of wall-clock time "
                  "with %d jobs on host `%s` (load average %.1f at the start), %.1f s of CPU; "
                  "the runs' own wall times sum to %.1f s.\n\n",
                  r.runs.size(), r.errors(), r.wall_s, r.options.jobs,
                  r.header.value("host", "?").c_str(), r.header.value("load_average", -1.0),
                  h.value("cpu_s", 0.0), run_wall);
  } else {
    std::snprintf(line, sizeof line,
                  "%d of the %zu runs were read back from an earlier invocation (resume), so this "
                  "invocation's %.1f s is not the bench's time; the runs' own wall times sum to "
                  "%.1f s (rerun with --fresh for a timing).\n\n",
                  resumed, r.runs.size(), r.wall_s, run_wall);
  }
  return line;
}

// The paper's improvements of gvd over each baseline beside gvdx's, and where the signs differ.
std::string paperImprovementsMarkdown(const BenchResults& r) {
  std::string out;
  const bool have_gvd = std::find(r.methods.begin(), r.methods.end(), "gvd") != r.methods.end();
  out += "## The paper's improvements next to gvdx's\n\n";
  out +=
      "Improvement of gvd over each baseline, (method - gvd) / method, as the paper's Tables I "
      "and II print it: paper / gvdx.\n\n";
  std::vector<std::string> differ;
  int compared = 0;
  if (!have_gvd)
    out +=
        "`gvd` was not among the methods run (not registered yet?): the gvdx column stays "
        "empty until it is.\n\n";
  out += "| Map | Cost |";
  const std::vector<std::string> baselines = {"rrt", "nearest", "greedy"};
  for (const auto& b : baselines) out += " " + b + " paper / gvdx |";
  out += "\n|---|---|---|---|---|\n";
  for (const BenchMap& m : r.maps) {
    if (!m.env || !paperValue(*m.env, "gvd", true)) continue;
    const BenchCellStats g = cellStats(r, m.name, "gvd");
    for (bool time : {true, false}) {
      out += "| " + m.name + " | " + (time ? "time" : "path") + " |";
      for (const auto& b : baselines) {
        const auto paper =
            improvementPct(*paperValue(*m.env, b, time), *paperValue(*m.env, "gvd", time));
        const BenchCellStats s = cellStats(r, m.name, b);
        std::optional<double> ours;
        if (s.finished && g.finished)
          ours = improvementPct(time ? s.time_mean : s.path_mean, time ? g.time_mean : g.path_mean);
        out.append(" ").append(pctText(paper)).append(" / ").append(pctText(ours)).append(" |");
        compared += paper && ours;
        if (paper && ours && ((*paper > 0) != (*ours > 0)))
          differ.push_back(m.name + " " + (time ? "time" : "path") + " vs " + b + ": paper " +
                           pctText(paper) + ", gvdx " + pctText(ours));
      }
      out += "\n";
    }
  }
  out += "\n";
  if (compared == 0) {
    out += "Nothing to compare yet: no map has both gvd and a baseline the paper ran.\n\n";
  } else if (differ.empty()) {
    out += "Every improvement gvdx measured has the sign the paper reports.\n\n";
  } else {
    out += "Where the sign differs from the paper's:\n\n";
    for (const auto& d : differ) out += "- " + d + "\n";
    out += "\n";
  }
  return out;
}

// The paper's absolute means beside gvdx's.
std::string paperMeansMarkdown(const BenchResults& r) {
  std::string out = "Absolute means, paper / gvdx (time s, path m):\n\n| Map | Cost |";
  const std::vector<std::string> paper_methods = {"rrt", "nearest", "greedy", "gvd"};
  for (const auto& m : paper_methods) out += std::string(" ") + methodTitle(m) + " |";
  out += "\n|---|---|---|---|---|---|\n";
  for (const BenchMap& m : r.maps) {
    if (!m.env || !paperValue(*m.env, "gvd", true)) continue;
    for (bool time : {true, false}) {
      out += "| " + m.name + " | " + (time ? "time" : "path") + " |";
      for (const auto& method : paper_methods) {
        const BenchCellStats s = cellStats(r, m.name, method);
        out += ' ';
        out += fmt("%.2f", *paperValue(*m.env, method, time));
        out += " / ";
        out += s.finished ? fmt("%.2f", time ? s.time_mean : s.path_mean) : std::string("-");
        out += " |";
      }
      out += "\n";
    }
  }
  out += "\n";
  return out;
}

// How much driving each map takes (issue: stand-ins as demanding as the paper's maps): the
// full-knowledge reference tour, the shortest mean path of any method here, and the shortest of
// the paper's methods on its map of the same name.
std::string demandMarkdown(const BenchResults& r) {
  std::string rows;
  for (const BenchMap& m : r.maps) {
    if (!m.env || !paperValue(*m.env, "gvd", false)) continue;
    double paper_best = 1e300, best = 1e300;
    std::string best_method = "-";
    for (const char* method : {"rrt", "nearest", "greedy", "gvd"})
      paper_best = std::min(paper_best, *paperValue(*m.env, method, false));
    for (const std::string& method : r.methods)
      if (const BenchCellStats s = cellStats(r, m.name, method); s.finished && s.path_mean < best)
        best = s.path_mean, best_method = method;
    const bool ran = best_method != "-";
    rows += "| " + m.name + " | " + sizeText(m) + " | " +
            (m.reference ? fmt("%.1f", m.reference->length_m) : std::string("-")) + " | " +
            (ran ? fmt("%.1f", best) + " (" + best_method + ")" : std::string("-")) + " | " +
            fmt("%.1f", paper_best) + " | " +
            (ran ? fmt("%.2f", paper_best / best) : std::string("-")) + " |\n";
  }
  if (rows.empty()) return "";
  return "How much driving each map takes: the full-knowledge reference tour, the shortest mean "
         "path of any method here, and the shortest mean path of the paper's four methods on "
         "its map (results-discussion.md measures why the paper's maps take more):\n\n"
         "| Map | Size | Reference tour (m) | Shortest path here (m) | Paper's shortest (m) | "
         "Paper / here |\n|---|---|---|---|---|---|\n" +
         rows + "\n";
}

}  // namespace

void writeResultsMarkdown(const BenchResults& r, const std::string& path,
                          const nlohmann::json& extra_header) {
  const fs::path md(path);
  const fs::path fig_dir = md.parent_path() / md.stem();
  const std::string fig_rel = md.stem().string();
  std::vector<std::string> figures = writeBenchFigures(r, fig_dir.string());
  nlohmann::json h = r.header;
  h["wall_s"] = r.wall_s;
  for (const auto& [k, v] : extra_header.items()) h[k] = v;

  const std::string maps = r.options.maps_dir.empty() ? std::string("every built-in environment")
                                                      : "every map of `" + r.options.maps_dir + "`";
  std::string out =
      "# gvdx results\n\nGenerated by `scripts/make_results.sh` (docs/bench.md): " + maps +
      " x the methods below x the trials below (paired starts: trial k is the same "
      "start for every method), then this page. Do not edit by hand; rerun the "
      "script.\n\n";
  out += headerMarkdown(h);
  out += "- methods: ";
  for (const auto& m : r.methods) out += "`" + m + "` ";
  out += "\n\n";
  out += measuredText(r, h);
  out += tablesMarkdown(r, "##");
  out += comparisonsMarkdown(r, "##");
  if (const std::string planning = planningMarkdown(r, "##"); !planning.empty())
    out += planning +
           "The paper's Fig. 6 (one start/goal pair on one map): GVD build 0.11 s and query "
           "0.03 s; Informed RRT* found no path with 2000 samples and took 9.69 s with 5000. "
           "Its absolute times are from its own machine and implementation; what carries over "
           "is the ratio between the planners and whether 2000 samples suffice.\n\n";

  // Only maps the paper ran have its numbers: a page of other maps (real buildings) has none.
  const bool paper_maps = std::any_of(r.maps.begin(), r.maps.end(), [](const BenchMap& m) {
    return m.env && paperValue(*m.env, "gvd", true);
  });
  if (paper_maps) {
    out += paperImprovementsMarkdown(r);
    out += paperMeansMarkdown(r);
    out +=
        "Why numbers differ from the paper's at all: the paper ran Gazebo and real robots with "
        "ROS move_base; gvdx runs its own simulator (docs/simulator.md) on stand-in maps drawn "
        "from the paper's descriptions (maps/generate_envs.py), with the same robot, laser and "
        "speeds. Absolute times and paths therefore do not match; the comparison that carries "
        "over is the ranking and the size of the differences between methods on the same maps, "
        "starts and seeds. The reference-tour ratio shows how far each method is from a "
        "full-knowledge path.\n\n";
  }
  out += demandMarkdown(r);
  out += "## Figures\n\n";
  for (const std::string& f : figures)
    if (f.ends_with(".png")) out += "![" + f + "](" + fig_rel + "/" + f + ")\n";
  writeTextFile(path, out);
}

}  // namespace gvdx
