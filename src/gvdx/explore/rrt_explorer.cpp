#include "gvdx/explore/rrt_explorer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <unordered_map>

#include "gvdx/frontier/information_gain.h"
#include "gvdx/grid/footprint.h"
#include "gvdx/grid/ray.h"

namespace gvdx {

void RrtOptions::visit(OptionVisitor& v) {
  v.field("global_eta_m", global_eta_m, "global RRT detector's growth step [m]", kPositive);
  v.field("local_eta_m", local_eta_m, "local RRT detector's growth step [m]", kPositive);
  v.field("tick_rate_hz", tick_rate_hz, "samples per detector per simulated second", {1e-3, 1e5});
  v.field("bandwidth_m", bandwidth_m, "mean-shift bandwidth of the filter [m]", kPositive);
  v.field("min_gain_m2", min_gain_m2,
          "filter: drop points with less unknown area within half the information radius [m^2]",
          kNonNegative);
  v.field("info_multiplier", info_multiplier, "assigner: weight of the information gain [1/m]",
          kNonNegative);
  v.field("hysteresis_radius_m", hysteresis_radius_m,
          "assigner: points this close to the robot get the hysteresis gain [m]", kNonNegative);
  v.field("hysteresis_gain", hysteresis_gain, "assigner: gain multiplier near the robot",
          {1.0, 1e6});
  v.field("reassign_period_s", reassign_period_s,
          "revisit the assignment this often while driving [s] (0: on arrival only)", kNonNegative);
  v.field("switch_margin", switch_margin,
          "while driving, revenue another point needs over the assigned one to take over",
          kNonNegative);
  v.field("finish_samples_per_m2", finish_samples_per_m2,
          "finished when no assignable point turned up while each detector drew this many "
          "samples per square metre of the map since it last grew [1/m^2]",
          kNonNegative);
  v.field("finish_grace_s", finish_grace_s,
          "the finish rule waits at least this long after the map last grew [s]", kNonNegative);
  v.field("goal_search_radius_m", goal_search_radius_m,
          "how far from a frontier point its standing goal may be [m]", kPositive);
  v.field("blacklist_radius_m", blacklist_radius_m, "a failed goal blocks goals this close [m]",
          kPositive);
  v.field("blacklist_strikes", blacklist_strikes,
          "failures at one place before it is given up for good", {1, 1000});
  v.field("max_points", max_points, "raw frontier points that trigger a filter pass at once",
          {1, 1e7});
}

// ---------------------------------------------------------------------------------------------
// RrtTree

std::pair<int, int> RrtTree::bucketCoords(Point2 p) const {
  const int bx = std::clamp(int(std::floor((p.x - origin_.x) / bucket_m_)), 0, nx_ - 1);
  const int by = std::clamp(int(std::floor((p.y - origin_.y) / bucket_m_)), 0, ny_ - 1);
  return {bx, by};
}

void RrtTree::reset(const GridGeometry& g, Point2 root, double bucket_m) {
  const int nx = std::max(1, int(std::ceil(g.widthMetres() / bucket_m)));
  const int ny = std::max(1, int(std::ceil(g.heightMetres() / bucket_m)));
  if (nx != nx_ || ny != ny_ || bucket_m != bucket_m_ || !(g.origin() == origin_)) {
    buckets_.assign(std::size_t(nx) * std::size_t(ny), {});
    used_.clear();
  }
  for (int b : used_) buckets_[std::size_t(b)].clear();
  used_.clear();
  origin_ = g.origin();
  bucket_m_ = bucket_m;
  nx_ = nx;
  ny_ = ny;
  size_ = 0;
  add(root);
}

void RrtTree::add(Point2 p) {
  const auto [bx, by] = bucketCoords(p);
  auto& b = buckets_[std::size_t(bucketOf(bx, by))];
  if (b.empty()) used_.push_back(bucketOf(bx, by));
  b.push_back(p);
  ++size_;
}

Point2 RrtTree::nearest(Point2 p) const {
  const auto [cx, cy] = bucketCoords(p);
  double best2 = std::numeric_limits<double>::infinity();
  Point2 best{};
  const int max_ring = std::max(nx_, ny_);
  for (int ring = 0; ring <= max_ring; ++ring) {
    for (int by = cy - ring; by <= cy + ring; ++by) {
      if (by < 0 || by >= ny_) continue;
      const bool edge_row = by == cy - ring || by == cy + ring;
      for (int bx = cx - ring; bx <= cx + ring; bx += edge_row ? 1 : 2 * ring) {
        if (bx >= 0 && bx < nx_)
          for (const Point2& q : buckets_[std::size_t(bucketOf(bx, by))]) {
            const double dx = q.x - p.x, dy = q.y - p.y, d2 = dx * dx + dy * dy;
            if (d2 < best2) {
              best2 = d2;
              best = q;
            }
          }
        if (ring == 0) break;
      }
    }
    // Every vertex in ring + 1 or beyond lies at least ring buckets away from p.
    const double reach = double(ring) * bucket_m_;
    if (best2 <= reach * reach) break;
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Mean shift

std::vector<Point2> meanShiftCentres(const std::vector<Point2>& points, double bw) {
  if (points.size() <= 1) return points;
  // Bucket the points by bandwidth so that a neighbourhood query looks at 3 x 3 buckets.
  auto key = [bw](Point2 p) {
    return std::pair<long, long>{long(std::floor(p.x / bw)), long(std::floor(p.y / bw))};
  };
  struct Hash {
    std::size_t operator()(const std::pair<long, long>& k) const {
      return std::hash<long>()(k.first * 73856093L ^ k.second * 19349663L);
    }
  };
  std::unordered_map<std::pair<long, long>, std::vector<Point2>, Hash> buckets;
  for (Point2 p : points) buckets[key(p)].push_back(p);
  const double bw2 = bw * bw;
  auto within = [&](Point2 x, auto&& visit) {
    const auto [kx, ky] = key(x);
    for (long dy = -1; dy <= 1; ++dy)
      for (long dx = -1; dx <= 1; ++dx) {
        auto it = buckets.find({kx + dx, ky + dy});
        if (it == buckets.end()) continue;
        for (Point2 q : it->second)
          if ((q.x - x.x) * (q.x - x.x) + (q.y - x.y) * (q.y - x.y) <= bw2) visit(q);
      }
  };

  // Climb from every point to its mode (scikit-learn: stop when the shift is <= 1e-3 bandwidth
  // or after 300 iterations; a mode's support is the points within bandwidth of it).
  struct Mode {
    Point2 p;
    int support;
  };
  std::vector<Mode> modes;
  modes.reserve(points.size());
  for (Point2 seed : points) {
    Point2 x = seed;
    int support = 0;
    for (int it = 0; it < 300; ++it) {
      Point2 sum{};
      int n = 0;
      within(x, [&](Point2 q) {
        sum = sum + q;
        ++n;
      });
      if (n == 0) break;
      const Point2 mean = (1.0 / n) * sum;
      support = n;
      const bool converged = distance(mean, x) <= 1e-3 * bw;
      x = mean;
      if (converged) break;
    }
    if (support > 0) modes.push_back({x, support});
  }
  // Most supported first (ties by coordinates, as scikit-learn sorts), then drop every mode
  // within bandwidth of one already kept.
  std::sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) {
    return std::tie(a.support, a.p.x, a.p.y) > std::tie(b.support, b.p.x, b.p.y);
  });
  std::vector<Point2> centres;
  for (const Mode& m : modes) {
    bool near_kept = false;
    for (Point2 c : centres)
      if ((c.x - m.p.x) * (c.x - m.p.x) + (c.y - m.p.y) * (c.y - m.p.y) <= bw2) {
        near_kept = true;
        break;
      }
    if (!near_kept) centres.push_back(m.p);
  }
  return centres;
}

// ---------------------------------------------------------------------------------------------
// RrtExplorer

namespace {
constexpr double kTreeBucketM = 0.5;
}

RrtExplorer::RrtExplorer(Footprint footprint, RrtOptions options, double information_radius_m,
                         std::uint64_t seed)
    : footprint_(footprint),
      options_(options),
      info_radius_m_(information_radius_m),
      rng_(seed),
      blacklist_(options.blacklist_radius_m, options.blacklist_strikes) {}

bool RrtExplorer::grow(RrtTree& tree, double eta_m, const OccupancyGrid& map) {
  const GridGeometry& g = map.geometry();
  std::uniform_real_distribution<double> ux(g.origin().x, g.origin().x + g.widthMetres());
  std::uniform_real_distribution<double> uy(g.origin().y, g.origin().y + g.heightMetres());
  const Point2 rand{ux(rng_), uy(rng_)};
  const Point2 near = tree.nearest(rand);
  const double len = distance(near, rand);
  if (len < 1e-9) return false;
  const Point2 dir = (1.0 / len) * (rand - near);
  const Point2 next = len <= eta_m ? rand : near + eta_m * dir;
  // Steering check, cell by cell along the edge on the current map: the first cell that is not
  // free decides (the vertex's own cell is skipped, as the original steps away from it first).
  const Cell start_cell = g.cellOf(near);
  enum class Outcome { kFree, kObstacle, kUnknown } outcome = Outcome::kFree;
  Cell hit{};
  traverseRay(g.toGrid(near), dir, std::min(len, eta_m) / g.resolution(), [&](Cell c, double) {
    if (c == start_cell) return true;
    if (!g.contains(c) || map.isOccupied(c)) {
      outcome = Outcome::kObstacle;
      return false;
    }
    if (map.isUnknown(c)) {
      outcome = Outcome::kUnknown;
      hit = c;
      return false;
    }
    return true;
  });
  if (outcome == Outcome::kObstacle) return false;
  if (outcome == Outcome::kUnknown) {
    points_.push_back(g.centerOf(hit));
    ++stats_.detections;
    return true;
  }
  tree.add(next);
  return false;
}

bool RrtExplorer::observe(const OccupancyGrid& map, const MapChange& change, Pose2 robot,
                          double time_s, Profiler* profiler) {
  const GridGeometry& g = map.geometry();
  const long ticks_now = long(std::floor(time_s * options_.tick_rate_hz + 1e-9));
  if (!started_ || change.geometry_changed || known_.size() != g.cellCount()) {
    global_.reset(g, robot.position(), kTreeBucketM);
    local_.reset(g, robot.position(), kTreeBucketM);
    points_.clear();
    known_.assign(g.cellCount(), 0);
    for (std::size_t i = 0; i < known_.size(); ++i) known_[i] = map[i] >= 0;
    ticks_done_ = ticks_now;
    last_news_t_ = time_s;
    started_ = true;
    dirty_ = true;
  } else {
    auto note = [&](std::size_t i) {
      dirty_ = true;
      // News is a cell known for the first time: cells that noise flips back and forth
      // between unknown and known must not keep postponing the end.
      if (!map.isUnknown(g.cellAt(i)) && !known_[i]) {
        last_news_t_ = time_s;
        known_[i] = 1;
      }
    };
    if (change.cells) {
      for (std::size_t i : *change.cells) note(i);
    } else {
      const CellBox b = change.box.clippedTo(g);
      for (int y = b.y0; y < b.y1; ++y)
        for (int x = b.x0; x < b.x1; ++x) note(g.index({x, y}));
    }
  }
  {
    ScopedStage stage(profiler, "detectors");
    for (; ticks_done_ < ticks_now; ++ticks_done_) {
      if (grow(global_, options_.global_eta_m, map)) dirty_ = true;
      if (grow(local_, options_.local_eta_m, map)) {
        dirty_ = true;
        local_.reset(g, robot.position(), kTreeBucketM);  // re-rooted at the robot
      }
    }
  }
  if (points_.size() > std::size_t(options_.max_points)) {
    ScopedStage stage(profiler, "frontiers");
    filter(map);
  }
  return busy_ && options_.reassign_period_s > 0.0 &&
         time_s - last_decision_t_ >= options_.reassign_period_s;
}

// filter.py drops points where the global costmap exceeds 70 of 100: the lethal and inscribed
// zone plus a few centimetres of inflation decay. Here: any occupied cell within the robot's
// radius (the inscribed zone); the whole inflation radius would also drop the points in the
// middle of a 0.9 m doorway, the only ones that lead through it.
bool RrtExplorer::inflated(const OccupancyGrid& map, Point2 p) const {
  const GridGeometry& g = map.geometry();
  return discOverlaps(g, p, footprint_.radius_m,
                      [&](Cell c) { return !g.contains(c) || map.isOccupied(c); });
}

// The detectors draw tick_rate_hz samples per second each over the whole map.
double RrtExplorer::finishGrace_s(const GridGeometry& g) const {
  const double samples = options_.finish_samples_per_m2 * g.widthMetres() * g.heightMetres();
  return std::max(options_.finish_grace_s, samples / options_.tick_rate_hz);
}

void RrtExplorer::filter(const OccupancyGrid& map) {
  ++stats_.filter_passes;
  stats_.max_points_in = std::max(stats_.max_points_in, points_.size());
  std::vector<Point2> centres = meanShiftCentres(points_, options_.bandwidth_m);
  points_.clear();
  for (Point2 c : centres)
    if (!inflated(map, c) &&
        unknownAreaInDisc(map, c, 0.5 * info_radius_m_) >= options_.min_gain_m2)
      points_.push_back(c);
  stats_.max_points_kept = std::max(stats_.max_points_kept, points_.size());
}

Decision RrtExplorer::decide(const DecisionContext& context, Profiler* profiler) {
  const OccupancyGrid& map = context.map;
  const GridGeometry& g = map.geometry();
  const double now = context.time_s;
  const Point2 robot = context.robot.position();
  last_decision_t_ = now;
  const bool arrived = context.reason == DecisionReason::kGoalReached ||
                       context.reason == DecisionReason::kGoalFailed;
  // A goal that was reached without clearing its point, or failed, is not chosen again until
  // the map around it changes (GoalBlacklist); once per goal sent.
  if (arrived && busy_ && goal_cell_ && context.previous_goal &&
      g.cellOf(*context.previous_goal) == *goal_cell_)
    blacklist_.add(map, *context.previous_goal);
  if (context.reason != DecisionReason::kRequested) {
    busy_ = false;
    goal_cell_.reset();
  }
  if (!assigned_) assigned_ = robot;  // assigner.py first sends the robot to where it stands

  const bool fresh = dirty_ || had_candidates_;
  if (dirty_) {
    ScopedStage stage(profiler, "frontiers");
    filter(map);
    dirty_ = false;
  }

  struct Candidate {
    Point2 point;
    Cell goal;
    double revenue;
  };
  std::optional<Candidate> best, retry, current;
  if (fresh) {
    ScopedStage stage(profiler, "assignment");
    standing_.compute(map, footprint_, robot);
    const int max_steps = std::max(1, int(options_.goal_search_radius_m / g.resolution()));
    const double cell_area = g.resolution() * g.resolution();
    picture_ = {};
    for (Point2 p : points_) {
      const auto goal = standing_.nearest(map, {g.cellOf(p)}, max_steps, true);
      if (!goal) continue;
      const bool blacklisted = blacklist_.contains(map, g.centerOf(*goal));
      if (blacklisted && blacklist_.permanentlyContains(g.centerOf(*goal))) continue;
      if (!blacklisted) picture_.global_frontiers.push_back(p);
      const double full = unknownAreaInDisc(map, p, info_radius_m_);
      // assigner.py's discount: the unknown area this point shares with the assigned one.
      double gain = full - cell_area * unknownCellsInBothDiscs(map, p, *assigned_, info_radius_m_);
      // With a team, as assigner.py does for every robot: the area shared with their goals.
      for (const Teammate& t : context.team)
        if (t.goal) gain -= cell_area * unknownCellsInBothDiscs(map, p, *t.goal, info_radius_m_);
      const double cost = distance(robot, p);
      if (cost <= options_.hysteresis_radius_m) gain *= options_.hysteresis_gain;
      if (busy_ && distance(p, *assigned_) < options_.hysteresis_radius_m)
        gain = full * options_.hysteresis_gain;
      const double revenue = options_.info_multiplier * gain - cost;
      auto& slot = blacklisted ? retry : best;
      if (!slot || revenue > slot->revenue) slot = Candidate{p, *goal, revenue};
      // The assigned point as this pass's clustering placed it (its nearest centre).
      if (busy_ && !blacklisted && distance(p, *assigned_) <= options_.bandwidth_m &&
          (!current || distance(p, *assigned_) < distance(current->point, *assigned_)))
        current = Candidate{p, *goal, revenue};
    }
    if (best && current && best->revenue < current->revenue + options_.switch_margin)
      best = current;
    // Blacklisted goals not yet given up for good are retried only when nothing else is left
    // (as the classic frontier explorers do).
    if (!best) best = retry;
  }
  had_candidates_ = best.has_value();
  if (!best) {
    if (!busy_ && now - last_news_t_ >= finishGrace_s(g)) return Decision::finished();
    return Decision::keepGoal();  // keep driving, or stand and let the detectors search
  }
  if (busy_ && goal_cell_ && *goal_cell_ == best->goal) return Decision::keepGoal();
  busy_ = true;
  assigned_ = best->point;
  goal_cell_ = best->goal;
  const Point2 goal_m = g.centerOf(best->goal);
  return Decision::goTo(goal_m, headingTowards(goal_m, best->point), "rrt");
}

}  // namespace gvdx
