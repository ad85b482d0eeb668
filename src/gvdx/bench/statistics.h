#pragma once
// The statistics of the bench's comparison tables (docs/bench.md, "Comparisons"): means with
// 95 % confidence intervals (Student t, n - 1 degrees of freedom) and paired differences over
// the trials two methods share (trial k is the same start and seed for every method,
// benchmark.h).

#include <map>
#include <optional>
#include <vector>

namespace gvdx {

/// The two-sided 95 % quantile of Student's t, t(0.975, dof), for dof >= 1: tabulated up to 8
/// degrees of freedom, beyond that the Cornish-Fisher expansion (within 2e-5 of the exact value).
double studentT975(int dof);

/// A sample mean with its 95 % confidence interval mean ± half_width_95.
struct MeanInterval {
  int n = 0;
  double mean = 0.0;
  std::optional<double> half_width_95;  ///< needs n >= 2
  /// The interval lies entirely above or below zero (false without an interval).
  bool excludesZero() const;
};

/// Mean and 95 % interval of values; n = 0 gives mean 0 and no interval.
MeanInterval meanInterval95(const std::vector<double>& values);

/// Values keyed by trial index.
using TrialValues = std::map<int, double>;

/// The paired difference a - b: mean and 95 % interval of a[k] - b[k] over the trials k both
/// have.
MeanInterval pairedDifference95(const TrialValues& a, const TrialValues& b);

/// The median (the mean of the middle two for an even count); nullopt for no values.
std::optional<double> median(std::vector<double> values);

}  // namespace gvdx
