#pragma once
// Per-stage wall-clock samples (milliseconds) with the summary result.json reports.

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace gvdx {

struct SampleSummary {
  std::size_t count = 0;
  double median = 0.0, p95 = 0.0, max = 0.0;
};

/// Summary of samples (nearest-rank percentiles); all zero when empty.
SampleSummary summarize(std::vector<double> samples);

class Profiler {
 public:
  void add(const std::string& stage, double ms) { stages_[stage].push_back(ms); }
  const std::map<std::string, std::vector<double>>& stages() const { return stages_; }

 private:
  std::map<std::string, std::vector<double>> stages_;
};

/// Measures the wall time from construction to destruction into profiler (if not null).
class ScopedStage {
 public:
  ScopedStage(Profiler* profiler, std::string stage)
      : profiler_(profiler), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~ScopedStage() {
    if (profiler_) profiler_->add(stage_, elapsedMs());
  }
  double elapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }
  ScopedStage(const ScopedStage&) = delete;
  ScopedStage& operator=(const ScopedStage&) = delete;

 private:
  Profiler* profiler_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace gvdx
