#include "gvdx/explore/gvd/candidate_sets.h"

#include <cmath>
#include <limits>

#include "gvdx/explore/gvd/path_costs.h"
#include "gvdx/frontier/information_gain.h"

namespace gvdx {

std::vector<ExtractedFrontier> mergeExtractions(const std::vector<HeuristicFrontier>& local,
                                                const std::vector<HeuristicFrontier>& global,
                                                FrontierMemory& memory, double match_radius_m,
                                                bool local_strategies) {
  std::vector<ExtractedFrontier> out;
  for (const HeuristicFrontier& f : local) out.push_back({f, memory.nearest(f.position), true});
  for (const HeuristicFrontier& f : global) {
    bool shown = false;
    for (const HeuristicFrontier& l : local)
      shown = shown || withinDistance(l.position, f.position, match_radius_m);
    if (shown) continue;
    out.push_back({f, local_strategies ? memory.nearest(f.position) : -1, false});
  }
  std::vector<int> records;
  for (const ExtractedFrontier& e : out) records.push_back(e.record);
  memory.keepOnly(records);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].record = records[i];
  return out;
}

namespace {

bool hasGain(const GvdScene& scene, double gain_m2, const CandidateSetRules& rules) {
  const double res = scene.map.geometry().resolution();
  return gain_m2 > rules.min_gain_cells * res * res;  // else no gain: pruned (paper)
}

}  // namespace

GvdCandidateSets candidateSets(const GvdScene& scene,
                               const std::vector<ExtractedFrontier>& frontiers,
                               const std::vector<double>& path_costs_m,
                               const FrontierMemory& memory, double last_decision_s,
                               const CandidateSetRules& rules) {
  const auto within = [](double g, double limit) { return limit <= 0.0 || g <= limit; };
  GvdCandidateSets sets;
  for (std::size_t i = 0; i < frontiers.size(); ++i) {
    const ExtractedFrontier& e = frontiers[i];
    const double g = path_costs_m[i];
    if (!std::isfinite(g)) continue;  // not reachable on the GVD
    if (e.f.node >= 0 && e.f.radius_m < rules.min_node_radius_m) continue;  // cannot stand there
    if (scene.blocked.contains(scene.map, e.f.position)) continue;
    if (g == kFartherCost_m) {  // beyond both path limits: global, or no candidate at all
      sets.global.push_back({e.f, g, std::numeric_limits<double>::quiet_NaN(), e.record});
      continue;
    }
    const GvdCandidate c{e.f, g, unknownAreaInDisc(scene.map, e.f.look_at, rules.info_radius_m),
                         e.record};
    const bool is_new = e.record >= 0 && memory.firstSeen(std::size_t(e.record)) > last_decision_s;
    if (e.in_window && within(g, rules.realtime_max_path_m) && (is_new || !rules.realtime_new)) {
      sets.current.push_back(c);  // just extracted: > delta unknown cells, no pruning
      continue;
    }
    if (!hasGain(scene, c.gain_m2, rules)) continue;
    if (e.record >= 0 && within(g, rules.local_max_path_m))
      sets.local.push_back(c);
    else
      sets.global.push_back(c);
  }
  return sets;
}

void completeGlobalSet(const GvdScene& scene, std::vector<GvdCandidate>& global,
                       const std::vector<double>& deferred_costs_m,
                       const CandidateSetRules& rules) {
  std::size_t k = 0, kept = 0;
  for (GvdCandidate& c : global) {
    if (c.cost_m == kFartherCost_m) {
      c.cost_m = deferred_costs_m[k++];
      if (!std::isfinite(c.cost_m)) continue;  // not reachable on the GVD
      c.gain_m2 = unknownAreaInDisc(scene.map, c.f.look_at, rules.info_radius_m);
      if (!hasGain(scene, c.gain_m2, rules)) continue;
    }
    if (&global[kept] != &c) global[kept] = std::move(c);  // a self-move could empty it
    ++kept;
  }
  global.resize(kept);
}

}  // namespace gvdx
