#pragma once
// result.json (schema gvdx.run/1, docs/run-result.md) and curves.csv of one run.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "gvdx/sim/simulation.h"

namespace gvdx {

inline constexpr const char* kRunSchema = "gvdx.run/1";

/// What identifies a run besides its result.
struct RunIdentity {
  std::string gvdx_version;
  std::string map;                 ///< the ground-truth map file
  std::optional<std::string> env;  ///< built-in environment name, if any
  RunSpec spec;
  nlohmann::json config;  ///< the effective configuration
};

nlohmann::json runRecordJson(const RunIdentity& id, const RunResult& result);

/// t,coverage,entropy_bits,path_m: one row per sample.
std::string curvesCsv(const RunResult& result);

}  // namespace gvdx
