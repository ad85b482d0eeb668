#pragma once
// The team policy (docs/multi-robot.md): robots sharing a map divide the GVD among them as a
// multi-source Dijkstra from every robot's position over the diagram would (GVP-MREP's
// partition): each frontier belongs to the robot with the shortest GVD path to it, and a frontier
// at a teammate's goal belongs to that teammate. Each robot then runs the paper's strategies over
// its own frontiers only. A robot whose region holds none takes work from the others' regions:
// every frontier that is no teammate's goal, ranked by its own strategies (its own path costs).

#include <span>

#include "gvdx/explore/explorer.h"
#include "gvdx/explore/gvd/candidate.h"
#include "gvdx/explore/gvd/options.h"

namespace gvdx {

/// Keeps in sets the candidates of the deciding robot's region (its path cost, cost_m, no more
/// than every teammate's); with none left in any set, those that are no teammate's goal.
void partitionSets(GvdCandidateSets& sets, const GvdScene& scene, std::span<const Teammate> team,
                   const TeamPartitionPolicy& policy);

}  // namespace gvdx
