#include "ompl_rrt.h"

#include "gvdx/common/error.h"

#ifdef GVDX_HAVE_OMPL
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#endif

namespace gvdx::cli {

bool haveOmpl() {
#ifdef GVDX_HAVE_OMPL
  return true;
#else
  return false;
#endif
}

RrtResult planInformedRrt(const GvdPlanner& planner, const GridGeometry& g, Point2 start,
                          Point2 goal, int samples, std::uint64_t seed) {
#ifdef GVDX_HAVE_OMPL
  // Start within the goal tolerance: solved without sampling (Informed RRT*'s prolate
  // hyperspheroid is degenerate when its foci coincide, and OMPL throws).
  const double tolerance = 0.5 * g.resolution();
  if (distance(start, goal) <= tolerance && g.contains(start) &&
      planner.traversable(g.cellOf(start)))
    return {true, {start, goal}, distance(start, goal)};
  namespace ob = ompl::base;
  namespace og = ompl::geometric;
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  static bool seeded = false;  // OMPL takes its seed once, before any sampler exists
  if (!seeded) {
    ompl::RNG::setSeed(std::uint_fast32_t(seed));
    seeded = true;
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, g.origin().x);
  bounds.setHigh(0, g.origin().x + g.widthMetres());
  bounds.setLow(1, g.origin().y);
  bounds.setHigh(1, g.origin().y + g.heightMetres());
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    const Point2 p{v->values[0], v->values[1]};
    return g.contains(p) && planner.traversable(g.cellOf(p));
  });
  const double extent = std::max(g.widthMetres(), g.heightMetres());
  si->setStateValidityCheckingResolution(0.5 * g.resolution() / std::max(extent, 1e-9));
  si->setup();
  ob::ScopedState<> s(space), t(space);
  s[0] = start.x;
  s[1] = start.y;
  t[0] = goal.x;
  t[1] = goal.y;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, t, tolerance);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  auto rrt = std::make_shared<og::InformedRRTstar>(si);
  rrt->setProblemDefinition(pdef);
  rrt->setup();
  ob::IterationTerminationCondition itc(unsigned(std::max(1, samples)));
  rrt->solve(ob::PlannerTerminationCondition(itc));
  RrtResult r;
  if (!pdef->hasExactSolution()) return r;
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  for (std::size_t i = 0; i < path->getStateCount(); ++i) {
    const auto* v = path->getState(i)->as<ob::RealVectorStateSpace::StateType>();
    r.points.push_back({v->values[0], v->values[1]});
  }
  r.length_m = path->length();
  r.success = true;
  return r;
#else
  (void)planner;
  (void)g;
  (void)start;
  (void)goal;
  (void)samples;
  (void)seed;
  throw InputError("--planner informed-rrt: this gvdx was built without OMPL (libompl-dev)");
#endif
}

}  // namespace gvdx::cli
