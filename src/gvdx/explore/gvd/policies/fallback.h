#pragma once
// The fallback (not in the paper, whose run ends when V_current, V_local and V_global are
// empty). Passages narrower than about 3 cells carry no diagram, and a frontier may lie where no
// node has the clearance to stand on, so the GVD can show nothing while frontiers remain. In
// order, the first step with candidates gives them:
//  1. the classic frontiers reachable through known free space, not blacklisted (strategy
//     "fallback");
//  2. view poses of the blacklisted ones and of those with nowhere to stand (view_poses policy,
//     strategy "view");
//  3. retries: the blacklisted ones not given up for good, as Nearest does (an entry may block a
//     frontier its own goal could not see, with nothing around it left to change; strategy
//     "fallback");
//  4. the last look (last_look policy, strategy "last_look").

#include <optional>
#include <string_view>
#include <vector>

#include "gvdx/explore/explorer.h"
#include "gvdx/explore/gvd/policies/last_look.h"
#include "gvdx/explore/gvd/policies/view_poses.h"

namespace gvdx {

struct FallbackCandidates {
  std::vector<GvdCandidate> candidates;
  std::string_view strategy;
};

class Fallback {
 public:
  explicit Fallback(const GvdExplorerOptions& options);

  /// The candidates of the first step that has any (empty: nothing left).
  FallbackCandidates candidates(WavefrontFrontierDetector& classic, const GvdScene& scene);
  /// Records the goal chosen from the candidates (a view pose is tried once).
  void chosen(const GridGeometry& g, const Decision& d);

 private:
  std::optional<ViewPoses> view_poses_;
  std::optional<LastLook> last_look_;
};

}  // namespace gvdx
