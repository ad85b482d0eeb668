#include "gvdx/config/sim_options.h"

#include <algorithm>
#include <limits>
#include <numbers>

namespace gvdx {

void RobotOptions::visit(OptionVisitor& v) {
  v.field("radius_m", radius_m, "footprint disc radius [m]", {0.01, 5.0});
  v.field("max_linear_mps", max_linear_mps, "speed limit [m/s]", {0.01, 10.0});
  v.field("max_angular_rps", max_angular_rps, "turn-rate limit [rad/s]", {0.01, 20.0});
}

void LaserOptions::visit(OptionVisitor& v) {
  v.field("range_max_m", range_max_m, "maximum range [m] (paper: 10)", kPositive);
  v.field("fov_deg", fov_deg, "field of view [deg] (paper: 270)", {1.0, 360.0});
  v.field("beams", beams, "beams per scan", {1, 100000});
  v.field("rate_hz", rate_hz, "scans per second", {0.1, 1000.0});
  v.field("range_min_m", range_min_m, "readings below this are invalid [m]", kNonNegative);
  v.field("noise_stddev_m", noise_stddev_m, "Gaussian range noise, the constant part, 0 = off [m]",
          kNonNegative);
  v.field("noise_range_fraction", noise_range_fraction,
          "Gaussian range noise that grows with range, as a share of it (0.01: 1 % of range)",
          {0.0, 1.0});
  v.field("dropout_rate", dropout_rate, "share of returns lost at any incidence", {0.0, 1.0});
  v.field("glancing_dropout_rate", glancing_dropout_rate,
          "extra share of returns lost at grazing incidence, scaled by 1 - cos(incidence)",
          {0.0, 1.0});
  v.field("no_return", no_return, "how a beam with no return is reported",
          {"infinity", "range_max", "zero"});
}

float LaserOptions::noReturnReading() const {
  if (no_return == "range_max") return float(range_max_m);
  if (no_return == "zero") return 0.0f;
  return std::numeric_limits<float>::infinity();
}

double LaserOptions::angleMin() const {
  return -0.5 * fov_deg * std::numbers::pi / 180.0;
}

double LaserOptions::angleIncrement() const {
  return beams > 1 ? fov_deg * std::numbers::pi / 180.0 / double(beams - 1) : 0.0;
}

void LocalizationOptions::visit(OptionVisitor& v) {
  v.field("jitter_m", jitter_m, "per-scan Gaussian error of the mapper's x and y, 0 = off [m]",
          {0.0, 10.0});
  v.field("jitter_deg", jitter_deg,
          "per-scan Gaussian error of the mapper's heading, 0 = off [deg]", {0.0, 90.0});
  v.field("drift_m_per_m", drift_m_per_m, "SLAM drift of x and y, rate's SD, 0 = off [m/m]",
          {0.0, 0.2});
  v.field("drift_deg_per_m", drift_deg_per_m, "SLAM drift of the heading, rate's SD [deg/m]",
          {0.0, 5.0});
  v.field("correction_interval_s", correction_interval_s, "mean time between loop closures [s]",
          {1.0, 1e6});
}

void MapperOptions::visit(OptionVisitor& v) {
  v.field("hit_logodds", hit_logodds, "log-odds added by a hit", {0.01, 10.0});
  v.field("noisy_hit_logodds", noisy_hit_logodds,
          "log-odds added by a hit when the laser's ranges are noisy (laser.noise_stddev_m or "
          "noise_range_fraction above 0)",
          {0.01, 10.0});
  v.field("miss_logodds", miss_logodds, "log-odds added by a miss", {-10.0, -0.01});
  v.field("min_logodds", min_logodds, "lower clamp", {-20.0, -0.01});
  v.field("max_logodds", max_logodds, "upper clamp", {0.01, 20.0});
  v.field("occupied_prob", occupied_prob, "published occupied at or above", {0.5, 0.999});
  v.field("free_prob", free_prob, "published free at or below", {0.001, 0.5});
  v.field("scan_hit_share", scan_hit_share,
          "a cell some beams of a scan ended in counts that scan as a hit when at least this share "
          "of the beams that reached it ended in it (0: any hit)",
          {0.0, 1.0});
  v.field("no_return_neighbours", no_return_neighbours,
          "a beam with no return between returns this many beams away on both sides clears only "
          "up to the nearer of them (0: the whole range)",
          {0, 100});
  v.field("no_return_stops_at_walls", no_return_stops_at_walls,
          "a beam with no return clears nothing from the first cell the map holds occupied on");
  v.field("short_reading_is_no_return", short_reading_is_no_return,
          "a reading below range_min (a driver's 0 for a lost return) is a beam with no return, "
          "as slam_gmapping reads it (false: it carries nothing)");
  v.field("hysteresis", hysteresis,
          "a cell between the thresholds keeps its last published class (false: unknown)");
}

void NavOptions::visit(OptionVisitor& v) {
  v.field("planner", planner, "global planner", {"astar", "dijkstra"});
  v.field("inflation_margin_m", inflation_margin_m,
          "added to the robot radius: no goal closer to an obstacle, and passing closer costs "
          "margin_cost_weight [m]",
          kNonNegative);
  v.field("margin_lethal", margin_lethal,
          "the margin is lethal too (no squeezing through gaps the footprint fits, except when "
          "leaving the start)");
  v.field("margin_cost_weight", margin_cost_weight,
          "extra cost factor of a cell inside the margin (the footprint clear of it)",
          kNonNegative);
  v.field("cost_decay_m", cost_decay_m, "extra cost fades to zero over this distance [m]",
          kNonNegative);
  v.field("cost_weight", cost_weight, "extra cost factor at the inflation edge", kNonNegative);
  v.field("goal_tolerance_m", goal_tolerance_m, "a goal this close counts as reached [m]",
          kPositive);
  v.field("lookahead_m", lookahead_m, "path follower lookahead [m]", kPositive);
  v.field("rotate_in_place_rad", rotate_in_place_rad, "turn on the spot above this heading error",
          {0.05, 3.2});
  v.field("yaw_tolerance_rad", yaw_tolerance_rad, "goal heading reached within this [rad]",
          {0.01, 3.2});
  v.field("heading_gain", heading_gain, "turn rate per radian of heading error", kPositive);
  v.field("progress_timeout_s", progress_timeout_s, "fail a goal after this long without progress",
          kPositive);
  v.field("progress_min_m", progress_min_m, "getting this much closer counts as progress",
          kPositive);
  v.field("max_longer_plans", max_longer_plans,
          "fail a goal once this many replans lengthened its path by longer_plan_min_m without "
          "the robot coming closer (0: off)",
          {0, 1000000});
  v.field("longer_plan_min_m", longer_plan_min_m,
          "a replan that lengthens the path by this much counts for max_longer_plans [m]",
          kPositive);
  v.field("robot_gap_m", robot_gap_m,
          "teams: wait rather than come closer than this to another robot [m]", kPositive);
  v.field("robot_wait_replan_s", robot_wait_replan_s,
          "teams: after waiting this long for another robot (robot i: i + 1 times), plan around it",
          kPositive);
}

void SimOptions::visit(OptionVisitor& v) {
  v.field("dt_s", dt_s, "integration step [s]", {1e-4, 1.0});
  v.field("max_time_s", max_time_s, "time cap [simulated s]", kPositive);
  v.field("stuck_time_s", stuck_time_s, "stuck when nothing new was mapped for this long [s]",
          kPositive);
  v.field("stuck_transits", stuck_transits,
          "or, if longer, for this many drives of the map's width + height at full speed (0: off)",
          {0.0, 1000.0});
  v.field("curve_period_s", curve_period_s, "curves.csv sampling period [s]", kPositive);
  v.field("max_map_cells", max_map_cells, "refuse ground-truth maps with more cells than this",
          {1, 2'000'000'000});
  v.field("robots", robots, "robots sharing one map (docs/multi-robot.md)", {1, 8});
  v.field("team_starts", team_starts,
          "where robots 2..k start: close (around robot 1) or far (spread over the map)",
          {"close", "far"});
}

double stuckLimitS(double stuck_time_s, double transits, double transit_m, double max_speed_mps) {
  return std::max(stuck_time_s, transits * transit_m / max_speed_mps);
}

}  // namespace gvdx
