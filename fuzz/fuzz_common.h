#pragma once
// Helpers shared by the libFuzzer targets: an oracle that aborts (so libFuzzer records the
// input) when an invariant fails, and the round trip a configuration must survive.

#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_set>

#include "gvdx/io/config.h"
#include "gvdx/sim/simulation.h"

namespace gvdx::fuzz {

[[noreturn]] inline void violated(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz invariant violated: %s\n%s\n", what, detail.c_str());
  std::abort();
}

/// A configuration that loaded must print as YAML that loads again to the same configuration
/// (`gvdx config > f.yaml; gvdx explore --config f.yaml` must mean the same run).
/// Each distinct configuration is checked once per process (most inputs load to a handful of
/// configurations, and the reload is what costs), so the check stays a pure function of the
/// configuration and a crash input reproduces on its own.
inline void checkConfigRoundTrip(RunConfig& config) {
  static std::unordered_set<std::string> checked;
  std::string printed = configToYaml(config);
  if (checked.count(printed)) return;
  if (checked.size() > 100000) checked.clear();
  checked.insert(printed);
  RunConfig again;
  try {
    applyConfigYaml(again, printed, "round trip");
  } catch (const std::exception& e) {
    violated("printed configuration does not load", std::string(e.what()) + "\n" + printed);
  }
  if (configToYaml(again) != printed) violated("configuration round trip changed it", printed);
}

}  // namespace gvdx::fuzz
