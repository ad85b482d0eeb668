#include "gvdx/config/run_config.h"

namespace gvdx {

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
