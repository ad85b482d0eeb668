#pragma once
// The whole configuration tree of a run (`gvdx config`): the robot, its sensor, mapping,
// navigation, the simulation loop, the decision loop and the exploration methods.

#include "gvdx/common/options.h"
#include "gvdx/config/sim_options.h"
#include "gvdx/explore/decision_loop.h"
#include "gvdx/explore/registry.h"

namespace gvdx {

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
