#pragma once
// The whole configuration tree of a run (`gvdx config`): the robot, its sensor, mapping,
// navigation, the simulation loop, the decision loop and the exploration methods.

#include "gvdx/common/options.h"
#include "gvdx/explore/decision_loop.h"
#include "gvdx/explore/registry.h"
#include "gvdx/sim/laser.h"
#include "gvdx/sim/localization.h"
#include "gvdx/sim/mapper.h"
#include "gvdx/sim/navigation.h"
#include "gvdx/sim/robot.h"

namespace gvdx {

struct SimOptions {
  double dt_s = 1.0 / 30.0;         ///< integration step; the laser fires every round(1/(rate dt))
  double max_time_s = 3600.0;       ///< time cap
  double stuck_time_s = 300.0;      ///< stuck when no cell became known for this long
  double curve_period_s = 1.0;      ///< curves.csv sampling
  int max_map_cells = 100'000'000;  ///< larger ground-truth maps are refused before loading
  void visit(OptionVisitor& v);
};

struct RunConfig final : Configurable {
  RobotOptions robot;
  LaserOptions laser;
  LocalizationOptions localization;
  MapperOptions mapper;
  NavOptions nav;
  SimOptions sim;
  DecisionLoopOptions loop;
  ExplorerConfig explorer;
  void visit(OptionVisitor& v) override;
  Footprint footprint() const {
    return {robot.radius_m, nav.inflationRadius(robot), nav.margin_lethal};
  }
};

}  // namespace gvdx
