#include "gvdx/ompl/informed_rrt.h"

#include <chrono>
#include <mutex>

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

namespace gvdx {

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
  if (samples < 1) throw InputError("Informed RRT*: samples must be >= 1");
  using Clock = std::chrono::steady_clock;
  // Start within the goal tolerance: solved without sampling (Informed RRT*'s prolate
  // hyperspheroid is degenerate when its foci coincide, and OMPL throws).
  const double tolerance = 0.5 * g.resolution();
  if (distance(start, goal) <= tolerance && g.contains(start) &&
      planner.traversable(g.cellOf(start)))
    return {true, {start, goal}, distance(start, goal), 0.0};
  namespace ob = ompl::base;
  namespace og = ompl::geometric;
  // OMPL's random generators take their seeds from one process-wide generator as they are
  // created (the planner's, the samplers'): reseeding it under a lock before each query makes
  // the query's numbers depend on its seed alone. setSeed after the first seeds were drawn only
  // logs an error (silenced here) and reseeds all the same.
  static std::mutex ompl_mutex;
  std::lock_guard lock(ompl_mutex);
  const auto t0 = Clock::now();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const auto ompl_seed = std::uint_fast32_t(seed & 0xffffffffu);
  ompl::RNG::setSeed(ompl_seed == 0 ? 1 : ompl_seed);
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
  ob::IterationTerminationCondition itc{unsigned(samples)};
  rrt->solve(ob::PlannerTerminationCondition(itc));
  RrtResult r;
  if (pdef->hasExactSolution()) {
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 0; i < path->getStateCount(); ++i) {
      const auto* v = path->getState(i)->as<ob::RealVectorStateSpace::StateType>();
      r.points.push_back({v->values[0], v->values[1]});
    }
    r.length_m = path->length();
    // OMPL stops within the goal tolerance (half a cell): finish at the goal itself, so that the
    // length compares with the other planners' (it would otherwise be up to half a cell short).
    const Point2 last = r.points.back();
    if (distance(last, goal) > 0.0 && planner.segmentClear(last, goal)) {
      r.length_m += distance(last, goal);
      r.points.push_back(goal);
    }
    r.success = true;
  }
  r.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return r;
#else
  (void)planner;
  (void)g;
  (void)start;
  (void)goal;
  (void)samples;
  (void)seed;
  throw InputError("Informed RRT*: this gvdx was built without OMPL (libompl-dev)");
#endif
}

}  // namespace gvdx
