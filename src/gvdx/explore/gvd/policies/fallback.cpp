#include "gvdx/explore/gvd/policies/fallback.h"

namespace gvdx {

Fallback::Fallback(const GvdExplorerOptions& options) {
  if (options.view_poses.enabled) view_poses_.emplace(options.view_poses);
  if (options.last_look.enabled) last_look_.emplace(options.last_look);
}

FallbackCandidates Fallback::candidates(WavefrontFrontierDetector& classic, const GvdScene& scene) {
  ClassicLeftovers leftovers;
  FallbackCandidates out{classicCandidates(classic, scene, &leftovers), gvd_strategy::kFallback};
  if (out.candidates.empty() && view_poses_)
    out = {view_poses_->candidates(classic, scene, leftovers), gvd_strategy::kView};
  if (out.candidates.empty()) out = {std::move(leftovers.retry), gvd_strategy::kFallback};
  if (out.candidates.empty() && last_look_)
    out = {last_look_->candidates(classic, scene), gvd_strategy::kLastLook};
  return out;
}

void Fallback::chosen(const GridGeometry& g, const Decision& d) {
  if (view_poses_ && d.strategy == gvd_strategy::kView) view_poses_->tried(g, d.goal);
}

}  // namespace gvdx
