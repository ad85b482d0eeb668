#pragma once

namespace gvdx {

/// Which classic frontiers (wavefront.h) an explorer still explores: what its "finished" claims
/// none are left of (sim/finish_check.h).
struct FrontierRule {
  double min_size_m = 0.0;  ///< the shortest [m]
  /// Frontiers onto an unknown region closed by known cells of at most this area are none
  /// (enclosed_unknown.h); 0: every one counts [m^2].
  double max_enclosed_unknown_m2 = 0.0;
};

}  // namespace gvdx
