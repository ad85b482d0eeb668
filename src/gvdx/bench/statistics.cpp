#include "gvdx/bench/statistics.h"

#include <algorithm>
#include <cmath>

namespace gvdx {

double studentT975(int dof) {
  // Where the expansion below is off by more than 2e-5, the exact quantiles.
  constexpr double kTable[] = {12.7062, 4.30265, 3.18245, 2.77645,
                               2.57058, 2.44691, 2.36462, 2.30600};
  if (dof < 1) return std::nan("");
  if (dof <= 8) return kTable[dof - 1];
  const double z = 1.959963984540054, n = dof;  // the normal's 97.5 % quantile
  const double z2 = z * z, z3 = z2 * z, z5 = z3 * z2, z7 = z5 * z2, z9 = z7 * z2;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n) +
         (79 * z9 + 776 * z7 + 1482 * z5 - 1920 * z3 - 945 * z) / (92160 * n * n * n * n);
}

bool MeanInterval::excludesZero() const {
  return half_width_95 && (mean - *half_width_95 > 0.0 || mean + *half_width_95 < 0.0);
}

MeanInterval meanInterval95(const std::vector<double>& values) {
  MeanInterval m;
  m.n = int(values.size());
  if (m.n == 0) return m;
  for (double v : values) m.mean += v;
  m.mean /= m.n;
  if (m.n < 2) return m;
  double squares = 0.0;
  for (double v : values) squares += (v - m.mean) * (v - m.mean);
  const double sd = std::sqrt(squares / (m.n - 1));
  m.half_width_95 = studentT975(m.n - 1) * sd / std::sqrt(double(m.n));
  return m;
}

MeanInterval pairedDifference95(const TrialValues& a, const TrialValues& b) {
  std::vector<double> differences;
  for (const auto& [trial, value] : a)
    if (const auto it = b.find(trial); it != b.end()) differences.push_back(value - it->second);
  return meanInterval95(differences);
}

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace gvdx
