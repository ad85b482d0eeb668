#include "gvdx/explore/registry.h"

#include "gvdx/common/error.h"

namespace gvdx {

void ExplorerConfig::visit(OptionVisitor& v) {
  v.field("information_radius_m", information_radius_m,
          "radius of the information gain (unknown cells in a disc) every method uses [m]",
          kPositive);
  v.section(
      "gvd", gvd,
      "gvdx's GVD-Exploration: the paper's pipeline plus the policies that help (method gvd)");
  v.section("gvd_paper", gvd_paper,
            "GVD-Exploration exactly as the paper describes it, every addition off (method "
            "gvd-paper)");
  v.section("nearest", nearest, "Nearest (Yamauchi 1997): closest frontier, Euclidean");
  v.section("nearest_team", nearest_team,
            "Nearest coordinated for teams (Burgard et al. 2005): path distance, utility reduced "
            "near other robots' goals (method nearest-team)");
  v.section("greedy", greedy, "Greedy (Moorehead et al. 2001): frontier of largest gain");
  v.section("rrt", rrt, "Multi-RRT (Umari and Mukhopadhyay 2017, rrt_exploration)");
  v.section("rrt_nearest", rrt_nearest,
            "the paper's Nearest as an RRT-frontier method: rrt ranking by distance alone (method "
            "rrt-nearest)");
  v.section("rrt_greedy", rrt_greedy,
            "the paper's Greedy as an RRT-frontier method: rrt ranking by gain alone (method "
            "rrt-greedy)");
  v.section("mexplore", mexplore, "explore_lite (m-explore): 3 distance - 1 size");
  v.section("mexplore_original", mexplore_original,
            "explore_lite with its code's weighting: the distance times the resolution twice "
            "(method mexplore-original)");
}

const std::vector<std::string>& explorerNames() {
  static const std::vector<std::string> names = {
      "gvd",        "gvd-paper", "nearest",           "greedy",      "rrt", "rrt-nearest",
      "rrt-greedy", "mexplore",  "mexplore-original", "nearest-team"};
  return names;
}

std::string methodOfPreset(const std::string& name) {
  if (name == "gvd-paper") return "gvd";
  if (name == "rrt-nearest" || name == "rrt-greedy") return "rrt";
  if (name == "mexplore-original") return "mexplore";
  if (name == "nearest-team") return "nearest";
  return name;
}

std::unique_ptr<Explorer> makeExplorer(const std::string& method, const ExplorerConfig& config,
                                       Footprint footprint, std::uint64_t seed) {
  if (method == "gvd")
    return std::make_unique<GvdExplorer>(footprint, config.gvd, seed, "gvd",
                                         config.information_radius_m);
  if (method == "gvd-paper")
    return std::make_unique<GvdExplorer>(footprint, config.gvd_paper, seed, "gvd-paper",
                                         config.information_radius_m);
  if (method == "nearest")
    return std::make_unique<ClassicFrontierExplorer>("nearest", footprint, config.nearest,
                                                     nearestFrontierCost);
  if (method == "nearest-team")
    return std::make_unique<ClassicFrontierExplorer>("nearest-team", footprint, config.nearest_team,
                                                     nearestFrontierCost);
  if (method == "greedy")
    return std::make_unique<ClassicFrontierExplorer>(
        "greedy", footprint, config.greedy, greedyFrontierCost(config.information_radius_m));
  if (method == "rrt")
    return std::make_unique<RrtExplorer>(footprint, config.rrt, config.information_radius_m, seed);
  if (method == "rrt-nearest")
    return std::make_unique<RrtExplorer>(footprint, config.rrt_nearest, config.information_radius_m,
                                         seed);
  if (method == "rrt-greedy")
    return std::make_unique<RrtExplorer>(footprint, config.rrt_greedy, config.information_radius_m,
                                         seed);
  if (method == "mexplore")
    return std::make_unique<ClassicFrontierExplorer>(
        "mexplore", footprint, config.mexplore.classic,
        mexploreFrontierCost(config.mexplore.potential_scale, config.mexplore.gain_scale,
                             config.mexplore.original_weighting));
  if (method == "mexplore-original")
    return std::make_unique<ClassicFrontierExplorer>(
        "mexplore-original", footprint, config.mexplore_original.classic,
        mexploreFrontierCost(config.mexplore_original.potential_scale,
                             config.mexplore_original.gain_scale,
                             config.mexplore_original.original_weighting));
  std::string known;
  for (const auto& n : explorerNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown method '" + method + "' (known: " + known + ")");
}

}  // namespace gvdx
