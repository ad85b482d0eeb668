#pragma once
// The options of the simulated robot's parts (robot, laser, localization, mapper, navigation,
// simulation loop): plain data with documented defaults, each listing its fields once in
// visit(). They live below sim/ so that front ends that run no simulator (the ROS explorer node)
// read the whole configuration tree (run_config.h) without linking it.

#include <string>

#include "gvdx/common/options.h"

namespace gvdx {

struct RobotOptions {
  double radius_m = 0.18;        // Turtlebot2 (paper)
  double max_linear_mps = 0.3;   // (paper)
  double max_angular_rps = 2.0;  // (paper)
  void visit(OptionVisitor& v);
};

struct LaserOptions {
  double range_max_m = 10.0;    // (paper)
  double fov_deg = 270.0;       // (paper)
  int beams = 811;              // as a SICK TiM561 (the paper's sensor): 1/3 degree steps
  double rate_hz = 15.0;        // as the TiM561
  double range_min_m = 0.0;     ///< readings below this are invalid (the mapper skips them)
  double noise_stddev_m = 0.0;  ///< Gaussian range noise, the part that does not grow; 0 = off
  /// Gaussian range noise that grows with range, as data sheets give it (0.01: 1 % of range).
  double noise_range_fraction = 0.0;
  double dropout_rate = 0.0;  ///< share of returns lost at any incidence (dark surfaces)
  /// Extra share of returns lost at grazing incidence, scaled by 1 - cos(incidence angle).
  double glancing_dropout_rate = 0.0;
  /// How a beam with no return is reported: "infinity" (REP 117), "range_max" (drivers that
  /// clip), or "zero" (drivers that report an invalid reading below range_min).
  std::string no_return = "infinity";
  void visit(OptionVisitor& v);
  /// The range noise's standard deviation at range_m.
  double noiseStddev_m(double range_m) const {
    return noise_stddev_m + noise_range_fraction * range_m;
  }
  bool noisy() const { return noise_stddev_m > 0.0 || noise_range_fraction > 0.0; }
  bool dropsReturns() const { return dropout_rate > 0.0 || glancing_dropout_rate > 0.0; }
  /// The reading of a beam with no return.
  float noReturnReading() const;
  double angleMin() const;
  double angleIncrement() const;
};

struct LocalizationOptions {
  double jitter_m = 0.0;    ///< standard deviation of x and of y [m]; 0 = off
  double jitter_deg = 0.0;  ///< standard deviation of the heading [deg]; 0 = off
  /// SLAM drift and loop closures (docs/simulator.md, "Map corrections"): the mapper's pose
  /// drifts from the true one in proportion to the distance driven, at a rate drawn afresh
  /// after each correction; at seeded random times a loop closure snaps it back and the map
  /// becomes that of every scan at its true pose. Standard deviation of the drift rate of x and of y
  /// [m per m driven]; 0 = off.
  double drift_m_per_m = 0.0;
  double drift_deg_per_m = 0.0;  ///< standard deviation of the heading's drift rate [deg/m]
  /// Mean simulated time between loop closures [s] (exponentially distributed); used only
  /// while the pose drifts.
  double correction_interval_s = 60.0;
  void visit(OptionVisitor& v);
  bool jitters() const { return jitter_m > 0.0 || jitter_deg > 0.0; }
  bool drifts() const { return drift_m_per_m > 0.0 || drift_deg_per_m > 0.0; }
};

struct MapperOptions {
  double hit_logodds = 0.85;  // p = 0.7 per hit, as OctoMap
  /// What a hit adds instead when the laser's ranges are noisy (LaserOptions::noisy()): p = 0.65-,
  /// below the occupied threshold, so a cell the map does not hold free needs hits in two scans
  /// to be published occupied. With one, a single noisy reading in the free cell beside a door
  /// jamb closed a 0.4 m door to a 0.21 m robot (docs/simulator.md, "Mapping under noise").
  double noisy_hit_logodds = 0.6;
  double miss_logodds = -0.4;  // p = 0.4 per miss, as OctoMap
  double min_logodds = -2.0;   // clamp, so cells can change their mind
  double max_logodds = 3.5;
  double occupied_prob = 0.65;  // published occupied at or above (map_server's default)
  double free_prob = 0.35;      // published free at or below: two misses, a cell seen twice
  bool hysteresis = true;       // between the thresholds keep the last class (false: unknown)
  /// A cell some beams of a scan ended in counts as a hit in that scan when at least this share
  /// of the beams that reached it (ended in it or passed through) ended in it; 0: any hit.
  double scan_hit_share = 0.25;
  /// A beam with no return that has returns within this many beams on both sides lost its
  /// return (a dark or glancing surface): it clears only up to the nearer of those returns, not
  /// through the wall to the range limit. 0 (off): every no-return beam clears its whole range.
  /// Off by default: with a sensor that loses no returns it only hides what is seen through
  /// narrow gaps (mexplore on env-6 got stuck at 0.83 with it); the profiles of sensors that
  /// lose returns turn it on.
  int no_return_neighbours = 0;
  /// A beam with no return clears nothing from the first cell the map holds occupied on: a
  /// wall the map knows is where it lost its return, not a gap (false: it clears through). Off
  /// by default, as no_return_neighbours: with a sensor that loses no returns a beam without one
  /// passed only free cells, and stopping it at a cell mapped occupied changed 4 of 30 ideal
  /// soak runs.
  bool no_return_stops_at_walls = false;
  /// A reading below the scan's range_min, a driver's 0 for a lost return among them, is a beam
  /// with no return (as slam_gmapping reads it: range_max), not an invalid reading that carries
  /// nothing. Off by default; on in the profile of the LDS, whose driver reports 0: read as
  /// nothing, a scan cleared no open space farther than 3.5 m from anything, and gvd stopped
  /// short in the soak's halls (docs/reliability.md).
  bool short_reading_is_no_return = false;
  void visit(OptionVisitor& v);
  /// These options as the mapper of this laser uses them: noisy_hit_logodds as the hit's
  /// log-odds when its ranges are noisy.
  MapperOptions forLaser(const LaserOptions& laser) const {
    MapperOptions o = *this;
    if (laser.noisy()) o.hit_logodds = noisy_hit_logodds;
    return o;
  }
};

struct NavOptions {
  std::string planner = "astar";     ///< astar | dijkstra
  double inflation_margin_m = 0.1;   ///< added to the robot radius: no goal closer to a wall
  bool margin_lethal = false;        ///< the margin lethal too, not only a touching footprint
  double margin_cost_weight = 10.0;  ///< extra cost factor of a cell inside the margin
  double cost_decay_m = 0.5;         ///< beyond the inflation, extra cost fades over this
  double cost_weight = 3.0;          ///< extra cost factor right at the inflation edge
  double goal_tolerance_m = 0.3;
  double lookahead_m = 0.35;
  double rotate_in_place_rad = 0.7;  ///< heading errors above this turn on the spot
  double yaw_tolerance_rad = 0.2;    ///< goal heading reached within this
  double heading_gain = 2.5;         ///< turn rate per radian of heading error
  double progress_timeout_s = 20.0;  ///< fail a goal after this long without progress
  double progress_min_m = 0.1;       ///< how much closer counts as progress
  /// Fail a goal once this many replans have each made its path longer by at least
  /// longer_plan_min_m since the robot last came closer to it (0: off). A door that range noise
  /// closes as the robot nears it and opens as it drives away swaps the plan between the door
  /// and a detour, and the closest-approach check below allows minutes per goal there
  /// (docs/reliability.md, soak plans 82 and 111; on since 2026-12-22).
  int max_longer_plans = 3;
  double longer_plan_min_m = 2.0;
  /// Teams (docs/multi-robot.md): the robot waits rather than come closer than this to another
  /// robot's footprint [m], and plans around the others as they stand.
  double robot_gap_m = 0.15;
  /// A robot that has waited for another this long plans around it, as an obstacle; with no way
  /// around, its goal fails. Robot i waits (i + 1) times this, so that one of two robots facing
  /// each other in a corridor gives way first.
  double robot_wait_replan_s = 3.0;
  void visit(OptionVisitor& v);
  double inflationRadius(const RobotOptions& robot) const {
    return robot.radius_m + inflation_margin_m;
  }
};

struct SimOptions {
  double dt_s = 1.0 / 30.0;         ///< integration step; the laser fires every round(1/(rate dt))
  double max_time_s = 3600.0;       ///< time cap
  double stuck_time_s = 300.0;      ///< stuck when no cell became known for this long, or ...
  double stuck_transits = 2.0;      ///< ... for this many drives of width + height at full speed
  double curve_period_s = 1.0;      ///< curves.csv sampling
  int max_map_cells = 100'000'000;  ///< larger ground-truth maps are refused before loading
  /// Robots sharing one map (docs/multi-robot.md); robot 1 starts at the run's start, the others
  /// where team_starts puts them.
  int robots = 1;
  /// close: the others start around robot 1, each within a few metres; far: seeded reachable
  /// starts spread over the map (Explore-Bench's two variants).
  std::string team_starts = "close";
  void visit(OptionVisitor& v);
};

/// The stuck rule's limit: max(stuck_time_s, transits x transit_m / max_speed_mps) [s], the
/// longer of a fixed wait and `transits` drives of transit_m at full speed. The wait alone is
/// too short on large maps: a robot crossing known space to a far frontier maps nothing for a
/// long time (on a 100 m office, 85 m at 0.3 m/s took 440 s), and ending such a run `stuck`
/// is the rule's failure, not the explorer's.
double stuckLimitS(double stuck_time_s, double transits, double transit_m, double max_speed_mps);

}  // namespace gvdx
