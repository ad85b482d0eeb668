// Fuzzes the --set KEY=VALUE parser: each line of the input is one --set argument, applied in
// order on the default RunConfig as `gvdx explore --set A --set B ...` does. Oracle: a
// setting that fails throws InputError; whatever was applied survives the print/load round trip.

#include "targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return gvdx::fuzz::setTarget(data, size);
}
