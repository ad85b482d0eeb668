#pragma once
// Multi-RRT exploration (Umari and Mukhopadhyay, IROS 2017; the rrt_exploration package), for
// one robot, as docs/baselines.md describes it:
//  - detectors: a global RRT (eta 15 m) and a local RRT (eta 1 m, re-rooted at the robot after
//    each detection) each grow one sample per tick at 100 ticks per simulated second; an edge is
//    checked cell by cell on the current map: reaching an unknown cell yields a frontier point
//    there, hitting an obstacle discards the sample, otherwise the new vertex joins the tree;
//  - filter: mean-shift clustering of all points (flat kernel, bandwidth 0.3 m); only the
//    cluster centres are kept, minus those in occupied or inscribed space and those whose
//    information gain within half the information radius is below 0.2 m^2;
//  - assigner: revenue = info_multiplier * IG(information radius) * (hysteresis_gain within
//    hysteresis_radius of the robot) - Euclidean distance; the highest revenue wins, and while
//    driving the choice is revisited every reassign_period_s.
// Added to the original (documented deviations): goals are snapped to reachable standing cells,
// failed or fruitless goals are blacklisted, and the run finishes when no assignable point is
// left while the detectors drew finish_samples_per_m2 samples per square metre of the map (at
// least finish_grace_s of ticks) since the map stopped growing.

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "gvdx/common/options.h"
#include "gvdx/explore/explorer.h"
#include "gvdx/frontier/goal_blacklist.h"
#include "gvdx/frontier/standing.h"

namespace gvdx {

struct RrtOptions {
  double global_eta_m = 15.0;        ///< global detector's growth step (rrt_detector.launch)
  double local_eta_m = 1.0;          ///< local detector's growth step (rrt_detector.launch)
  double tick_rate_hz = 100.0;       ///< detector ticks per simulated second (ros::Rate(100))
  double bandwidth_m = 0.3;          ///< mean-shift bandwidth (filter.py)
  double min_gain_m2 = 0.2;          ///< filter: least unknown area within half the info radius
  double info_multiplier = 3.0;      ///< assigner.py's info_multiplier
  double hysteresis_radius_m = 3.0;  ///< assigner.py's hysteresis_radius
  double hysteresis_gain = 2.0;      ///< assigner.py's hysteresis_gain
  /// assigner.py re-assigns every delay_after_assignement (0.5 s); gvdx assigns on arrival (0),
  /// since re-assigning sends the robot back and forth between equal frontiers (docs/baselines.md).
  double reassign_period_s = 0.0;
  /// While driving, another point must beat the assigned one's revenue by this much to take
  /// over (gvdx's guard against goal ping-pong; 0: the original's plain maximum).
  double switch_margin = 1.0;
  /// Finished: no assignable point while the detectors drew this many samples each per square
  /// metre of the map since it last grew. They sample the whole map, so the chance that one
  /// sample finds a given frontier falls as the map grows: a grace in seconds (10 s, the
  /// earlier rule) ended runs on a 140 x 60 m building at 3 % coverage.
  double finish_samples_per_m2 = 2.5;
  double finish_grace_s = 10.0;       ///< the grace is at least this long (small maps)
  double goal_search_radius_m = 1.0;  ///< how far from a point its standing goal may be
  double blacklist_radius_m = 0.5;
  int blacklist_strikes = 3;
  int max_points = 2000;  ///< raw points that trigger a filter pass between decisions
  void visit(OptionVisitor& v);
};

/// An RRT vertex set with a bucket grid for nearest-vertex queries.
class RrtTree {
 public:
  void reset(const GridGeometry& g, Point2 root, double bucket_m);
  void add(Point2 p);
  /// The vertex nearest to p (Euclidean); the tree is never empty after reset.
  Point2 nearest(Point2 p) const;
  std::size_t size() const { return size_; }

 private:
  int bucketOf(int bx, int by) const { return by * nx_ + bx; }
  std::pair<int, int> bucketCoords(Point2 p) const;

  Point2 origin_{};
  double bucket_m_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<Point2>> buckets_;
  std::vector<int> used_;
  std::size_t size_ = 0;
};

/// Mean shift with a flat kernel, seeded at every point (scikit-learn's MeanShift with
/// bin_seeding off): the distinct modes, each at least bandwidth from any mode of more support.
std::vector<Point2> meanShiftCentres(const std::vector<Point2>& points, double bandwidth_m);

class RrtExplorer : public Explorer {
 public:
  RrtExplorer(Footprint footprint, RrtOptions options, double information_radius_m,
              std::uint64_t seed);

  std::string_view name() const override { return "rrt"; }
  /// The filter merges frontier points closer than its bandwidth: a shorter frontier is one
  /// point at most, which the detectors may never sample.
  FrontierRule frontierRule() const override { return {options_.bandwidth_m}; }
  bool observe(const OccupancyGrid& map, const MapChange& change, Pose2 robot, double time_s,
               Profiler* profiler) override;
  Decision decide(const DecisionContext& context, Profiler* profiler) override;
  ExplorerPicture picture() const override { return picture_; }

  /// The current frontier points (raw detections since the last filter pass plus the
  /// surviving cluster centres): bounded by the filter.
  const std::vector<Point2>& points() const { return points_; }
  std::size_t globalTreeSize() const { return global_.size(); }

  /// How large the filter's work got: the bound the clustering keeps.
  struct Stats {
    std::size_t filter_passes = 0;
    std::size_t max_points_in = 0;    ///< most points one filter pass clustered
    std::size_t max_points_kept = 0;  ///< most centres one pass kept
    std::size_t detections = 0;       ///< frontier points the detectors yielded
  };
  const Stats& stats() const { return stats_; }

 private:
  // One sample of a detector; true when it yielded a frontier point.
  bool grow(RrtTree& tree, double eta_m, const OccupancyGrid& map);
  void filter(const OccupancyGrid& map);
  bool inflated(const OccupancyGrid& map, Point2 p) const;
  double finishGrace_s(const GridGeometry& g) const;

  Footprint footprint_;
  RrtOptions options_;
  double info_radius_m_;
  std::mt19937_64 rng_;
  RrtTree global_, local_;
  bool started_ = false;
  long ticks_done_ = 0;
  std::vector<Point2> points_;
  bool dirty_ = true;                // points or map changed since the last filter pass
  std::vector<std::uint8_t> known_;  // which cells are known, to notice new knowledge
  double last_news_t_ = 0.0;         // when a cell last became known
  double last_decision_t_ = 0.0;
  bool busy_ = false;               // driving to an assigned goal
  std::optional<Point2> assigned_;  // the point the robot was sent to (assigner.py)
  std::optional<Cell> goal_cell_;   // its standing goal
  bool had_candidates_ = true;
  StandingMap standing_;
  GoalBlacklist blacklist_;
  ExplorerPicture picture_;
  Stats stats_;
};

}  // namespace gvdx
