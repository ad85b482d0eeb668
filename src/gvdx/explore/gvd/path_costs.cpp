#include "gvdx/explore/gvd/path_costs.h"

#include <cmath>
#include <limits>

#include "gvdx/grid/cell_loops.h"

namespace gvdx {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The nearest traversable cell within a metre of the robot's, when the robot's own is not.
Point2 pathAnchor(const Gvd& gvd, const GvdPlanner& planner, Point2 robot) {
  const GridGeometry& g = gvd.geometry();
  const Cell rc = g.cellOf(robot);
  Point2 anchor = robot;
  if (!g.contains(rc) || planner.traversable(rc)) return anchor;
  const int r = g.cellsCeil(1.0);
  double best = kInf;
  forEachCellInDisc(rc, r, [&](Cell c) {
    const double d2 = double(squaredNorm(c - rc));
    if (d2 >= best || !planner.traversable(c)) return;
    best = d2;
    anchor = g.centerOf(c);
  });
  return anchor;
}

}  // namespace

GvdPlanner costPlanner(const Gvd& gvd, Footprint footprint) {
  GvdPlannerOptions po;
  po.robot_radius_m = footprint.radius_m;
  return GvdPlanner(gvd, po);
}

std::vector<double> gvdPathCosts(const Gvd& gvd, Footprint footprint, Point2 robot,
                                 const std::vector<HeuristicFrontier>& frontiers, double within_m) {
  std::vector<double> out(frontiers.size(), kInf);
  if (gvd.empty()) return out;
  const GvdPlanner planner = costPlanner(gvd, footprint);
  const Point2 anchor = pathAnchor(gvd, planner, robot);
  const double offset = distance(robot, anchor);
  bool all_nodes = true;
  for (const HeuristicFrontier& f : frontiers) all_nodes = all_nodes && f.node >= 0;
  if (all_nodes) {
    const std::size_t node_count = gvd.graph().nodeCount();
    std::vector<int> nodes;
    for (const HeuristicFrontier& f : frontiers)
      if (std::size_t(f.node) < node_count) nodes.push_back(f.node);
    const std::vector<double> d = std::isfinite(within_m)
                                      ? planner.distancesToNodesWithin(anchor, nodes, within_m)
                                      : planner.distancesToNodes(anchor, nodes);
    for (std::size_t i = 0, k = 0; i < frontiers.size(); ++i)
      if (std::size_t(frontiers[i].node) < node_count) {
        const double g = d[k++];
        out[i] = g == kFartherCost_m ? g : g + offset;
      }
    return out;
  }
  std::vector<Point2> points;
  for (const HeuristicFrontier& f : frontiers) points.push_back(f.position);
  out = planner.distances(anchor, points);
  for (double& x : out) x += offset;
  return out;
}

std::vector<double> straightLineCosts(Point2 robot,
                                      const std::vector<HeuristicFrontier>& frontiers) {
  std::vector<double> out;
  for (const HeuristicFrontier& f : frontiers) out.push_back(distance(robot, f.position));
  return out;
}

}  // namespace gvdx
