#pragma once
// Path planning on the GVD (paper: connect start and goal to the nearest Voronoi edge, Dijkstra on
// the GVD).
//
// Start and goal are connected to the diagram by a Dijkstra through traversable free space
// (clearance >= robot radius, 8-connected, no corner cutting) over the whole connect_radius_m,
// reaching every graph node there: not only the nearest ones, whose side of an obstacle would
// fix the path's way around it (a pillar between the start and the goal's side gave paths 1.2 to
// 1.4 times the shortest); the graph search then uses only nodes and edges whose clearance is >=
// the robot radius. Passages
// too narrow to carry the diagram (under 3 cells wide with the default minimal clearance), or
// goals in other diagram components, are handled on purpose: when the graph gives no path, an
// exact A* through traversable free space decides (free_space_fallback), so a reachable goal is
// never reported unreachable. Paths are shortcut by line of sight through traversable cells.
//
// One-to-many (distancesToNodes, distances) and many-to-many (distanceMatrix) give GVD path
// distances in metres, +inf where unreachable on the diagram.

#include <limits>
#include <string>
#include <vector>

#include "gvdx/common/options.h"
#include "gvdx/gvd/chain_graph.h"
#include "gvdx/gvd/gvd.h"

namespace gvdx {

struct GvdPlannerOptions {
  double robot_radius_m = 0.18;     ///< clearance every path cell keeps (Turtlebot2, paper)
  double connect_radius_m = 3.0;    ///< how far start/goal search free space for the diagram
  bool smooth = true;               ///< line-of-sight shortcutting of the GVD path
  bool free_space_fallback = true;  ///< A* through free space when the diagram gives no path
  void visit(OptionVisitor& v) {
    v.field("robot_radius_m", robot_radius_m, "clearance every path cell keeps (m)", kNonNegative);
    v.field("connect_radius_m", connect_radius_m,
            "free-space search radius connecting start/goal to the GVD (m)", kPositive);
    v.field("smooth", smooth, "shortcut GVD paths by line of sight");
    v.field("free_space_fallback", free_space_fallback,
            "plan through free space when the GVD gives no path (narrow passages)");
  }
};

struct GvdPath {
  bool success = false;
  std::string failure;         ///< why, when !success
  std::vector<Point2> points;  ///< world metres, from start to goal
  double length_m = 0.0;
  bool via_free_space = false;  ///< the free-space fallback produced it
};

class GvdPlanner {
 public:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();

  explicit GvdPlanner(const Gvd& gvd, GvdPlannerOptions options = {});

  GvdPath plan(Point2 start, Point2 goal) const;
  /// The baseline: exact 8-connected A* through traversable free space (no diagram), smoothed
  /// like plan(). Same validity rules and failures as plan().
  GvdPath planFreeSpace(Point2 start, Point2 goal) const;
  /// GVD path distance (metres) from `from` to every node of gvd.graph(); kUnreachable where none.
  std::vector<double> distancesToNodes(Point2 from) const;
  /// The same distances for the listed nodes only (each a node of gvd.graph()), in their order:
  /// the search stops once it has settled them all.
  std::vector<double> distancesToNodes(Point2 from, const std::vector<int>& nodes) const;
  /// What distancesToNodesWithin gives a node it did not reach within its radius.
  static constexpr double kBeyond = std::numeric_limits<double>::max();
  /// The same distances, to the bit, for the listed nodes within radius_m of graph path; the
  /// others get kBeyond, whether the graph reaches them farther away or not at all (a full
  /// search tells); all kUnreachable where `from` connects to no node. A plain search of the
  /// graph out to the radius, without the contracted chains: on a large map a small part of
  /// one search and of building chains().
  std::vector<double> distancesToNodesWithin(Point2 from, const std::vector<int>& nodes,
                                             double radius_m) const;
  /// GVD path distances from `from` to each point of `to` (each connected as plan() does).
  std::vector<double> distances(Point2 from, const std::vector<Point2>& to) const;
  /// Symmetric matrix of GVD path distances between points (for a TSP). Its rows are searched
  /// on up to `threads` threads (the calling one among them): the same matrix on any number.
  std::vector<std::vector<double>> distanceMatrix(const std::vector<Point2>& points,
                                                  int threads = 1) const;

  /// Free, and clearance >= robot radius.
  bool traversable(Cell c) const;
  /// Every cell a straight segment (world metres) touches is traversable.
  bool segmentClear(Point2 a, Point2 b) const;

 private:
  struct Attachment;
  Attachment attach(Cell c, const Cell* target) const;
  /// visit(edge index, other end, length_m) for each edge at node u the robot fits through.
  template <class Visit>
  void forPassableEdges(int u, Visit&& visit) const;
  /// The graph's edges the robot fits through, chains contracted: the distance-only searches.
  const ChainGraph& chains() const;
  /// An attachment's nodes and costs in metres, where a graph search starts.
  std::vector<std::pair<int, double>> seeds(const Attachment& from) const;
  bool validate(Point2 start, Point2 goal, GvdPath& path) const;
  /// Dijkstra over the passable graph from from's nodes: each node's distance (kUnreachable
  /// where not reached). settle(u, d) sees each node as it is settled, before its edges are
  /// relaxed; false ends the search. pred_edge receives each reached node's edge from its
  /// predecessor.
  template <class Settle>
  std::vector<double> dijkstra(const Attachment& from, std::vector<int>* pred_edge,
                               Settle&& settle) const;
  /// dijkstra() towards a goal: ends once no node can beat best_node's distance + goal_cost.
  std::vector<double> graphDijkstra(const Attachment& from, std::vector<int>* pred_edge,
                                    const std::vector<double>* goal_cost, int* best_node) const;
  GvdPath freeSpacePath(Cell s, Cell g, Point2 start, Point2 goal) const;
  void finish(GvdPath& path) const;
  void shortcutVisible(std::vector<Point2>& points) const;
  void pullCorners(std::vector<Point2>& points) const;
  void sampledShortcuts(std::vector<Point2>& points) const;

  const Gvd& gvd_;
  GvdPlannerOptions options_;
  std::int64_t min_sq_ = 0;  // squared clearance in cells a traversable cell needs
};

}  // namespace gvdx
