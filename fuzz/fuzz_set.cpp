// Fuzzes the --set KEY=VALUE parser: each line of the input is one --set argument, applied in
// order on the default RunConfig as `gvdx explore --set A --set B ...` does. Oracle: a
// setting that fails throws InputError; whatever was applied survives the print/load round trip.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "gvdx/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gvdx;
  const std::string text(reinterpret_cast<const char*>(data), size);
  RunConfig config;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    try {
      applyConfigSetting(config, std::string_view(text).substr(start, nl - start));
    } catch (const InputError&) {
      break;  // the CLI stops at the first bad --set
    }
    start = nl + 1;
  }
  fuzz::checkConfigRoundTrip(config);
  return 0;
}
