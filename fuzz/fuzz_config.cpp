// Fuzzes the configuration loader (`gvdx explore --config FILE.yaml`): applyConfigYaml on the
// default RunConfig. Oracle: an input either throws InputError, or loads and then survives the
// print/load round trip unchanged.

#include "targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return gvdx::fuzz::configTarget(data, size);
}
