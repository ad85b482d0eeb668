#pragma once
// The paper's ant colony (section III-C), as an Ant Colony System (Dorigo & Gambardella 1997)
// for the open path from node 0, followed by local search.
//
// Each iteration, `ants` ants build a path from node 0. At node i an ant picks the unvisited j
// with the largest tau(i,j)^alpha * eta(i,j)^beta with probability q0 (exploitation), otherwise
// samples j with probability proportional to that weight (biased exploration); eta = 1 / cost.
// Each step applies the ACS local update tau = (1 - xi) tau + xi tau0, which pushes later ants
// away from edges already taken. After all ants, local search (2-opt + Or-opt) improves the
// iteration's best path (or every ant's path, see `local_search`), and the best-so-far path gets
// the global update tau = (1 - rho) tau + rho / L_best on its edges. tau0 = 1 / (n L_nn), L_nn
// being the greedy nearest-neighbour path; that path, after local search, is also the first
// best-so-far, so the colony never returns anything worse than NearestNeighbourSolver.
//
// Determinism: the only randomness is a SplitMix64 generator seeded from `seed`; with
// time_limit_ms = 0 (the default) the same seed and input always give the same Tour.
//
// Defaults (see docs/tour.md for the measurements behind them):
//  - alpha 1, beta 2, q0 0.9, rho 0.1, xi 0.1 are the ACS paper's values for the TSP; they are
//    robust and need no tuning per instance.
//  - local_search "all": every distinct ant path gets 2-opt + Or-opt (repeated paths are skipped
//    by hash). With search on the iteration best only, q0 = 0.9 left 7 of 200 Euclidean test
//    instances up to 6.5 % above optimal (max 9.8 % on another seed); searching every ant
//    reaches the optimum on all 600 instances of three seeds.
//  - 8 ants, 50 iterations, stall_iterations 15: the smallest colony and budget that kept the
//    gap at 0 on those instances and on 30-node instances (against a 20-ant, 400-iteration
//    run); 30 nodes take ~1.35 ms of CPU (benchmark median), a quarter of the 5 ms
//    budget. A colony of 10 and 100 iterations was no better and took twice as long.
//  - q0 0.8 instead of 0.9 lowers the worst gap on uniform random asymmetric costs at 1.3x the
//    time; the explorer's GVD path costs are symmetric, so 0.9 stays.

#include <string>

#include "gvdx/common/options.h"
#include "gvdx/tour/local_search.h"
#include "gvdx/tour/tour.h"

namespace gvdx {

struct AntColonyOptions {
  int ants = 8;
  int iterations = 50;
  /// Stop after this many iterations without a better best-so-far path (0: never stop early).
  int stall_iterations = 15;
  double alpha = 1.0;
  double beta = 2.0;
  /// Global evaporation: weight of the new deposit on the best-so-far path's edges.
  double rho = 0.1;
  /// Local evaporation (ACS): pull of each traversed edge back towards tau0.
  double xi = 0.1;
  /// Probability of taking the best-weighted edge instead of sampling.
  double q0 = 0.9;
  int seed = 1;
  /// Which constructed paths local search improves: "none", "iteration_best" or "all".
  std::string local_search = "all";
  /// Wall-clock cap in milliseconds, checked after each iteration (0: none). A non-zero cap
  /// makes the result depend on timing, so the explorer uses the iteration budget instead.
  double time_limit_ms = 0.0;
  LocalSearchOptions local;

  void visit(OptionVisitor& v) {
    v.field("ants", ants, "number of ants per iteration", {1, 1000});
    v.field("iterations", iterations, "iteration budget", {1, 100000});
    v.field("stall_iterations", stall_iterations,
            "stop after this many iterations without improvement (0: never)", {0, 100000});
    v.field("alpha", alpha, "pheromone exponent", {0.0, 10.0});
    v.field("beta", beta, "heuristic (1 / cost) exponent", {0.0, 20.0});
    v.field("rho", rho, "global pheromone evaporation", {0.0, 1.0});
    v.field("xi", xi, "local pheromone evaporation (ACS)", {0.0, 1.0});
    v.field("q0", q0, "probability of greedy (exploiting) edge choice", {0.0, 1.0});
    v.field("seed", seed, "random seed", {0, 2147483647});
    v.field("local_search", local_search, "paths improved by local search",
            {"none", "iteration_best", "all"});
    v.field("time_limit_ms", time_limit_ms, "wall-clock cap in ms (0: none; non-deterministic)",
            kNonNegative);
    v.section("local", local, "2-opt / Or-opt local search");
  }
};

class AntColonySolver final : public TourSolver {
 public:
  /// Throws std::invalid_argument if an option is out of the bounds visit() documents.
  explicit AntColonySolver(AntColonyOptions options = {});
  Tour solve(const CostMatrix& costs) const override;
  const AntColonyOptions& options() const { return options_; }

 private:
  AntColonyOptions options_;
};

}  // namespace gvdx
