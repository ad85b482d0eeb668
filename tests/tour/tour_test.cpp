#include "gvdx/tour/tour.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "gvdx/io/config.h"
#include "gvdx/tour/ant_colony.h"
#include "gvdx/tour/held_karp.h"
#include "gvdx/tour/local_search.h"
#include "gvdx/tour/nearest_neighbour.h"

namespace gvdx {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

CostMatrix randomEuclidean(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> coord(0.0, 100.0);
  std::vector<Point2> points(static_cast<std::size_t>(n));
  for (auto& p : points) p = {coord(rng), coord(rng)};
  return CostMatrix::euclidean(points);
}

CostMatrix randomAsymmetric(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> cost(1.0, 100.0);
  CostMatrix m(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) m.set(i, j, cost(rng));
  return m;
}

Tour bruteForce(const CostMatrix& costs) {
  const int n = costs.size();
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  Tour best{order, pathCost(costs, order)};
  if (n < 3) return best;
  while (std::next_permutation(order.begin() + 1, order.end())) {
    const double cost = pathCost(costs, order);
    if (cost < best.cost) best = {order, cost};
  }
  return best;
}

std::vector<std::unique_ptr<TourSolver>> allSolvers() {
  std::vector<std::unique_ptr<TourSolver>> s;
  s.push_back(std::make_unique<HeldKarpSolver>());
  s.push_back(std::make_unique<AntColonySolver>());
  s.push_back(std::make_unique<NearestNeighbourSolver>());
  return s;
}

void expectValid(const CostMatrix& costs, const Tour& t) {
  EXPECT_NO_THROW(checkOrder(costs, t.order));
  if (std::isinf(t.cost))
    EXPECT_TRUE(std::isinf(pathCost(costs, t.order)));
  else
    EXPECT_DOUBLE_EQ(t.cost, pathCost(costs, t.order));
}

TEST(TourSolvers, ZeroNodesGiveEmptyOrderAndZeroCost) {
  for (const auto& solver : allSolvers()) {
    const Tour t = solver->solve(CostMatrix(0));
    EXPECT_TRUE(t.order.empty());
    EXPECT_EQ(t.cost, 0.0);
  }
}

TEST(TourSolvers, OneNodeGivesTheRobotAlone) {
  for (const auto& solver : allSolvers()) {
    const Tour t = solver->solve(CostMatrix(1, {7.0}));
    EXPECT_EQ(t.order, std::vector<int>{0});
    EXPECT_EQ(t.cost, 0.0);
  }
}

TEST(TourSolvers, TwoNodesGoFromRobotToTheOtherIgnoringTheReturn) {
  for (const auto& solver : allSolvers()) {
    const Tour t = solver->solve(CostMatrix(2, {0.0, 3.5, 100.0, 0.0}));
    EXPECT_EQ(t.order, (std::vector<int>{0, 1}));
    EXPECT_EQ(t.cost, 3.5);
  }
}

TEST(TourSolvers, LocalSearchHandlesZeroOneTwoNodes) {
  for (int n = 0; n <= 2; ++n) {
    CostMatrix m(n);
    if (n == 2) m.set(0, 1, 2.0);
    std::vector<int> order;
    for (int i = 0; i < n; ++i) order.push_back(i);
    EXPECT_EQ(localSearch(m, order), n == 2 ? 2.0 : 0.0);
    EXPECT_EQ(twoOpt(m, order), n == 2 ? 2.0 : 0.0);
    EXPECT_EQ(orOpt(m, order), n == 2 ? 2.0 : 0.0);
    EXPECT_EQ(int(order.size()), n);
  }
}

TEST(TourSolvers, OpenPathIsNotTheClosedTour) {
  // Points on a line with the robot in the middle-left: the open path goes to the near end
  // first, a closed tour would not care about direction.
  const CostMatrix m = CostMatrix::euclidean({{0, 0}, {-1, 0}, {5, 0}, {10, 0}});
  for (const auto& solver : allSolvers()) {
    const Tour t = solver->solve(m);
    EXPECT_EQ(t.order, (std::vector<int>{0, 1, 2, 3}));
    EXPECT_DOUBLE_EQ(t.cost, 12.0);
  }
}

TEST(TourSolvers, CostsIntoTheRobotAreIgnored) {
  std::mt19937_64 rng(5);
  CostMatrix a = randomAsymmetric(9, rng);
  CostMatrix b = a;
  for (int i = 1; i < 9; ++i) b.set(i, 0, i % 2 ? 0.0 : kInf);
  for (const auto& solver : allSolvers()) EXPECT_EQ(solver->solve(a), solver->solve(b));
}

TEST(HeldKarp, MatchesBruteForceOnRandomInstancesUpToEightNodes) {
  std::mt19937_64 rng(11);
  const HeldKarpSolver hk;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 3 + trial % 6;
    const CostMatrix m = trial % 2 ? randomAsymmetric(n, rng) : randomEuclidean(n, rng);
    const Tour exact = hk.solve(m);
    expectValid(m, exact);
    EXPECT_NEAR(exact.cost, bruteForce(m).cost, 1e-9) << "trial " << trial;
  }
}

TEST(HeldKarp, RefusesMoreThanItsNodeLimit) {
  std::mt19937_64 rng(1);
  EXPECT_NO_THROW(HeldKarpSolver().solve(randomEuclidean(HeldKarpSolver::kMaxNodes, rng)));
  EXPECT_THROW(HeldKarpSolver().solve(CostMatrix(HeldKarpSolver::kMaxNodes + 1)),
               std::invalid_argument);
}

struct GapStats {
  double mean = 0.0;
  double max = 0.0;
  int optimal = 0;
};

GapStats gapsAgainstHeldKarp(const TourSolver& solver, bool asymmetric, int instances,
                             std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const HeldKarpSolver hk;
  GapStats s;
  for (int k = 0; k < instances; ++k) {
    const int n = 4 + k % 9;  // 4..12 nodes
    const CostMatrix m = asymmetric ? randomAsymmetric(n, rng) : randomEuclidean(n, rng);
    const double opt = hk.solve(m).cost;
    const Tour t = solver.solve(m);
    expectValid(m, t);
    EXPECT_GE(t.cost, opt - 1e-9);
    const double gap = (t.cost - opt) / opt;
    s.mean += gap / instances;
    s.max = std::max(s.max, gap);
    if (gap < 1e-9) ++s.optimal;
  }
  return s;
}

TEST(AntColony, WithinOnePercentOfHeldKarpOnAverageAndFivePercentAlways) {
  const GapStats s = gapsAgainstHeldKarp(AntColonySolver(), false, 200, 2026);
  std::printf(
      "ant colony, 200 Euclidean instances of 4..12 nodes: mean gap %.4f %%, max gap %.4f %%, "
      "optimal %d / 200\n",
      100 * s.mean, 100 * s.max, s.optimal);
  EXPECT_LE(s.mean, 0.01);
  EXPECT_LE(s.max, 0.05);
}

// Uniform random asymmetric costs are much harder for 1 / cost guidance and for 2-opt (a reversal
// changes every inner edge) than the near-symmetric GVD path costs the explorer produces, so only
// the mean is held to 1 %; the worst case is reported and bounded loosely (docs/tour.md).
TEST(AntColony, WithinOnePercentOfHeldKarpOnAverageOnAsymmetricInstances) {
  const GapStats s = gapsAgainstHeldKarp(AntColonySolver(), true, 200, 7);
  std::printf(
      "ant colony, 200 asymmetric instances of 4..12 nodes: mean gap %.4f %%, max gap %.4f %%, "
      "optimal %d / 200\n",
      100 * s.mean, 100 * s.max, s.optimal);
  EXPECT_LE(s.mean, 0.01);
  EXPECT_LE(s.max, 0.20);
}

TEST(NearestNeighbour, BaselineGapIsReportedAndBounded) {
  const GapStats e = gapsAgainstHeldKarp(NearestNeighbourSolver(), false, 200, 2026);
  const GapStats a = gapsAgainstHeldKarp(NearestNeighbourSolver(), true, 200, 7);
  std::printf(
      "nearest neighbour + local search: Euclidean mean %.4f %% max %.4f %% optimal %d; "
      "asymmetric mean %.4f %% max %.4f %% optimal %d\n",
      100 * e.mean, 100 * e.max, e.optimal, 100 * a.mean, 100 * a.max, a.optimal);
  EXPECT_LE(e.mean, 0.05);
}

TEST(AntColony, SameSeedGivesIdenticalTour) {
  std::mt19937_64 rng(3);
  for (int n : {13, 30, 50}) {
    const CostMatrix m = randomEuclidean(n, rng);
    AntColonyOptions o;
    o.seed = 42;
    const Tour a = AntColonySolver(o).solve(m);
    const Tour b = AntColonySolver(o).solve(m);
    EXPECT_EQ(a, b);
    expectValid(m, a);
    o.seed = 43;
    expectValid(m, AntColonySolver(o).solve(m));
  }
}

TEST(AntColony, NeverWorseThanTheNearestNeighbourBaseline) {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const CostMatrix m = trial % 2 ? randomAsymmetric(30, rng) : randomEuclidean(30, rng);
    EXPECT_LE(AntColonySolver().solve(m).cost, NearestNeighbourSolver().solve(m).cost);
  }
}

TEST(AntColony, EveryLocalSearchModeGivesAValidTour) {
  std::mt19937_64 rng(4);
  const CostMatrix m = randomEuclidean(20, rng);
  for (const char* mode : {"none", "iteration_best", "all"}) {
    AntColonyOptions o;
    o.local_search = mode;
    o.alpha = 1.5;  // exercises the non-unit exponent
    expectValid(m, AntColonySolver(o).solve(m));
  }
}

TEST(LocalSearch, NeverIncreasesTheCostOfAnyOrder) {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 3 + trial % 28;
    CostMatrix m = trial % 3 == 0 ? randomAsymmetric(n, rng) : randomEuclidean(n, rng);
    if (trial % 5 == 0)
      m.set(int(rng() % std::uint64_t(n)), 1 + int(rng() % std::uint64_t(n - 1)), kInf);
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin() + 1, order.end(), rng);
    const double before = pathCost(m, order);
    std::vector<int> a = order, b = order, c = order;
    const double two = twoOpt(m, a);
    const double orr = orOpt(m, b, 1 + trial % 3, trial % 2 ? 0 : 3);
    const double both = localSearch(m, c);
    for (const auto* o : {&a, &b, &c}) EXPECT_NO_THROW(checkOrder(m, *o));
    EXPECT_LE(two, before);
    EXPECT_LE(orr, before);
    EXPECT_LE(both, before);
    EXPECT_EQ(two, pathCost(m, a));
    EXPECT_EQ(both, pathCost(m, c));
    std::vector<int> again = c;  // a local optimum stays put
    EXPECT_EQ(localSearch(m, again), both);
    EXPECT_EQ(again, c);
  }
}

TEST(LocalSearch, TwoOptUntanglesACrossingAndReversesTheOpenTail) {
  // Square corners visited in a crossing order.
  const CostMatrix m = CostMatrix::euclidean({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  std::vector<int> order{0, 1, 2, 3};
  EXPECT_DOUBLE_EQ(twoOpt(m, order), 3.0);
  EXPECT_EQ(order, (std::vector<int>{0, 2, 1, 3}));
  // A line walked from its far end: reversing the open tail (a 2-opt move with no edge after
  // the segment) fixes it in one move.
  const CostMatrix line = CostMatrix::euclidean({{0, 0}, {1, 0}, {2, 0}, {3, 0}});
  std::vector<int> tail{0, 3, 2, 1};
  EXPECT_DOUBLE_EQ(twoOpt(line, tail), 3.0);
  EXPECT_EQ(tail, (std::vector<int>{0, 1, 2, 3}));
}

TEST(InfiniteCosts, AreAvoidedWhenAFinitePathExists) {
  // Only 0 -> 3 -> 1 -> 4 -> 2 is finite.
  const int n = 5;
  CostMatrix m(n);
  for (int i = 0; i < n; ++i)
    for (int j = 1; j < n; ++j)
      if (i != j) m.set(i, j, kInf);
  const std::vector<int> chain{0, 3, 1, 4, 2};
  for (std::size_t k = 1; k < chain.size(); ++k) m.set(chain[k - 1], chain[k], 10.0);
  for (const auto& solver : allSolvers()) {
    const Tour t = solver->solve(m);
    EXPECT_EQ(t.order, chain);
    EXPECT_EQ(t.cost, 40.0);
  }
  std::vector<int> order{0, 1, 2, 3, 4};
  EXPECT_TRUE(std::isinf(pathCost(m, order)));
  EXPECT_EQ(localSearch(m, order), 40.0);
}

TEST(InfiniteCosts, GiveInfiniteCostAndAFullOrderWhenUnavoidable) {
  CostMatrix m(6);
  for (int j = 1; j < 6; ++j) m.set(0, j, kInf);
  for (const auto& solver : allSolvers()) {
    const Tour t = solver->solve(m);
    EXPECT_NO_THROW(checkOrder(m, t.order));
    EXPECT_TRUE(std::isinf(t.cost));
  }
}

TEST(InvalidInput, NaNOrNegativeCostsAreRejected) {
  EXPECT_THROW(CostMatrix(2, {0, std::nan(""), 1, 0}), std::invalid_argument);
  EXPECT_THROW(CostMatrix(2, {0, -1.0, 1, 0}), std::invalid_argument);
  EXPECT_THROW(CostMatrix(2, {0, -kInf, 1, 0}), std::invalid_argument);
  EXPECT_THROW(CostMatrix(2, {0, 1, 0}), std::invalid_argument);
  EXPECT_THROW(CostMatrix(-1), std::invalid_argument);
  CostMatrix m(3);
  EXPECT_THROW(m.set(0, 1, std::nan("")), std::invalid_argument);
  EXPECT_THROW(m.set(0, 1, -0.5), std::invalid_argument);
  EXPECT_THROW(m.set(0, 3, 1.0), std::invalid_argument);
  EXPECT_NO_THROW(m.set(0, 1, kInf));
}

TEST(InvalidInput, BadOrdersAreRejected) {
  const CostMatrix m(4);
  for (std::vector<int> bad :
       {std::vector<int>{0, 1, 2}, {1, 0, 2, 3}, {0, 1, 1, 3}, {0, 1, 2, 4}}) {
    EXPECT_THROW(pathCost(m, bad), std::invalid_argument);
    EXPECT_THROW(localSearch(m, bad), std::invalid_argument);
    EXPECT_THROW(twoOpt(m, bad), std::invalid_argument);
    EXPECT_THROW(orOpt(m, bad), std::invalid_argument);
  }
  std::vector<int> ok{0, 1, 2, 3};
  EXPECT_THROW(orOpt(m, ok, 0), std::invalid_argument);
}

TEST(InvalidInput, OutOfRangeOptionsAreRejected) {
  AntColonyOptions o;
  o.ants = 0;
  EXPECT_THROW(AntColonySolver{o}, std::invalid_argument);
  o = {};
  o.q0 = 1.5;
  EXPECT_THROW(AntColonySolver{o}, std::invalid_argument);
  o = {};
  o.local_search = "sometimes";
  EXPECT_THROW(AntColonySolver{o}, std::invalid_argument);
  o = {};
  o.local.or_opt_max_segment = 0;
  EXPECT_THROW(AntColonySolver{o}, std::invalid_argument);
  EXPECT_THROW(NearestNeighbourSolver(LocalSearchOptions{.or_opt_max_segment = 0}),
               std::invalid_argument);
}

TEST(InvalidInput, FiniteCostsTooLargeToPenaliseAreRejected) {
  CostMatrix m(3);
  m.set(0, 1, 1e308);
  m.set(0, 2, kInf);
  EXPECT_THROW(HeldKarpSolver().solve(m), std::invalid_argument);
}

struct TourConfig final : Configurable {
  AntColonyOptions ant_colony;
  void visit(OptionVisitor& v) override { v.section("ant_colony", ant_colony, "ant colony"); }
};

TEST(AntColonyOptions, AreDescribedOnceForYamlAndOverrides) {
  TourConfig config;
  const std::string yaml = configToYaml(config);
  EXPECT_NE(yaml.find("q0"), std::string::npos);
  EXPECT_NE(yaml.find("or_opt_neighbours"), std::string::npos);
  applyConfigSetting(config, "ant_colony.ants=12");
  applyConfigSetting(config, "ant_colony.local.or_opt_neighbours=0");
  EXPECT_EQ(config.ant_colony.ants, 12);
  EXPECT_EQ(config.ant_colony.local.or_opt_neighbours, 0);
  EXPECT_ANY_THROW(applyConfigSetting(config, "ant_colony.q0=2"));
  TourConfig reloaded;
  applyConfigYaml(reloaded, configToYaml(config), "test");
  EXPECT_EQ(reloaded.ant_colony.ants, 12);
}

}  // namespace
}  // namespace gvdx
