#include "gvdx/sim/team_starts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

#include "gvdx/common/error.h"
#include "gvdx/grid/cell_loops.h"

namespace gvdx {
namespace {

constexpr double kWallMargin_m = 0.1;    // a start this far clear of walls, beyond the radius
constexpr double kCloseSpacing_m = 0.4;  // close: this much free space between two robots
constexpr std::size_t kFarCandidates = 4000;

// The cells a robot can stand on and reach from first, in breadth-first order from it.
std::vector<Cell> reachableStands(const World& world, Point2 first, const RobotOptions& robot) {
  const GridGeometry& g = world.geometry();
  const double clear_cells = (robot.radius_m + kWallMargin_m) / g.resolution() + 0.5;
  const double pass_cells = robot.radius_m / g.resolution();
  std::vector<std::uint8_t> mark(g.cellCount(), 0);
  std::vector<Cell> out;
  floodCells(
      g, {g.cellOf(first)}, mark, std::uint8_t(1),
      [&](Cell, Cell c) { return !world.blocked(c) && world.clearanceCells(c) >= pass_cells; },
      [&](Cell c) {
        if (world.clearanceCells(c) >= clear_cells) out.push_back(c);
        return true;
      });
  return out;
}

double nearestTo(Point2 p, const std::vector<Point2>& chosen) {
  double d = std::numeric_limits<double>::infinity();
  for (const Point2& q : chosen) d = std::min(d, distance(p, q));
  return d;
}

std::vector<Point2> closeStarts(const GridGeometry& g, const std::vector<Cell>& stands,
                                Point2 first, int robots, double spacing_m) {
  std::vector<Point2> chosen{first};
  for (const Cell& c : stands) {
    if (int(chosen.size()) == robots) break;
    const Point2 p = g.centerOf(c);
    if (nearestTo(p, chosen) >= spacing_m) chosen.push_back(p);
  }
  return chosen;
}

std::vector<Point2> farStarts(const GridGeometry& g, std::vector<Cell> stands, Point2 first,
                              int robots, double spacing_m, std::mt19937_64& rng) {
  std::shuffle(stands.begin(), stands.end(), rng);
  stands.resize(std::min(stands.size(), kFarCandidates));
  std::vector<Point2> chosen{first};
  while (int(chosen.size()) < robots) {
    double best_m = spacing_m;
    std::optional<Point2> best;
    for (const Cell& c : stands) {
      const Point2 p = g.centerOf(c);
      const double d = nearestTo(p, chosen);
      if (d >= best_m) {
        best_m = d;
        best = p;
      }
    }
    if (!best) break;
    chosen.push_back(*best);
  }
  return chosen;
}

}  // namespace

std::vector<Pose2> teammateStarts(const World& world, Pose2 first, int robots,
                                  const std::string& variant, const RobotOptions& robot,
                                  std::uint64_t seed) {
  if (robots <= 1) return {};
  const GridGeometry& g = world.geometry();
  const std::vector<Cell> stands = reachableStands(world, first.position(), robot);
  const double spacing_m = 2.0 * robot.radius_m + kCloseSpacing_m;
  std::mt19937_64 rng(seed ^ 0x5851f42d4c957f2dull);
  const std::vector<Point2> chosen =
      variant == "far" ? farStarts(g, stands, first.position(), robots, spacing_m, rng)
                       : closeStarts(g, stands, first.position(), robots, spacing_m);
  if (int(chosen.size()) < robots)
    throw InputError("the free space reachable from the start holds " +
                     std::to_string(chosen.size()) + " robots apart, not " +
                     std::to_string(robots));
  std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
  std::vector<Pose2> out;
  for (std::size_t i = 1; i < chosen.size(); ++i)
    out.push_back({chosen[i].x, chosen[i].y, variant == "far" ? yaw(rng) : first.yaw});
  return out;
}

}  // namespace gvdx
