// Fuzzes the configuration loader (`gvdx explore --config FILE.yaml`): applyConfigYaml on the
// default RunConfig. Oracle: an input either throws InputError, or loads and then survives the
// print/load round trip unchanged.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "gvdx/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gvdx;
  const std::string text(reinterpret_cast<const char*>(data), size);
  RunConfig config;
  try {
    applyConfigYaml(config, text, "fuzz.yaml");
  } catch (const InputError&) {
    return 0;
  }
  fuzz::checkConfigRoundTrip(config);
  return 0;
}
