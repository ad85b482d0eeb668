#pragma once
// How much of a ground truth a robot can possibly map from a start: the upper bound on
// coverage that decides whether a run "could have reached 0.99".
//
// Coverage (docs/simulator.md) counts the ground-truth free cells 8-connected to the start.
// Some of them the robot can never map: cells behind gaps narrower than the planner lets it
// pass, pockets behind clutter, corners out of every line of sight. The bound is
//   standable: free cells with a goal's clearance (>= the inflation radius) that the robot
//              reaches from the start moving as the planner does (gvdx/grid/traversability.h:
//              8-connected through passable cells, a diagonal step with both side cells
//              passable);
//   observable: counted cells that are standable, or that a straight ray of at most
//              `sight_m` through free cells joins to a standable cell (360 rays a cell, half-
//              cell steps), since the laser sees them from there;
//   bound = observable / counted.
// A map "allows coverage >= 0.99" when bound >= 0.995 (a margin for the approximation).
// The soak's stuck rule allows for the plan's longest transit (longest_transit_m).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gvdx/config/run_config.h"
#include "gvdx/grid/geometry.h"
#include "gvdx/grid/occupancy_grid.h"
#include "gvdx/sim/navigation.h"
#include "gvdx/sim/robot.h"

namespace gvdx {

struct CoverageBound {
  std::size_t counted_cells = 0;     ///< what coverage divides by
  std::size_t standable_cells = 0;   ///< reachable cells the robot can stand on
  std::size_t observable_cells = 0;  ///< counted cells a laser can see from a standable cell
  double bound = 1.0;                ///< observable / counted
  /// The longest of the shortest paths through the cells the robot reaches (8-connected,
  /// diagonal steps sqrt(2) cells), by a double sweep: the farthest cell from any reached cell,
  /// then the farthest from that one. A lower bound on that diameter, exact on a tree of
  /// corridors (a perfect maze); what one transit through a fully mapped plan may cost [m].
  double longest_transit_m = 0.0;
  bool allows(double coverage = 0.99) const { return bound >= coverage + 0.005; }
  /// Whether a run that ends at known_coverage stopped short of what the map allows: more than
  /// kShortfallMargin below the bound. A "finished" that does is an early stop, whatever the
  /// method's own frontier rules say (a doorway's frontier shorter than its minimum frontier
  /// length, say): the explorer left reachable space that a laser could see.
  bool stoppedShort(double known_coverage) const {
    return known_coverage < bound - kShortfallMargin;
  }
  /// Wider than the bound's own approximation (ray steps, sight below the range) and the wall-
  /// side cells that range noise leaves unknown.
  static constexpr double kShortfallMargin = 0.02;
};

class World;

/// The ground-truth cells a robot reaches from start, moving as the planner does (8-connected
/// through passable cells, a diagonal step with both side cells passable), and those of them it
/// may stand on (a goal's clearance): 0/1 masks by cell index. world must have had
/// setCoverageStart(start) called: the search is seeded with the counted passable cells near the
/// start, which may itself lie within the inflation.
struct RobotReach {
  std::vector<std::uint8_t> reached, standable;
  std::size_t standable_cells = 0;
};
RobotReach robotReach(const World& world, Point2 start, const NavOptions& nav,
                      const RobotOptions& robot);

/// sight_m: the longest ray that counts (use somewhat less than the laser's range). The bound is
/// the ground truth's, whatever the sensor: a door the robot fits through is open to every run,
/// and a noisy map that closes it is the mapper's shortfall, not the map's limit.
CoverageBound coverageBound(const OccupancyGrid& truth, Point2 start, const NavOptions& nav,
                            const RobotOptions& robot, double sight_m);

/// Range noise, dropped returns or localization jitter.
bool noisySensor(const RunConfig& config);

/// The bound of a run with config: sight 0.9 of the laser's range, as the soak and `gvdx
/// explore` report it.
CoverageBound coverageBoundFor(const OccupancyGrid& truth, Point2 start, const RunConfig& config);

struct RunResult;
/// The bound rule of every run (`gvdx explore`, the bench, the soak): a "finished" that
/// stoppedShort() becomes an early stop, with stopped_below_bound set.
void judgeAgainstBound(RunResult& result, const CoverageBound& bound);

}  // namespace gvdx
