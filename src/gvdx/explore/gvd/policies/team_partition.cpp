#include "gvdx/explore/gvd/policies/team_partition.h"

#include <algorithm>
#include <limits>

#include "gvdx/explore/gvd/path_costs.h"

namespace gvdx {

namespace {

template <class Keep>
void keepIf(GvdCandidateSets& sets, Keep&& keep) {
  for (auto* set : {&sets.current, &sets.local, &sets.global})
    std::erase_if(*set, [&](const GvdCandidate& c) { return !keep(c); });
}

bool empty(const GvdCandidateSets& s) {
  return s.current.empty() && s.local.empty() && s.global.empty();
}

}  // namespace

void partitionSets(GvdCandidateSets& sets, const GvdScene& scene, std::span<const Teammate> team,
                   const TeamPartitionPolicy& policy) {
  if (team.empty()) return;
  std::vector<const GvdCandidate*> all;
  for (const auto* set : {&sets.current, &sets.local, &sets.global})
    for (const GvdCandidate& c : *set) all.push_back(&c);
  std::vector<HeuristicFrontier> frontiers;
  for (const GvdCandidate* c : all) frontiers.push_back(c->f);
  // The nearest teammate by GVD path, for every candidate (one Dijkstra per teammate: the
  // multi-source search, source by source).
  std::vector<double> teammate_cost_m(all.size(), std::numeric_limits<double>::infinity());
  for (const Teammate& t : team) {
    const std::vector<double> cost =
        gvdPathCosts(scene.gvd, scene.footprint, t.position, frontiers);
    for (std::size_t k = 0; k < all.size(); ++k)
      teammate_cost_m[k] = std::min(teammate_cost_m[k], cost[k]);
  }
  auto teammatesGoal = [&](const GvdCandidate& c) {
    return std::any_of(team.begin(), team.end(), [&](const Teammate& t) {
      return t.goal && distance(*t.goal, c.f.position) <= policy.goal_radius_m;
    });
  };
  std::vector<std::uint8_t> mine(all.size());
  for (std::size_t k = 0; k < all.size(); ++k)
    mine[k] = all[k]->cost_m <= teammate_cost_m[k] && !teammatesGoal(*all[k]);
  GvdCandidateSets own = sets;
  std::size_t k = 0;
  keepIf(own, [&](const GvdCandidate&) { return mine[k++] != 0; });
  if (!empty(own)) {
    sets = std::move(own);
    return;
  }
  keepIf(sets, [&](const GvdCandidate& c) { return !teammatesGoal(c); });
}

}  // namespace gvdx
