#pragma once
// The exploration methods by name, and their options as one config section.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gvdx/explore/classic_frontier_explorer.h"
#include "gvdx/explore/explorer.h"
#include "gvdx/explore/gvd/gvd_explorer.h"
#include "gvdx/explore/gvd/presets.h"
#include "gvdx/explore/rrt_explorer.h"
#include "gvdx/frontier/information_gain.h"

namespace gvdx {

/// The `explorer` section of the configuration: one subsection per method.
struct ExplorerConfig {
  GvdExplorerOptions gvd = gvdDefaultPreset();
  GvdExplorerOptions gvd_paper = gvdPaperPreset();  ///< method gvd-paper
  /// The radius of the information gain every method measures (unknownCellsInDisc) [m].
  double information_radius_m = kDefaultInformationRadiusM;
  ClassicFrontierOptions nearest;
  /// Nearest coordinated as Burgard et al. 2005 coordinate a team: path distances, and the
  /// utility of frontiers near other robots' goals reduced. Method nearest-team; alone, it is
  /// Nearest by path distance.
  ClassicFrontierOptions nearest_team = [] {
    ClassicFrontierOptions o;
    o.path_distance = true;
    o.team_reduction_m = 10.0;
    return o;
  }();
  /// Greedy keeps its goal until it is reached: re-ranking by gain whenever the target frontier
  /// is observed sends it back and forth between frontiers of similar gain.
  ClassicFrontierOptions greedy = [] {
    ClassicFrontierOptions o;
    o.replan_on_frontier_gone = false;
    return o;
  }();
  RrtOptions rrt;
  /// The paper's Nearest as an RRT-frontier method: rrt's detectors and filter, the assigner
  /// ranking by distance alone (info_multiplier 0). Method rrt-nearest.
  RrtOptions rrt_nearest = [] {
    RrtOptions o;
    o.info_multiplier = 0.0;
    return o;
  }();
  /// The paper's Greedy as an RRT-frontier method: the assigner ranking by gain alone (distance
  /// only breaks ties). Method rrt-greedy.
  RrtOptions rrt_greedy = [] {
    RrtOptions o;
    o.info_multiplier = 1e6;
    return o;
  }();
  MexploreOptions mexplore;
  /// explore_lite with its own cost weighting. Method mexplore-original.
  MexploreOptions mexplore_original = [] {
    MexploreOptions o;
    o.original_weighting = true;
    return o;
  }();
  void visit(OptionVisitor& v);
};

/// The method names gvdx knows, in the order the paper lists them plus mexplore.
const std::vector<std::string>& explorerNames();

/// The explorer a method name runs: a preset (gvd-paper) is its method (gvd) configured by the
/// preset's own config section; other names are themselves. result.json records both, as
/// `method` and `preset`.
std::string methodOfPreset(const std::string& name);

/// Throws InputError naming the known methods when method is unknown.
std::unique_ptr<Explorer> makeExplorer(const std::string& method, const ExplorerConfig& config,
                                       Footprint footprint, std::uint64_t seed);

}  // namespace gvdx
