#include "gvdx/explore/registry.h"

#include "gvdx/common/error.h"

namespace gvdx {

void ExplorerConfig::visit(OptionVisitor& v) {
  v.section("gvd", gvd,
            "GVD-Exploration (Chen et al.): GVD frontiers, three strategies, ant-colony TSP");
  v.section("nearest", nearest, "Nearest (Yamauchi 1997): closest frontier, Euclidean");
}

const std::vector<std::string>& explorerNames() {
  static const std::vector<std::string> names = {"gvd", "nearest"};
  return names;
}

std::unique_ptr<Explorer> makeExplorer(const std::string& method, const ExplorerConfig& config,
                                       Footprint footprint, std::uint64_t seed) {
  if (method == "gvd") return std::make_unique<GvdExplorer>(footprint, config.gvd, seed);
  if (method == "nearest")
    return std::make_unique<ClassicFrontierExplorer>("nearest", footprint, config.nearest,
                                                     nearestFrontierCost);
  std::string known;
  for (const auto& n : explorerNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown method '" + method + "' (known: " + known + ")");
}

}  // namespace gvdx
