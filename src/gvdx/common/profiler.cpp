#include "gvdx/common/profiler.h"

#include <algorithm>
#include <cmath>

namespace gvdx {

SampleSummary summarize(std::vector<double> samples) {
  SampleSummary s;
  s.count = samples.size();
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  auto rank = [&](double q) {
    std::size_t i = std::size_t(std::ceil(q * double(samples.size())));
    return samples[std::min(samples.size() - 1, i == 0 ? 0 : i - 1)];
  };
  s.median = rank(0.5);
  s.p95 = rank(0.95);
  s.max = samples.back();
  return s;
}

}  // namespace gvdx
