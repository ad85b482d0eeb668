#include "gvdx/sim/run_config.h"

namespace gvdx {

void SimOptions::visit(OptionVisitor& v) {
  v.field("dt_s", dt_s, "integration step [s]", {1e-4, 1.0});
  v.field("max_time_s", max_time_s, "time cap [simulated s]", kPositive);
  v.field("stuck_time_s", stuck_time_s, "stuck when nothing new was mapped for this long [s]",
          kPositive);
  v.field("curve_period_s", curve_period_s, "curves.csv sampling period [s]", kPositive);
  v.field("max_map_cells", max_map_cells, "refuse ground-truth maps with more cells than this",
          {1, 2'000'000'000});
}

void RunConfig::visit(OptionVisitor& v) {
  v.section("robot", robot, "the robot: a disc on a unicycle");
  v.section("laser", laser, "the simulated laser scanner");
  v.section("localization", localization, "the pose the mapper integrates each scan at");
  v.section("mapper", mapper, "log-odds occupancy mapping");
  v.section("nav", nav, "navigation (the move_base stand-in)");
  v.section("sim", sim, "the simulation loop");
  v.section("loop", loop, "when the explorer is asked for a decision (simulator and ROS node)");
  v.section("explorer", explorer, "exploration methods");
}

}  // namespace gvdx
